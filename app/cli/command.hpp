#pragma once
// Subcommand registry of exostudio-cli. A command file defines
//     void registerLoad(CLI::App& app) { auto* cmd = app.add_subcommand("load", "..."); ... }
//     EXO_CLI_COMMAND(load, registerLoad);
// and main() adds every registered command. A command's callback throws exo::InputError for bad
// input (exit code 2, message on stderr) and std::runtime_error for failures (exit code 1).

#include <CLI/CLI.hpp>
#include <vector>

namespace exo::cli {

using RegisterFn = void (*)(CLI::App& app);

struct Command {
  const char* name;
  RegisterFn add;
};

std::vector<Command>& registeredCommands();

struct CommandRegistrar {
  CommandRegistrar(const char* name, RegisterFn fn) { registeredCommands().push_back({name, fn}); }
};

}  // namespace exo::cli

#define EXO_CLI_COMMAND(name, fn) \
  static const ::exo::cli::CommandRegistrar exo_cli_registrar_##name(#name, fn)
