// exostudio-cli: the studio's models without a display. Exit codes: 0 success, 2 bad input
// (message on stderr), 1 any other failure (a file that cannot be written, say).

#include <algorithm>
#include <cstring>
#include <iostream>

#include "command.hpp"
#include "exo/common/check.hpp"
#include "exo/common/version.hpp"
#include "field_flags.hpp"

namespace exo::cli {
std::vector<Command>& registeredCommands() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace exo::cli

int main(int argc, char** argv) {
  CLI::App app{std::string(exo::kProductName) +
               " command line: wearer load, torque generators and device files"};
  app.set_version_flag("--version", std::string("exostudio-cli ") + exo::kVersion);
  app.require_subcommand(1);
  auto commands = exo::cli::registeredCommands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return std::strcmp(a.name, b.name) < 0; });
  for (const auto& c : commands) c.add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\nRun with --help for usage.\n";
    return 2;
  } catch (const exo::InputError& e) {
    std::cerr << "error: " << exo::cli::describeForCli(e) << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
