// Seed 001 table IV (SPEC 4.2): the sign of each parameter's effect on the torque in phase I, the
// torque in phase II (the peak) and the PATA, one test per entry (18).
//
// How an effect is measured: each parameter is stepped by 10 % of its default (beta, whose
// default is 0, by 3 deg: a tenth of its +-30 deg travel) up and down, and the central difference
// of the quantity is taken.
//   * torque in phase I = tau at theta = 20 deg, in phase I for every stepped set (checked);
//   * torque in phase II = the peak torque;
//   * PATA = the angle of the peak.
// Torque effects are expressed as a fraction of the default's peak torque (6.0 N m), so both
// torque columns are judged on the scale the wearer feels.
//
// "0" (no impact), the tolerance: a 10 % step that moves the torque by less than 0.5 % of the peak
// (0.03 N m, a seventh of the 0.20 N m by which HIT-SASE's bench tells desired and measured
// peaks apart, seed 002) or the PATA by less than 1.5 deg (under half of what the same step of
// alpha does, 3.8 deg; a seventh of the 10 deg hold window that captures a task angle) has no
// visible impact. Everything larger has the sign of the difference. The measured margins are
// printed on failure; at the defaults the largest "0" is 0.35 % (r2, peak) and 0.95 deg (L_i,
// PATA), the smallest signed effect 1.04 % (beta, peak) and 2.9 deg (beta, PATA).
//
// One entry differs from the paper, by physics: r1 in phase I. The paper lists "NI"; in the
// model a larger r1 lengthens the rope path between any phase-I angle and 170 deg (dL grows by
// about 1.7 mm per mm of r1), so the spring is longer in phase I and the torque there rises by
// 1.8 % of the peak per 10 % of r1 (0.11 N m). No rope geometry can avoid this
// (docs/decisions.md D-TORQUE-B-8): the test pins the model's "+".

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "exo/common/units.hpp"
#include "exo/torque/pulley.hpp"

using namespace exo;
using namespace exo::torque;
namespace pp = exo::torque::pulley_param;

namespace {

enum class Column { PhaseI, PhaseII, Pata };
constexpr double kPhaseIAngle = 20.0 * kPi / 180.0;
constexpr double kTorqueTolerance = 0.005;  // fraction of the peak torque
constexpr double kPataTolerance = 1.5;      // deg

struct Metrics {
  double phase1 = 0.0, peak = 0.0, pata_deg = 0.0, critical = 0.0;
};

Metrics measure(const ParamValues& p) {
  const PulleyMechanism m;
  static const std::vector<double> grid = makeUniformGrid(1801);
  const Curve c = m.calcCurve(p, grid);
  EXPECT_TRUE(c.valid()) << c.invalid_reason;
  if (!c.valid()) return {};
  const CurvePeak pk = findCurvePeak(c);
  return {m.calcCurve(p, {kPhaseIAngle}).torque_Nm[0], pk.torque_Nm, radToDeg(pk.angle_rad),
          m.calcCriticalAngle(p).value_or(0.0)};
}

double stepOf(std::size_t i) {
  const ParamValues d = PulleyMechanism().defaults();
  return i == pp::kBeta ? degToRad(3.0) : 0.1 * d[i];
}

/// The effect of parameter i on a column: torque columns as a fraction of the peak, PATA in deg.
double effect(std::size_t i, Column col) {
  const ParamValues base = PulleyMechanism().defaults();
  const Metrics m0 = measure(base);
  ParamValues up = base, down = base;
  up[i] += stepOf(i);
  down[i] -= stepOf(i);
  const Metrics a = measure(up), b = measure(down);
  EXPECT_GT(a.critical, kPhaseIAngle + 0.1);  // 20 deg is in phase I for both stepped sets
  EXPECT_GT(b.critical, kPhaseIAngle + 0.1);
  switch (col) {
    case Column::PhaseI:
      return 0.5 * (a.phase1 - b.phase1) / m0.peak;
    case Column::PhaseII:
      return 0.5 * (a.peak - b.peak) / m0.peak;
    case Column::Pata:
      return 0.5 * (a.pata_deg - b.pata_deg);
  }
  return 0.0;
}

int signOf(double effect_value, Column col) {
  const double tol = col == Column::Pata ? kPataTolerance : kTorqueTolerance;
  if (std::abs(effect_value) < tol) return 0;
  return effect_value > 0.0 ? 1 : -1;
}

struct Entry {
  const char* name;  ///< parameter and column, for the test name
  std::size_t param;
  Column column;
  int expected;  ///< +1 "+", -1 "-", 0 "no impact"
};

// Seed 001 table IV.            phase I        phase II        PATA
const Entry kTable[] = {
    {"alpha_PhaseI", pp::kAlpha, Column::PhaseI, 0},
    {"alpha_PhaseII", pp::kAlpha, Column::PhaseII, -1},
    {"alpha_Pata", pp::kAlpha, Column::Pata, +1},
    {"beta_PhaseI", pp::kBeta, Column::PhaseI, 0},
    {"beta_PhaseII", pp::kBeta, Column::PhaseII, +1},
    {"beta_Pata", pp::kBeta, Column::Pata, -1},
    {"r1_PhaseI", pp::kR1, Column::PhaseI, +1},  // paper: NI; D-TORQUE-B-8 (see file comment)
    {"r1_PhaseII", pp::kR1, Column::PhaseII, +1},
    {"r1_Pata", pp::kR1, Column::Pata, 0},
    {"r2_PhaseI", pp::kR2, Column::PhaseI, 0},
    {"r2_PhaseII", pp::kR2, Column::PhaseII, 0},
    {"r2_Pata", pp::kR2, Column::Pata, 0},
    {"r3_PhaseI", pp::kR3, Column::PhaseI, +1},
    {"r3_PhaseII", pp::kR3, Column::PhaseII, 0},
    {"r3_Pata", pp::kR3, Column::Pata, 0},
    {"li_PhaseI", pp::kLi, Column::PhaseI, +1},
    {"li_PhaseII", pp::kLi, Column::PhaseII, +1},
    {"li_Pata", pp::kLi, Column::Pata, 0},
};

class SensitivityTable : public ::testing::TestWithParam<Entry> {};

}  // namespace

TEST_P(SensitivityTable, SignMatchesSeed001TableIV) {
  const Entry& e = GetParam();
  const double v = effect(e.param, e.column);
  EXPECT_EQ(signOf(v, e.column), e.expected)
      << e.name << ": effect " << v << (e.column == Column::Pata ? " deg" : " of the peak")
      << " per 10 % step";
}

INSTANTIATE_TEST_SUITE_P(Seed001, SensitivityTable, ::testing::ValuesIn(kTable),
                         [](const ::testing::TestParamInfo<Entry>& entry) {
                           return std::string(entry.param.name);
                         });
