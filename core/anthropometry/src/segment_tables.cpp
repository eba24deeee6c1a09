// Arm segment tables.
//
// Winter (2009), "Biomechanics and Motor Control of Human Movement", 4th ed., Wiley, table 4.1
// (as quoted in ../shared/SPEC.md section 3). Segment end points: upper arm glenohumeral axis to
// elbow axis; forearm elbow axis to ulnar styloid; hand wrist axis to knuckle II of the middle
// finger. Lengths as fractions of stature from Winter's figure 4.1 (0.186 H, 0.146 H, 0.108 H).
// Winter gives one table for both sexes.
//
// de Leva P. (1996), "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters",
// J. Biomech. 29(9):1223-1230. Table 4: mass %, longitudinal COM % from the proximal end point,
// sagittal radius of gyration %; upper arm SJC-EJC, forearm EJC-WJC, hand WJC-MET3.
// Mass, COM and radius figures were cross-checked against an open implementation (a Python
// biomechanics package's de Leva table 4 transcription: arm 0.0271/0.5772/0.285 male,
// 0.0255/0.5754/0.278 female; forearm 0.0162/0.4574/0.276, 0.0138/0.4559/0.261; hand
// 0.0061/0.7900/0.628, 0.0056/0.7474/0.531). Segment lengths are de Leva table 1's mean
// lengths divided by the mean stature of the sample (male 1741 mm: 281.7, 268.9, 86.2 mm;
// female 1735 mm: 275.1, 264.3, 78.0 mm). See docs/decisions.md (D2).

#include "exo/anthropometry/segment_tables.hpp"

#include <cctype>

#include "exo/common/check.hpp"

namespace exo {

namespace {

const SegmentTable kWinter{
    SegmentTableId::Winter2009,
    "winter",
    "Winter D.A. (2009) Biomechanics and Motor Control of Human Movement, 4th ed., table 4.1",
    {{
        {0.028, 0.436, 0.322, 0.186},  // upper arm
        {0.016, 0.430, 0.303, 0.146},  // forearm
        {0.006, 0.506, 0.297, 0.108},  // hand
    }},
    0.050,
};

const SegmentTable kDeLevaMale{
    SegmentTableId::DeLeva1996,
    "deleva",
    "de Leva P. (1996) J. Biomech. 29(9):1223-1230, tables 1 and 4 (male)",
    {{
        {0.0271, 0.5772, 0.285, 281.7 / 1741.0},
        {0.0162, 0.4574, 0.276, 268.9 / 1741.0},
        {0.0061, 0.7900, 0.628, 86.2 / 1741.0},
    }},
    0.0271 + 0.0162 + 0.0061,
};

const SegmentTable kDeLevaFemale{
    SegmentTableId::DeLeva1996,
    "deleva",
    "de Leva P. (1996) J. Biomech. 29(9):1223-1230, tables 1 and 4 (female)",
    {{
        {0.0255, 0.5754, 0.278, 275.1 / 1735.0},
        {0.0138, 0.4559, 0.261, 264.3 / 1735.0},
        {0.0056, 0.7474, 0.531, 78.0 / 1735.0},
    }},
    0.0255 + 0.0138 + 0.0056,
};

}  // namespace

const SegmentTable& getSegmentTable(SegmentTableId id, Sex sex) {
  if (id == SegmentTableId::Winter2009) return kWinter;
  return sex == Sex::Male ? kDeLevaMale : kDeLevaFemale;
}

const std::vector<EnumChoice<Sex>>& sexChoices() {
  static const std::vector<EnumChoice<Sex>> c{{Sex::Male, "m", "Male"},
                                              {Sex::Female, "f", "Female"}};
  return c;
}

const std::vector<EnumChoice<SegmentTableId>>& segmentTableChoices() {
  static const std::vector<EnumChoice<SegmentTableId>> c{
      {SegmentTableId::Winter2009, "winter", "Winter (2009)"},
      {SegmentTableId::DeLeva1996, "deleva", "de Leva (1996)"}};
  return c;
}

namespace {
template <class E>
std::string keyOf(const std::vector<EnumChoice<E>>& choices, E value) {
  for (const auto& c : choices)
    if (c.value == value) return c.key;
  return "?";
}

// The value of `name` (a key, or a label in lower case: "male"), else InputError naming the keys.
template <class E>
E parseChoice(const std::vector<EnumChoice<E>>& choices, const std::string& name, const char* field,
              const char* what) {
  std::string keys;
  for (const auto& c : choices) {
    std::string lower = c.label;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (name == c.key || name == lower) return c.value;
    keys += std::string(keys.empty() ? "" : " or ") + "'" + c.key + "'";
  }
  throw InputError(field, std::string(what) + " (" + field + ") = '" + name +
                              "' is not accepted: expected " + keys);
}
}  // namespace

std::string toString(SegmentTableId id) {
  return keyOf(segmentTableChoices(), id);
}

SegmentTableId parseSegmentTableId(const std::string& name) {
  return parseChoice(segmentTableChoices(), name, "table", "segment table");
}

std::string toString(Sex sex) {
  return keyOf(sexChoices(), sex);
}

Sex parseSex(const std::string& name) {
  return parseChoice(sexChoices(), name, "sex", "sex");
}

std::string toString(Segment segment) {
  switch (segment) {
    case Segment::UpperArm:
      return "upper_arm";
    case Segment::Forearm:
      return "forearm";
    case Segment::Hand:
      return "hand";
  }
  return "?";
}

}  // namespace exo
