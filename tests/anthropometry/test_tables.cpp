#include <gtest/gtest.h>

#include "exo/anthropometry/segment_tables.hpp"
#include "exo/common/check.hpp"

using namespace exo;

// Winter's table lists a "total arm" row (0.050 M); the three segments must sum to it.
TEST(SegmentTables, WinterMassFractionsSumToTheTotalArmRow) {
  const SegmentTable& t = getSegmentTable(SegmentTableId::Winter2009, Sex::Male);
  double sum = 0.0;
  for (const auto& r : t.rows) sum += r.mass_fraction;
  EXPECT_NEAR(sum, t.total_arm_mass_fraction, 1e-12);
  EXPECT_NEAR(sum, 0.050, 1e-12);
}

TEST(SegmentTables, DeLevaFractionsAreTheCitedFigures) {
  const SegmentTable& m = getSegmentTable(SegmentTableId::DeLeva1996, Sex::Male);
  const SegmentTable& f = getSegmentTable(SegmentTableId::DeLeva1996, Sex::Female);
  EXPECT_DOUBLE_EQ(m.rows[0].mass_fraction, 0.0271);
  EXPECT_DOUBLE_EQ(f.rows[0].mass_fraction, 0.0255);
  EXPECT_DOUBLE_EQ(m.rows[0].com_fraction, 0.5772);
  EXPECT_DOUBLE_EQ(f.rows[2].com_fraction, 0.7474);
  double sum_m = 0.0, sum_f = 0.0;
  for (int i = 0; i < kSegmentCount; ++i) {
    sum_m += m.rows[static_cast<std::size_t>(i)].mass_fraction;
    sum_f += f.rows[static_cast<std::size_t>(i)].mass_fraction;
  }
  EXPECT_NEAR(sum_m, 0.0494, 1e-12);  // 2.71 + 1.62 + 0.61 %
  EXPECT_NEAR(sum_f, 0.0449, 1e-12);  // 2.55 + 1.38 + 0.56 %
}

TEST(SegmentTables, EveryFractionIsAPlausibleRatio) {
  for (auto id : {SegmentTableId::Winter2009, SegmentTableId::DeLeva1996})
    for (auto sex : {Sex::Male, Sex::Female})
      for (const auto& r : getSegmentTable(id, sex).rows) {
        EXPECT_GT(r.mass_fraction, 0.0);
        EXPECT_LT(r.mass_fraction, 0.05);
        EXPECT_GT(r.com_fraction, 0.0);
        EXPECT_LT(r.com_fraction, 1.0);
        EXPECT_GT(r.gyration_fraction, 0.0);
        EXPECT_LT(r.gyration_fraction, 1.0);
        EXPECT_GT(r.length_fraction, 0.04);
        EXPECT_LT(r.length_fraction, 0.2);
      }
}

TEST(SegmentTables, NamesRoundTripAndUnknownNamesAreRejected) {
  EXPECT_EQ(parseSegmentTableId(toString(SegmentTableId::DeLeva1996)), SegmentTableId::DeLeva1996);
  EXPECT_EQ(parseSex("female"), Sex::Female);
  EXPECT_EQ(parseSex(toString(Sex::Male)), Sex::Male);
  try {
    parseSegmentTableId("dempster");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "table");
    EXPECT_NE(std::string(e.what()).find("'dempster'"), std::string::npos);
  }
  EXPECT_THROW(parseSex("x"), InputError);
}
