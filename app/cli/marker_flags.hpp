#pragma once
// Marker flags shared by `measure` and `markers` (header-only: app/cli builds cmd_*.cpp by glob):
//   --dict DICT_4X4_50 --trunk-id 0 --upper-arm-id 1 --forearm-id 2 [--facing right|left]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "exo/imaging/marker_setup.hpp"
#include "number_flags.hpp"

namespace exo::cli {

struct MarkerFlags {
  std::string dictionary = "DICT_4X4_50";
  int trunk_id = 0;
  int upper_arm_id = 1;
  int forearm_id = 2;
  std::string facing = "right";
};

/// A marker id before the dictionary is known: 0 to the largest dictionary's last id; the chosen
/// dictionary's own size is checked with the setup (checkMarkerSetup).
inline NumberRange markerIdRange(const std::string& label) {
  int most = 0;
  for (const auto& d : imaging::listMarkerDictionaries()) most = std::max(most, d.size);
  return {label, 0.0, static_cast<double>(most - 1), "", " (and below the dictionary's size)"};
}

inline void addMarkerFlags(CLI::App* cmd, MarkerFlags& f, bool with_facing) {
  cmd->add_option("--dict", f.dictionary,
                  "ArUco dictionary (OpenCV name, e.g. DICT_4X4_50, DICT_5X5_100)")
      ->capture_default_str();
  addIntegerOption(cmd, "--trunk-id", f.trunk_id, markerIdRange("Trunk marker id"),
                   "Marker id on the trunk");
  addIntegerOption(cmd, "--upper-arm-id", f.upper_arm_id, markerIdRange("Upper-arm marker id"),
                   "Marker id on the upper arm");
  addIntegerOption(cmd, "--forearm-id", f.forearm_id, markerIdRange("Forearm marker id"),
                   "Marker id on the forearm");
  if (with_facing)
    cmd->add_option("--facing", f.facing,
                    "Which way the wearer faces in the picture: right (the camera sees the right "
                    "side) or left")
        ->capture_default_str();
}

/// The validated setup (InputError for an unknown dictionary, a bad or repeated id, a bad facing).
inline imaging::MarkerSetup makeMarkerSetup(const MarkerFlags& f) {
  imaging::MarkerSetup s;
  s.dictionary = imaging::findMarkerDictionary(f.dictionary).name;
  s.ids = {f.trunk_id, f.upper_arm_id, f.forearm_id};
  s.facing = imaging::parseFacing(f.facing);
  imaging::checkMarkerSetup(s);
  return s;
}

inline nlohmann::json markerSetupJson(const imaging::MarkerSetup& s) {
  return {{"dictionary", s.dictionary},
          {"ids", {{"trunk", s.ids[0]}, {"upper_arm", s.ids[1]}, {"forearm", s.ids[2]}}},
          {"facing", imaging::toString(s.facing)}};
}

}  // namespace exo::cli
