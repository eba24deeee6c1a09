#pragma once
// Runs the real exostudio-cli with arguments and captures exit code, stdout and stderr.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  nlohmann::json json() const { return nlohmann::json::parse(out); }
};

/// Runs EXOSTUDIO_CLI with `args` (no shell: arguments are passed as they are).
CliResult runCli(const std::vector<std::string>& args);

/// A fresh empty directory for one test, removed when the test process exits.
std::string makeTempDir(const std::string& name);
