#pragma once
// Runs a real program of this build (fork + execv, no shell) and captures what it printed.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace exo::testing {

struct ProgramRun {
  int exit_code = -1;  ///< the exit status, or 128 + signal number when a signal ended it
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Runs `program` with `args` passed as they are; stdout and stderr go through files in a
/// scratch directory, so output of any size is captured without a pipe dead-lock.
ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args);

/// runProgram, then its stdout as JSON; null (and the exit code and stderr on stderr) when the
/// program failed, so a test's comparison fails naming why.
nlohmann::json runProgramJson(const std::string& program, const std::vector<std::string>& args);

}  // namespace exo::testing
