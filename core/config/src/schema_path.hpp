#pragma once
// Private to core/config: how the layout's field paths are written ("limits.max_flexion_rad").

#include <string>

namespace exo::config::detail {

inline std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace exo::config::detail
