// Measured ROM tables of seeds 001 and 000 against SPEC section 5's figures.

#include <gtest/gtest.h>

#include <set>

#include "exo/common/units.hpp"
#include "exo/rom/reference.hpp"

using namespace exo;
using namespace exo::rom;

namespace {
// SPEC rounds to 0.1 deg: the papers' two-decimal figures lie within 0.05 deg of it.
constexpr double kSpecRoundingDeg = 0.05 + 1e-9;
void expectRow(const MeasuredRom& r, double wo, double wo_sd, double w, double w_sd) {
  EXPECT_NEAR(radToDeg(r.without_rad), wo, kSpecRoundingDeg) << r.key;
  EXPECT_NEAR(radToDeg(r.with_rad), w, kSpecRoundingDeg) << r.key;
  if (wo_sd > 0) {
    EXPECT_NEAR(radToDeg(r.without_sd_rad), wo_sd, kSpecRoundingDeg) << r.key;
  }
  if (w_sd > 0) {
    EXPECT_NEAR(radToDeg(r.with_sd_rad), w_sd, kSpecRoundingDeg) << r.key;
  }
}
}  // namespace

TEST(Reference, HitPoseTableVAsInTheSpec) {
  const auto& t = measuredRomHitPose();
  ASSERT_EQ(t.rows.size(), 2u);
  expectRow(t.rows[0], 165.1, 2.2, 164.5, 2.2);
  expectRow(t.rows[1], 159.7, 6.3, 158.3, 7.2);
  EXPECT_EQ(t.rows[0].key, "sagittal_fe");
  EXPECT_NE(t.source.find("table V"), std::string::npos);
}

TEST(Reference, BowdenCableTable2AsInTheSpec) {
  const auto& t = measuredRomBowdenCable();
  ASSERT_EQ(t.rows.size(), 6u);
  // SPEC gives the means only; SDs are the paper's.
  expectRow(t.rows[0], 155.2, 0, 150.7, 0);
  expectRow(t.rows[1], 45.2, 0, 34.9, 0);
  expectRow(t.rows[2], 140.5, 0, 136.6, 0);
  expectRow(t.rows[3], 36.0, 0, 17.2, 0);
  expectRow(t.rows[4], 77.2, 0, 75.0, 0);
  expectRow(t.rows[5], 64.6, 0, 55.8, 0);
  EXPECT_NEAR(radToDeg(t.rows[3].with_sd_rad), 1.84, 1e-9);
  EXPECT_NE(t.source.find("table 2"), std::string::npos);
}

TEST(Reference, EveryRowHasASourceAUniqueKeyAndTheDeviceNeverAddsRom) {
  std::set<std::string> keys;
  for (const MeasuredRomTable* t : measuredRomTables()) {
    EXPECT_FALSE(t->source.empty());
    EXPECT_FALSE(t->method.empty());
    for (const auto& r : t->rows) {
      EXPECT_TRUE(keys.insert(t->id + "/" + r.key).second) << r.key;
      EXPECT_LT(r.with_rad, r.without_rad) << r.key;  // both papers: with <= without
      EXPECT_GT(r.with_sd_rad, 0.0) << r.key;
    }
  }
  EXPECT_EQ(keys.size(), 8u);
}
