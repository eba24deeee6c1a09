#include "field_flags.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace exo::cli {

std::string flagOfField(const std::string& field) {
  static const std::array<std::pair<const char*, const char*>, 5> kFlags = {{
      {"task_deg", "--task-deg"},
      {"beta_deg", "--beta-deg"},
      {"task_or_beta", "--task-deg or --beta-deg"},
      {"fps", "--fps"},
      {"overwrite_keys", "--force"},
  }};
  for (const auto& [f, flag] : kFlags)
    if (field == f) return flag;
  return {};
}

std::string describeForCli(const InputError& e) {
  std::string msg = e.what();
  const std::string flag = flagOfField(e.field());
  if (!flag.empty() && msg.find("--") == std::string::npos) msg += " [" + flag + "]";
  return msg;
}

config::KeyPaths keyPathsForCli(const std::string& dir, const std::string& flag) {
  try {
    return config::keyPathsIn(dir);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " with " + flag);
  }
}

}  // namespace exo::cli
