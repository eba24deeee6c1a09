#include "exo/testing/run_program.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exo/testing/scratch_dir.hpp"

namespace exo::testing {
namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args) {
  static int counter = 0;
  const std::string base = scratchDir("run" + std::to_string(counter++));
  const std::string out_path = base + "/out", err_path = base + "/err";
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> copy = args;
    std::string prog = program;
    std::vector<char*> argv{prog.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!std::freopen(out_path.c_str(), "w", stdout) ||
        !std::freopen(err_path.c_str(), "w", stderr))
      ::_exit(127);
    ::execv(prog.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ProgramRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::filesystem::remove_all(base);
  return r;
}

nlohmann::json runProgramJson(const std::string& program, const std::vector<std::string>& args) {
  const ProgramRun r = runProgram(program, args);
  if (r.exit_code != 0) {
    std::fprintf(stderr, "%s failed (%d): %s\n", program.c_str(), r.exit_code, r.err.c_str());
    return nullptr;
  }
  return nlohmann::json::parse(r.out);
}

}  // namespace exo::testing
