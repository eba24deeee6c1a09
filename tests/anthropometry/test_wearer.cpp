#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exo/anthropometry/wearer.hpp"
#include "exo/common/check.hpp"

using namespace exo;

TEST(Wearer, SegmentsScaleWithStatureAndMass) {
  const Wearer w = makeWearer({1.80, 80.0, Sex::Male, SegmentTableId::Winter2009});
  const SegmentParams& ua = w.get(Segment::UpperArm);
  EXPECT_NEAR(ua.mass_kg, 0.028 * 80.0, 1e-12);
  EXPECT_NEAR(ua.length_m, 0.186 * 1.80, 1e-12);
  EXPECT_NEAR(ua.com_m, 0.436 * 0.186 * 1.80, 1e-12);
  EXPECT_NEAR(ua.gyration_m, 0.322 * 0.186 * 1.80, 1e-12);
  EXPECT_NEAR(w.armMass(), 0.050 * 80.0, 1e-12);
  EXPECT_NEAR(w.armLength(), (0.186 + 0.146 + 0.108) * 1.80, 1e-12);
}

// Every numeric wearer field: NaN, +-inf, zero, negative and absurd values are rejected with a
// message naming the field, the value and the accepted range.
struct BadWearer {
  double height_m, mass_kg;
  const char* field;
  const char* value_text;
};

class WearerBadInput : public ::testing::TestWithParam<BadWearer> {};

TEST_P(WearerBadInput, IsRejectedNamingFieldValueAndRange) {
  const BadWearer& b = GetParam();
  try {
    makeWearer({b.height_m, b.mass_kg, Sex::Male, SegmentTableId::Winter2009});
    FAIL() << "accepted " << b.field << " = " << b.value_text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.field(), b.field);
    EXPECT_NE(msg.find(std::string("(") + b.field + ") = " + b.value_text), std::string::npos)
        << msg;
    const std::string range = std::string(b.field) == "height_m" ? "1.2 to 2.3 m" : "30 to 250 kg";
    EXPECT_NE(msg.find(range), std::string::npos) << msg;
  }
}

constexpr double kInf = std::numeric_limits<double>::infinity();
INSTANTIATE_TEST_SUITE_P(
    AllFields, WearerBadInput,
    ::testing::Values(
        BadWearer{std::nan(""), 70, "height_m", "nan"}, BadWearer{kInf, 70, "height_m", "inf"},
        BadWearer{-kInf, 70, "height_m", "-inf"}, BadWearer{0.0, 70, "height_m", "0"},
        BadWearer{-1.75, 70, "height_m", "-1.75"},
        BadWearer{175.0, 70, "height_m", "175"},  // centimetres by mistake
        BadWearer{1.19, 70, "height_m", "1.19"}, BadWearer{1.75, std::nan(""), "mass_kg", "nan"},
        BadWearer{1.75, kInf, "mass_kg", "inf"}, BadWearer{1.75, 0.0, "mass_kg", "0"},
        BadWearer{1.75, -70.0, "mass_kg", "-70"}, BadWearer{1.75, 700.0, "mass_kg", "700"},
        BadWearer{1.75, 29.9, "mass_kg", "29.9"}),
    [](const auto& p) { return std::string(p.param.field) + "_" + std::to_string(p.index); });

TEST(Wearer, RangeEndsAreAccepted) {
  EXPECT_NO_THROW(makeWearer({1.20, 30.0, Sex::Female, SegmentTableId::DeLeva1996}));
  EXPECT_NO_THROW(makeWearer({2.30, 250.0, Sex::Male, SegmentTableId::DeLeva1996}));
}

TEST(Wearer, OutsideTheDeviceFitRangeIsAWarningNotAnError) {
  const FitRange fit = fitRangeBowdenCable();  // 1.65-1.85 m, seed 000
  EXPECT_TRUE(findFitWarnings({1.75, 70.0}, fit).empty());
  const auto warnings = findFitWarnings({1.95, 90.0}, fit);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("height_m"), std::string::npos);
  EXPECT_NE(warnings[0].find("1.95"), std::string::npos);
  EXPECT_NE(warnings[0].find("1.65 to 1.85 m"), std::string::npos);
  EXPECT_NO_THROW(makeWearer({1.95, 90.0}));
}
