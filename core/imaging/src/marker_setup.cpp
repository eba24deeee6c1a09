#include "exo/imaging/marker_setup.hpp"

#include <algorithm>
#include <cctype>

#include "exo/common/check.hpp"

namespace exo::imaging {

std::string toString(MarkedSegment segment) {
  switch (segment) {
    case MarkedSegment::Trunk:
      return "trunk";
    case MarkedSegment::UpperArm:
      return "upper_arm";
    case MarkedSegment::Forearm:
      return "forearm";
  }
  return "?";
}

std::string toLabel(MarkedSegment segment) {
  std::string s = toString(segment);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::string toString(Facing facing) {
  return facing == Facing::Right ? "right" : "left";
}

Facing parseFacing(std::string_view text) {
  if (text == "right") return Facing::Right;
  if (text == "left") return Facing::Left;
  throw InputError("facing", "Facing (facing) = \"" + std::string(text) +
                                 "\" is not accepted: expected \"right\" or \"left\"");
}

const std::vector<DictionaryInfo>& listMarkerDictionaries() {
  // OpenCV 4.6 PREDEFINED_DICTIONARY_NAME, in its order (static_assert in aruco_detect.cpp).
  static const std::vector<DictionaryInfo> all = {{"DICT_4X4_50", 0, 4, 50},
                                                  {"DICT_4X4_100", 1, 4, 100},
                                                  {"DICT_4X4_250", 2, 4, 250},
                                                  {"DICT_4X4_1000", 3, 4, 1000},
                                                  {"DICT_5X5_50", 4, 5, 50},
                                                  {"DICT_5X5_100", 5, 5, 100},
                                                  {"DICT_5X5_250", 6, 5, 250},
                                                  {"DICT_5X5_1000", 7, 5, 1000},
                                                  {"DICT_6X6_50", 8, 6, 50},
                                                  {"DICT_6X6_100", 9, 6, 100},
                                                  {"DICT_6X6_250", 10, 6, 250},
                                                  {"DICT_6X6_1000", 11, 6, 1000},
                                                  {"DICT_7X7_50", 12, 7, 50},
                                                  {"DICT_7X7_100", 13, 7, 100},
                                                  {"DICT_7X7_250", 14, 7, 250},
                                                  {"DICT_7X7_1000", 15, 7, 1000},
                                                  {"DICT_ARUCO_ORIGINAL", 16, 5, 1024},
                                                  {"DICT_APRILTAG_16h5", 17, 4, 30},
                                                  {"DICT_APRILTAG_25h9", 18, 5, 35},
                                                  {"DICT_APRILTAG_36h10", 19, 6, 2320},
                                                  {"DICT_APRILTAG_36h11", 20, 6, 587}};
  return all;
}

namespace {
std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}
}  // namespace

const DictionaryInfo& findMarkerDictionary(std::string_view name) {
  std::string key = upper(name);
  if (key.rfind("DICT_", 0) != 0) key = "DICT_" + key;
  for (const auto& d : listMarkerDictionaries())
    if (upper(d.name) == key) return d;
  std::string names;
  for (const auto& d : listMarkerDictionaries()) names += (names.empty() ? "" : ", ") + d.name;
  throw InputError("dictionary", "Marker dictionary (dictionary) = \"" + std::string(name) +
                                     "\" is not accepted: expected one of " + names);
}

void checkMarkerSetup(const MarkerSetup& setup) {
  const DictionaryInfo& dict = findMarkerDictionary(setup.dictionary);
  for (int i = 0; i < kMarkedSegmentCount; ++i) {
    const auto seg = static_cast<MarkedSegment>(i);
    const int id = setup.idOf(seg);
    requireInRange("Marker id of the " + toLabel(seg), "ids", id, 0, dict.size - 1, "");
    for (int j = 0; j < i; ++j)
      if (setup.ids[static_cast<std::size_t>(j)] == id)
        throw InputError("ids", "Marker ids (ids) are not accepted: the " +
                                    toLabel(static_cast<MarkedSegment>(j)) + " and the " +
                                    toLabel(seg) + " both use id " + std::to_string(id) +
                                    "; each segment needs its own marker");
  }
}

}  // namespace exo::imaging
