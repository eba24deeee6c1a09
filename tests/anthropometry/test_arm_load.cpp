#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/table_comparison.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

using namespace exo;

namespace {
Wearer defaultWearer() {
  return makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::Winter2009});
}
}  // namespace

// SPEC table III (seed 002): tau_d = 0.5 tau_load(90 deg), straight arm, no tool, within 2 %.
// The residual is the Winter segment sum (0.0420 M H) against the paper's 0.0424 M H.
struct TableIIIRow {
  double mass_kg, height_m, tau_d_Nm;
};
class TableIII : public ::testing::TestWithParam<TableIIIRow> {};

TEST_P(TableIII, TargetTorqueWithinTwoPercent) {
  const TableIIIRow r = GetParam();
  const double tau = calcAssistTarget(makeWearer({r.height_m, r.mass_kg}));
  EXPECT_NEAR(tau, r.tau_d_Nm, 0.02 * r.tau_d_Nm) << "computed " << tau;
}

INSTANTIATE_TEST_SUITE_P(Seed002, TableIII,
                         ::testing::Values(TableIIIRow{85, 1.75, 6.30}, TableIIIRow{66, 1.88, 5.26},
                                           TableIIIRow{65, 1.65, 4.55}, TableIIIRow{68, 1.70, 4.90},
                                           TableIIIRow{77, 1.75, 5.71}),
                         [](const auto& p) {
                           return "W" + std::to_string(static_cast<int>(p.param.mass_kg));
                         });

TEST(ArmLoad, StraightArmFormulaEqualsGeneralModelAtZeroElbowFlexion) {
  const Wearer w = defaultWearer();
  const auto& s = w.segments;
  // g sin(theta) sum m_i d_i, with d_i the COM distance from the shoulder along the straight arm.
  const double moment = s[0].mass_kg * s[0].com_m + s[1].mass_kg * (s[0].length_m + s[1].com_m) +
                        s[2].mass_kg * (s[0].length_m + s[1].length_m + s[2].com_m);
  const double tool = 2.0, dt = 0.65;
  LoadCase load;
  load.tool_mass_kg = tool;
  load.tool_distance_m = dt;
  for (double deg = 0.0; deg <= 180.0; deg += 7.5) {
    const double th = degToRad(deg);
    EXPECT_NEAR(calcLoadTorque(w, LoadCase{}, th), kGravity * std::sin(th) * moment, 1e-12);
    EXPECT_NEAR(calcLoadTorque(w, load, th), kGravity * std::sin(th) * (moment + tool * dt), 1e-12);
  }
}

TEST(ArmLoad, StraightArmWithoutToolIsSymmetricAbout90Degrees) {
  const Wearer w = defaultWearer();
  for (double d = 0.0; d <= 90.0; d += 1.0)
    EXPECT_NEAR(calcLoadTorque(w, {}, degToRad(90.0 - d)),
                calcLoadTorque(w, {}, degToRad(90.0 + d)), 1e-12);
  const LoadPeak p = calcLoadPeak(calcLoadMoments(w, {}));
  EXPECT_NEAR(radToDeg(p.angle_rad), 90.0, 1e-9);
}

TEST(ArmLoad, ElbowFlexionMovesThePeakEarlierAndMatchesAGridSearch) {
  const Wearer w = defaultWearer();
  LoadCase load;
  load.elbow_flexion_rad = degToRad(90.0);
  const LoadMoments m = calcLoadMoments(w, load);
  const LoadPeak p = calcLoadPeak(m);
  double best = -1.0, best_t = 0.0;
  for (double t : makeAngleGrid(degToRad(0.01), kPi)) {
    const double v = calcLoadTorque(m, t);
    if (v > best) best = v, best_t = t;
  }
  EXPECT_NEAR(p.torque_Nm, best, 1e-6);
  EXPECT_NEAR(p.angle_rad, best_t, degToRad(0.02));
  EXPECT_LT(radToDeg(p.angle_rad), 90.0);  // the forearm points up first
  // At theta = 0 with the forearm horizontal the forearm and hand moment alone acts.
  EXPECT_NEAR(calcLoadTorque(m, 0.0), kGravity * m.distal_kgm, 1e-12);
}

TEST(ArmLoad, ToolAtTheHandComEqualsExplicitDistance) {
  const Wearer w = defaultWearer();
  const auto& s = w.segments;
  LoadCase a, b;
  a.tool_mass_kg = b.tool_mass_kg = 1.5;
  a.elbow_flexion_rad = b.elbow_flexion_rad = degToRad(40.0);
  b.tool_distance_m = s[0].length_m + s[1].length_m + s[2].com_m;
  for (double deg : {10.0, 60.0, 120.0})
    EXPECT_NEAR(calcLoadTorque(w, a, degToRad(deg)), calcLoadTorque(w, b, degToRad(deg)), 1e-12);
}

