// HIT-SASE motorised generator (seed 002, SPEC 4.3): table III wearers, free mode, levels, the
// unit correction of eq. 10, encoder counts, energy consistency.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_geometry.hpp"

using namespace exo;
using namespace exo::torque;
namespace mp = exo::torque::motorised_param;

namespace {

struct TableIIIRow {
  double mass_kg, height_m, tau_d_Nm;
};
// SPEC table III (seed 002 table III).
const TableIIIRow kTableIII[] = {
    {85, 1.75, 6.30}, {66, 1.88, 5.26}, {65, 1.65, 4.55}, {68, 1.70, 4.90}, {77, 1.75, 5.71}};

class TableIII : public ::testing::TestWithParam<TableIIIRow> {};

}  // namespace

// The low level's peak torque equals the wearer's tau_d. Tolerances: 0.1 % against the model's
// own tau_d = 0.5 tau_load(90 deg) (the PATA fixed point is solved to 1e-9 rad and the peak read
// from a 0.1 deg grid with a parabola: both far below 0.1 %); 2 % against the published tau_d,
// SPEC 3's tolerance for the wearer model itself (the Winter segment sum is 0.7-1.1 % low).
TEST_P(TableIII, LowLevelPeakTorqueEqualsTauD) {
  const TableIIIRow row = GetParam();
  const Wearer w = makeWearer({row.height_m, row.mass_kg, Sex::Male, SegmentTableId::Winter2009});
  for (double beta : {-30.0, 0.0, 30.0}) {
    const MotorisedLevels t = calcLevelTable(w, degToRad(beta), MotorisedMechanism().defaults());
    ASSERT_EQ(t.levels.size(), 4u);
    const double peak = t.levels[1].peak_torque_Nm;
    EXPECT_NEAR(peak, calcAssistTarget(w), 1e-3 * calcAssistTarget(w)) << "beta " << beta;
    EXPECT_NEAR(peak, row.tau_d_Nm, 0.02 * row.tau_d_Nm) << "beta " << beta;
  }
}

INSTANTIATE_TEST_SUITE_P(Seed002, TableIII, ::testing::ValuesIn(kTableIII));

TEST(Motorised, FreeModeGivesZeroTorqueAndEnergyEverywhere) {
  const MotorisedMechanism m;
  ParamValues p = m.defaults();
  p[mp::kLevel] = 0.0;
  for (double beta : {-30.0, 0.0, 30.0}) {
    p[mp::kBeta] = degToRad(beta);
    const Curve c = m.calcCurve(p, makeUniformGrid(1801));
    ASSERT_TRUE(c.valid()) << c.invalid_reason;
    for (std::size_t i = 0; i < c.torque_Nm.size(); ++i) {
      EXPECT_EQ(c.torque_Nm[i], 0.0);
      EXPECT_EQ(c.energy_J[i], 0.0);
    }
  }
}

TEST(Motorised, FreeModeNutPositionKeepsTheWireSlackAtEveryAngle) {
  // Level 0's nut travel is the slack limit: the spring just reaches zero extension at the
  // angle where the rope is longest, so moving the nut 0.1 mm further would tension it.
  const Wearer w = makeWearer({1.75, 77.0, Sex::Male, SegmentTableId::Winter2009});
  const MotorisedLevels t = calcLevelTable(w, 0.0, MotorisedMechanism().defaults());
  EXPECT_LT(t.levels[0].nut_travel_m, t.levels[1].nut_travel_m - 0.010);
  EXPECT_EQ(t.levels[0].peak_torque_Nm, 0.0);
}

TEST(Motorised, LevelsAreSixMillimetresOfNutTravelApart) {
  const Wearer w = makeWearer({1.70, 68.0, Sex::Male, SegmentTableId::Winter2009});
  const MotorisedLevels t = calcLevelTable(w, degToRad(10.0), MotorisedMechanism().defaults());
  for (int l = 2; l <= 3; ++l) {
    const MotorLevel& a = t.levels[static_cast<std::size_t>(l - 1)];
    const MotorLevel& b = t.levels[static_cast<std::size_t>(l)];
    EXPECT_NEAR(b.nut_travel_m - a.nut_travel_m, 0.006, 1e-15);
    EXPECT_NEAR(b.spindle_angle_rad - a.spindle_angle_rad, 12.0 * kPi, 1e-9);  // 6 spindle turns
    EXPECT_NEAR(b.motor_angle_rad - a.motor_angle_rad, 333.0 * 12.0 * kPi, 1e-6);
    // 6 turns x 333 x 1024 lines x 4 edges = 8 183 808 counts (+-1 for rounding each row).
    EXPECT_NEAR(static_cast<double>(b.encoder_counts - a.encoder_counts), 8183808.0, 1.0);
    EXPECT_GT(b.peak_torque_Nm, a.peak_torque_Nm + 0.5);  // each level adds real assistance
  }
}

TEST(Motorised, SpindleAngleHasTheCorrectedUnits) {
  // SPEC 4.3: theta_m = (2 pi / p) x_n; one pitch of nut travel is one spindle turn.
  EXPECT_NEAR(calcSpindleAngle(0.001), 2.0 * kPi, 1e-12);
  EXPECT_NEAR(calcMotorAngle(0.001), 333.0 * 2.0 * kPi, 1e-9);
  EXPECT_EQ(calcEncoderCounts(0.001), 333 * 4096);
  EXPECT_EQ(calcEncoderCounts(-0.0005), -333 * 2048);
}

