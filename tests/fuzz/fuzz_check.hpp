#pragma once
// Shared by the libFuzzer targets: an invariant that does not hold is a crash (abort), so
// libFuzzer keeps the input as a reproducer.

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace exo::fuzz {

inline void require(bool ok) {
  if (!ok) std::abort();
}

/// A message for the user is valid UTF-8 (so --json can print it; nlohmann throws otherwise)
/// and not empty.
inline void requireShowable(const std::string& message) {
  require(!message.empty());
  try {
    (void)nlohmann::json(message).dump();
  } catch (const nlohmann::json::exception&) {
    std::abort();
  }
}

/// A message for the user is not empty. The preset and project readers still quote the JSON
/// parser's own text ("last read: ..."), which can hold bytes that are not UTF-8, so their
/// targets check only this until those readers quote excerpts (issue 9, D-BAD-CSV-4).
inline void requireMessage(const std::string& message) {
  require(!message.empty());
}

}  // namespace exo::fuzz
