#include "cli_runner.hpp"

#include "exo/testing/run_program.hpp"
#include "exo/testing/scratch_dir.hpp"

std::string makeTempDir(const std::string& name) {
  return exo::testing::scratchDir("cli_" + name);
}

CliResult runCli(const std::vector<std::string>& args) {
  const exo::testing::ProgramRun run = exo::testing::runProgram(EXOSTUDIO_CLI, args);
  return {run.exit_code, run.out, run.err};
}