TEST(Motorised, Seed002EquationsForTheSetPataStroke) {
  const ParamValues p = MotorisedMechanism().defaults();
  const Wearer w = makeWearer({1.75, 85.0, Sex::Male, SegmentTableId::Winter2009});
  for (double beta : {-30.0, -10.0, 0.0, 20.0, 30.0}) {
    const MotorisedLevels t = calcLevelTable(w, degToRad(beta), p);
    const double d = 0.040 * (std::tan(degToRad(30.0)) + std::tan(degToRad(beta)));  // eq. 1
    EXPECT_NEAR(t.pulley_travel_m, d, 1e-15);
    EXPECT_NEAR(t.pata_nut_travel_m, -d / std::tan(degToRad(45.0)), 1e-15);  // eq. 2
    // The one function of eq. 1-2 (D-ONE-15): the level table's number, bit for bit.
    EXPECT_EQ(t.pata_nut_travel_m, calcPataNutTravel(p, degToRad(beta)));
    EXPECT_EQ(calcRailPosition(0.040, degToRad(beta)), 0.040 * std::tan(degToRad(beta)));
    const double dc = d + 0.014;
    EXPECT_NEAR(t.inner_tangent_m, std::sqrt(dc * dc - 0.014 * 0.014), 1e-12);  // eq. 3-4
    // eq. 9: at the PATA the spring extension is x_n + l_0 + l_p and K (...) r = tau.
    const double ext = t.levels[1].nut_travel_m + 0.005 + t.inner_tangent_m;
    EXPECT_NEAR(12000.0 * ext * t.force_arm_m, t.target_torque_Nm, 1e-9);
    EXPECT_NEAR(t.force_arm_angle_rad, t.levels[1].pata_rad, degToRad(0.05));
  }
  EXPECT_THROW(calcLevelTable(w, degToRad(31.0), p), InputError);
}

TEST(Motorised, EnergyIsConsistentWithTheTorque) {
  const MotorisedMechanism m;
  for (int level = 1; level <= 3; ++level) {
    ParamValues p = m.defaults();
    p[mp::kLevel] = level;
    const Curve c = m.calcCurve(p, makeUniformGrid(1801));
    ASSERT_TRUE(c.valid()) << c.invalid_reason;
    const std::size_t n = c.theta_rad.size();
    double integral = 0.0, worst = 0.0, scale = 0.0;
    for (std::size_t k = n - 1; k-- > 0;) {
      integral +=
          0.5 * (c.torque_Nm[k] + c.torque_Nm[k + 1]) * (c.theta_rad[k + 1] - c.theta_rad[k]);
      const double de = c.energy_J[k] - c.energy_J[n - 1];
      worst = std::max(worst, std::abs(integral - de));
      scale = std::max(scale, std::abs(de));
    }
    EXPECT_LT(worst, 0.01 * scale) << "level " << level;  // SPEC: 1 %
  }
}

TEST(Motorised, NonIntegerLevelIsRejected) {
  const MotorisedMechanism m;
  ParamValues p = m.defaults();
  p[mp::kLevel] = 1.5;
  EXPECT_NE(m.findParamsProblem(p).find("expected 0, 1, 2 or 3"), std::string::npos);
  p[mp::kLevel] = 4.0;
  EXPECT_NE(m.findParamsProblem(p).find("level"), std::string::npos);
}

TEST(Motorised, MetadataIsComplete) {
  const MotorisedMechanism m;
  ASSERT_EQ(m.params().size(), static_cast<std::size_t>(mp::kCount));
  for (const auto& meta : m.params()) {
    EXPECT_FALSE(meta.label.empty() || meta.symbol.empty() || meta.description.empty()) << meta.key;
    EXPECT_LE(meta.min_value, meta.default_value) << meta.key;
    EXPECT_GE(meta.max_value, meta.default_value) << meta.key;
    EXPECT_GT(meta.step, 0.0) << meta.key;
  }
  EXPECT_EQ(m.findParamsProblem(m.defaults()), "");
  // Default low-level torque: 0.5 tau_load(90 deg) of the paper's 1.70 m, 70 kg reference.
  EXPECT_NEAR(m.defaults()[mp::kTauLow],
              calcAssistTarget(makeWearer({1.70, 70.0, Sex::Male, SegmentTableId::Winter2009})),
              1e-12);
}

TEST(Motorised, ForceArmMaximumLiesBeyondTheLowLevelPata) {
  // calcForceArm finds the largest L_exo on [0, 170 deg]; the low level's PATA lies before it,
  // where the spring is longer (D-TORQUE-B-5).
  const ParamValues p = MotorisedMechanism().defaults();
  const PulleyGeometry g = motorisedGeometryOf(p);
  const ForceArm fa = calcForceArm(g);
  for (int d = 0; d <= 170; ++d)
    EXPECT_LE(calcRopeState(g, degToRad(d)).moment_arm_m, fa.arm_m + 1e-15);
  const Wearer w = makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::Winter2009});
  const MotorisedLevels t = calcLevelTable(w, 0.0, p);
  EXPECT_LT(t.levels[1].pata_rad, fa.angle_rad - degToRad(5.0));
  EXPECT_LT(t.force_arm_m, fa.arm_m);
}