TEST(ArmLoad, ArmBorneDeviceMassAddsItsOwnMoment) {
  // Seed 000: the arm link and cuff, 0.08 kg, cost about 0.1 N m. The paper gives no position;
  // 0.1 N m / (0.08 kg x 9.81) = 0.127 m, so the part sits 0.13 m from the shoulder along the
  // upper arm (0.40 of this wearer's 0.326 m upper arm): by hand 0.08 x 9.81 x 0.13 = 0.102 N m.
  const Wearer w = defaultWearer();
  LoadCase load;
  load.device_masses.push_back({"cuff", 0.08, 0.13});
  const double extra = calcLoadTorque(w, load, kPi / 2) - calcLoadTorque(w, {}, kPi / 2);
  EXPECT_NEAR(extra, kGravity * 0.08 * 0.13, 1e-12);
  EXPECT_NEAR(extra, 0.102, 0.001);
  EXPECT_NEAR(calcArmInertia(w, load) - calcArmInertia(w, {}), 0.08 * 0.13 * 0.13, 1e-12);
}

TEST(ArmLoad, AForearmPartMovesWithElbowFlexion) {
  // issue 12: a forearm part goes into both moments, as the forearm's own mass does.
  const Wearer w = defaultWearer();
  const double L = w.get(Segment::UpperArm).length_m;
  for (double elbow_deg : {0.0, 45.0, 90.0, 130.0}) {
    LoadCase alone, with;
    alone.elbow_flexion_rad = with.elbow_flexion_rad = degToRad(elbow_deg);
    with.device_masses.push_back({"wrist cuff", 0.1, 0.2, ArmSegment::kForearm});
    for (double deg : {30.0, 90.0, 120.0}) {
      const double t = degToRad(deg), t2 = t + degToRad(elbow_deg);
      // The part's horizontal distance from the shoulder: L sin(theta) + 0.2 sin(theta + phi).
      EXPECT_NEAR(calcLoadTorque(w, with, t) - calcLoadTorque(w, alone, t),
                  0.1 * kGravity * (L * std::sin(t) + 0.2 * std::sin(t2)), 1e-12);
    }
    const double c = std::cos(degToRad(elbow_deg));
    EXPECT_NEAR(calcArmInertia(w, with) - calcArmInertia(w, alone),
                0.1 * (L * L + 0.04 + 2.0 * L * 0.2 * c), 1e-12);
  }
  LoadCase past_wrist;
  past_wrist.device_masses.push_back({"glove", 0.1, 0.35, ArmSegment::kForearm});
  try {
    checkLoadCase(w, past_wrist);
    FAIL() << "a part past the wrist was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "device_distance_m");
    EXPECT_NE(std::string(e.what()).find("forearm"), std::string::npos) << e.what();
  }
}

TEST(ArmLoad, InertiaOfAStraightArmIsTheParallelAxisSum) {
  const Wearer w = defaultWearer();
  const auto& s = w.segments;
  const double d1 = s[0].com_m, d2 = s[0].length_m + s[1].com_m,
               d3 = s[0].length_m + s[1].length_m + s[2].com_m;
  const double expected = s[0].inertiaCom() + s[0].mass_kg * d1 * d1 + s[1].inertiaCom() +
                          s[1].mass_kg * d2 * d2 + s[2].inertiaCom() + s[2].mass_kg * d3 * d3;
  EXPECT_NEAR(calcArmInertia(w, {}), expected, 1e-12);
  LoadCase bent;
  bent.elbow_flexion_rad = degToRad(90.0);
  EXPECT_LT(calcArmInertia(w, bent), expected);  // flexing brings mass closer to the shoulder
  EXPECT_GT(calcArmInertia(w, {}), 0.2);         // about 0.3 kg m^2 for 70 kg, 1.75 m
  EXPECT_LT(calcArmInertia(w, {}), 0.5);
}

// Winter and de Leva for one wearer (1.75 m, 70 kg, male), both figures stated: Winter's
// segment sum gives tau_load(90) = 10.30 N m, de Leva 10.17 N m: de Leva's lighter arm (4.94 %
// against 5.0 % of body mass) with its more distal upper-arm COM nearly cancel. Within 2 %.
TEST(ArmLoad, WinterVersusDeLevaForOneWearer) {
  const double winter =
      calcLoadTorque(makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::Winter2009}), {}, kPi / 2);
  const double deleva =
      calcLoadTorque(makeWearer({1.75, 70.0, Sex::Male, SegmentTableId::DeLeva1996}), {}, kPi / 2);
  EXPECT_NEAR(winter, 10.30, 0.005);
  EXPECT_NEAR(deleva, 10.17, 0.005);
  EXPECT_NEAR(deleva / winter, 1.0, 0.02);
}

