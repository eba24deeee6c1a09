#pragma once
// Which ArUco markers the measurement looks for: the dictionary, the id on each body segment,
// and which way the wearer faces in the side view. See docs/decisions.md D-IMAGING-1
// for how a marker is stuck on its segment.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace exo::imaging {

/// The three segments that carry a marker.
enum class MarkedSegment { Trunk = 0, UpperArm = 1, Forearm = 2 };
inline constexpr int kMarkedSegmentCount = 3;

/// Machine name: "trunk", "upper_arm", "forearm".
std::string toString(MarkedSegment segment);
/// Human name: "trunk", "upper arm", "forearm".
std::string toLabel(MarkedSegment segment);

/// Which way the wearer faces in the image: Right = toward +x (the camera sees the right side
/// of the body), Left = toward -x.
enum class Facing { Right, Left };
std::string toString(Facing facing);
/// "right" or "left"; InputError (field "facing") otherwise.
Facing parseFacing(std::string_view text);

struct MarkerSetup {
  std::string dictionary = "DICT_4X4_50";             ///< OpenCV predefined dictionary name
  std::array<int, kMarkedSegmentCount> ids{0, 1, 2};  ///< marker id per MarkedSegment
  Facing facing = Facing::Right;
  int idOf(MarkedSegment s) const { return ids[static_cast<std::size_t>(s)]; }
};

/// One predefined ArUco dictionary.
struct DictionaryInfo {
  std::string name;  ///< e.g. "DICT_4X4_50"
  int cv_id = 0;     ///< OpenCV's PREDEFINED_DICTIONARY_NAME value
  int bits = 0;      ///< code cells per side (4 for 4x4)
  int size = 0;      ///< number of markers (valid ids are 0 .. size-1)
};

/// Every dictionary OpenCV 4.6 predefines, in OpenCV's order.
const std::vector<DictionaryInfo>& listMarkerDictionaries();
/// The dictionary called `name` (case-insensitive, "DICT_" prefix optional); InputError (field
/// "dictionary") naming the accepted names otherwise.
const DictionaryInfo& findMarkerDictionary(std::string_view name);

/// Throws InputError unless the dictionary is known and the three ids are distinct and valid
/// for it (field "ids").
void checkMarkerSetup(const MarkerSetup& setup);

}  // namespace exo::imaging
