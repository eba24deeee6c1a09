#pragma once
// Segment parameter tables for the arm: mass fraction of body mass, centre-of-mass position and
// radius of gyration as fractions of segment length, and segment length as a fraction of
// stature. The tables are data (segment_tables.cpp) with their sources cited there.

#include <array>
#include <string>
#include <vector>

namespace exo {

enum class Sex { Male, Female };
enum class SegmentTableId { Winter2009, DeLeva1996 };

enum class Segment { UpperArm = 0, Forearm = 1, Hand = 2 };
inline constexpr int kSegmentCount = 3;

/// One row of a table, all dimensionless.
struct SegmentRatios {
  double mass_fraction;      ///< segment mass / body mass
  double com_fraction;       ///< COM distance from proximal joint / segment length
  double gyration_fraction;  ///< sagittal radius of gyration about the COM / segment length
  double length_fraction;    ///< segment length / stature
};

/// A full table for one sex (Winter's table is the same for both sexes).
struct SegmentTable {
  SegmentTableId id;
  std::string name;                               ///< short machine name: "winter", "deleva"
  std::string citation;                           ///< where the numbers come from
  std::array<SegmentRatios, kSegmentCount> rows;  ///< indexed by Segment
  double total_arm_mass_fraction;  ///< the table's own whole-arm row (for the sum check)
};

/// The table for `id` and `sex`.
const SegmentTable& getSegmentTable(SegmentTableId id, Sex sex);

/// One value of an enumeration with its file/flag key and its label for people. One table per
/// enumeration: toString, the parsers, the studio's choices and the CLI's help read it.
template <class E>
struct EnumChoice {
  E value;
  const char* key;
  const char* label;
};
/// {Male, "m", "Male"}, {Female, "f", "Female"}.
const std::vector<EnumChoice<Sex>>& sexChoices();
/// {Winter2009, "winter", "Winter (2009)"}, {DeLeva1996, "deleva", "de Leva (1996)"}.
const std::vector<EnumChoice<SegmentTableId>>& segmentTableChoices();

/// "winter" / "deleva"; parseSegmentTableId throws InputError for other names.
std::string toString(SegmentTableId id);
SegmentTableId parseSegmentTableId(const std::string& name);
std::string toString(Sex sex);
Sex parseSex(const std::string& name);
std::string toString(Segment segment);

}  // namespace exo