struct BadLoad {
  const char* field;
  LoadCase load;
};
class LoadBadInput : public ::testing::TestWithParam<BadLoad> {};

TEST_P(LoadBadInput, IsRejectedNamingTheField) {
  const BadLoad& b = GetParam();
  try {
    calcLoadTorque(defaultWearer(), b.load, 1.0);
    FAIL() << "accepted bad " << b.field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), b.field);
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos);
  }
}

namespace {
LoadCase withElbow(double v) {
  LoadCase l;
  l.elbow_flexion_rad = v;
  return l;
}
LoadCase withTool(double m, std::optional<double> d = std::nullopt) {
  LoadCase l;
  l.tool_mass_kg = m;
  l.tool_distance_m = d;
  return l;
}
LoadCase withDevice(double m, double d) {
  LoadCase l;
  l.device_masses.push_back({"cuff", m, d});
  return l;
}
const double kNan = std::nan("");
const double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string badLoadName(const ::testing::TestParamInfo<BadLoad>& info) {
  return std::string(info.param.field) + "_" + std::to_string(info.index);
}

INSTANTIATE_TEST_SUITE_P(
    AllFields, LoadBadInput,
    ::testing::Values(
        BadLoad{"elbow_flexion_rad", withElbow(kNan)},
        BadLoad{"elbow_flexion_rad", withElbow(-0.1)},
        BadLoad{"elbow_flexion_rad", withElbow(degToRad(170))},
        BadLoad{"elbow_flexion_rad", withElbow(kInf)}, BadLoad{"tool_mass_kg", withTool(kNan)},
        BadLoad{"tool_mass_kg", withTool(-1)}, BadLoad{"tool_mass_kg", withTool(300)},
        BadLoad{"tool_mass_kg", withTool(kInf)}, BadLoad{"tool_distance_m", withTool(1, kNan)},
        BadLoad{"tool_distance_m", withTool(1, 0.0)}, BadLoad{"tool_distance_m", withTool(1, -0.5)},
        BadLoad{"tool_distance_m", withTool(1, 7.0)},
        BadLoad{"device_mass_kg", withDevice(kNan, 0.1)},
        BadLoad{"device_mass_kg", withDevice(-0.1, 0.1)},
        BadLoad{"device_mass_kg", withDevice(50, 0.1)},
        BadLoad{"device_distance_m", withDevice(0.1, kNan)},
        BadLoad{"device_distance_m", withDevice(0.1, -0.01)},
        BadLoad{"device_distance_m", withDevice(0.1, 0.45)}),  // past the elbow
    badLoadName);

TEST(AngleGrid, CoversTheRangeInclusiveAndRejectsBadSteps) {
  const auto g = makeAngleGrid(degToRad(1.0), kPi);
  ASSERT_EQ(g.size(), 181u);
  EXPECT_DOUBLE_EQ(g.front(), 0.0);
  EXPECT_NEAR(g.back(), kPi, 1e-12);
  EXPECT_EQ(makeAngleGrid(degToRad(0.1), kPi).size(), 1801u);
  EXPECT_EQ(makeAngleGrid(degToRad(7.0), kPi).back(), kPi);  // 180 is not a multiple of 7
  EXPECT_THROW(makeAngleGrid(0.0, kPi), InputError);
  EXPECT_THROW(makeAngleGrid(-0.1, kPi), InputError);
  EXPECT_THROW(makeAngleGrid(std::nan(""), kPi), InputError);
}

TEST(ArmLoad, TheTwoSegmentTablesSideBySideAreEachTablesOwnLoad) {
  const WearerSpec spec{1.75, 70.0, Sex::Male, SegmentTableId::DeLeva1996};
  LoadCase load;
  load.tool_mass_kg = 1.0;
  const auto both = compareSegmentTables(spec, load);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].table, SegmentTableId::Winter2009);  // Winter first, whatever spec says
  EXPECT_EQ(both[1].table, SegmentTableId::DeLeva1996);
  for (const TableLoad& t : both) {
    WearerSpec s = spec;
    s.table = t.table;
    const Wearer w = makeWearer(s);
    EXPECT_NEAR(t.load_90_Nm, calcLoadTorque(w, load, degToRad(90.0)), 1e-12);
    EXPECT_NEAR(t.peak.torque_Nm, calcLoadTorque(w, load, t.peak.angle_rad), 1e-12);
    EXPECT_NEAR(t.peak.angle_rad, degToRad(90.0), 1e-9);  // straight arm, tool at the hand
  }
  // Without the tool Winter's 1.75 m, 70 kg man is SPEC's 10.30 N m; the tables differ.
  const auto bare = compareSegmentTables(spec, LoadCase{});
  EXPECT_NEAR(bare[0].load_90_Nm, 10.30, 0.005);
  EXPECT_GT(std::abs(bare[0].load_90_Nm - bare[1].load_90_Nm), 0.05);
  EXPECT_THROW(compareSegmentTables({0.5, 70.0, Sex::Male, SegmentTableId::Winter2009}, {}),
               InputError);
}

// Issue 11 (D-BENCH-3): the load curve takes its sines from one sincos per block and a step
// table on uniform grids; every sample stays within 1e-12 N m of the direct formula, for the
// lightest and the heaviest wearers and tools, on uniform grids of the studio and the CLI and on
// grids the table must not be used for (uneven steps, a sample off its step, a short grid).
TEST(LoadCurve, MatchesTheDirectFormulaWithin1e12NmOnEveryGrid) {
  std::vector<std::vector<double>> grids = {
      makeAngleGrid(degToRad(0.1), kPi), makeAngleGrid(degToRad(1.0), kPi),
      makeAngleGrid(degToRad(0.01), kPi), makeAngleGrid(degToRad(0.5), degToRad(170.0))};
  std::vector<double> offset;  // a uniform grid that does not start at 0
  for (int i = 0; i < 700; ++i) offset.push_back(0.3 + i * degToRad(0.2));
  grids.push_back(offset);
  std::vector<double> uneven;
  for (int i = 0; i < 600; ++i) uneven.push_back(kPi * (i / 599.0) * (i / 599.0));
  grids.push_back(uneven);
  std::vector<double> nudged = makeAngleGrid(degToRad(0.1), kPi);
  nudged[700] += 1e-9;  // one sample off its step: its block is evaluated directly
  grids.push_back(nudged);
  grids.push_back({0.0, 0.5, 1.0});
  struct Case {
    WearerSpec wearer;
    double elbow_deg, tool_kg;
  };
  const std::vector<Case> cases = {{{1.75, 70.0}, 30.0, 1.0},
                                   {{1.20, 30.0, Sex::Female, SegmentTableId::DeLeva1996}, 0, 0},
                                   {{2.30, 250.0}, 150.0, 25.0},
                                   {{1.62, 58.0, Sex::Female}, 90.0, 2.3}};
  for (const Case& c : cases) {
    const Wearer w = makeWearer(c.wearer);
    LoadCase load;
    load.elbow_flexion_rad = degToRad(c.elbow_deg);
    load.tool_mass_kg = c.tool_kg;
    const LoadMoments m = calcLoadMoments(w, load);
    for (const auto& grid : grids) {
      const std::vector<double> tau = calcLoadCurve(w, load, grid);
      ASSERT_EQ(tau.size(), grid.size());
      double worst = 0.0;
      for (std::size_t i = 0; i < grid.size(); ++i)
        worst = std::max(worst, std::abs(tau[i] - calcLoadTorque(m, grid[i])));
      EXPECT_LE(worst, 1e-12) << c.wearer.mass_kg << " kg, " << grid.size() << " samples";
    }
  }
}

// D-ONE-15: the 50 % share and the 90 deg reference angle are written once.
TEST(ArmLoad, TheAssistTargetIsTheShareOfTheLoadAtTheReferenceAngle) {
  EXPECT_EQ(kAssistShare, 0.5);
  EXPECT_EQ(kAssistReferenceAngleRad, kPi / 2.0);
  EXPECT_EQ(describeAssistShare(), "50 %");
  const Wearer w = makeWearer({1.75, 85.0});
  EXPECT_EQ(calcReferenceLoad(w), calcLoadTorque(w, LoadCase{}, kPi / 2.0));
  EXPECT_EQ(calcAssistTarget(w), kAssistShare * calcReferenceLoad(w));
  LoadCase tool;
  tool.tool_mass_kg = 1.0;
  EXPECT_EQ(calcAssistTarget(w, {true, 1.0, {}}), 0.5 * calcLoadTorque(w, tool, kPi / 2.0));
  EXPECT_EQ(calcAssistTarget(w, {false, 1.0, {}}), calcAssistTarget(w));  // the tool not chosen
}
