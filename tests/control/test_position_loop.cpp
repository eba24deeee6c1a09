// Position loop: designed gains, step responses on the drive model, and instability found by
// both the discrete-time eigenvalue check and the simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/position_loop.hpp"
#include "exo/control/preview.hpp"
#include "test_models.hpp"

using namespace exo;
using namespace exo::control;

namespace {

struct StepResult {
  double overshoot_rad = 0.0;  ///< largest excursion beyond the target
  double settle_s =
      -1.0;  ///< last time the error left a +-2 % (or 5 count) band; -1 = never settled
  double final_error_rad = 0.0;
  double peak_current_A = 0.0;
};

// A raw step of the reference (no profile) of `step_rad` at t = 0 against a constant spring
// force, sampled and quantised exactly as the preview does, for `duration` s.
StepResult runStep(const LoopParams& lp, double step_rad, double force_N, double duration = 0.6) {
  const DriveParams dp;
  const fakes::ConstantForce spring(force_N);
  const PlantContext c{&dp, &spring, 0.0, 0.0};
  PositionController ctrl(lp);
  DriveState s;
  EnergyLedger e;
  const double T = 1.0 / lp.rate_Hz, cpr = calcCountsPerMotorRad();
  const double band = std::max(0.02 * std::abs(step_rad), 5.0 / cpr);
  StepResult r;
  double last_out = 0.0;
  const long long n = std::llround(duration / T);
  for (long long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * T;
    const double meas = std::floor(s.theta_rad * cpr) / cpr;
    const double i = ctrl.update(step_rad, 0.0, 0.0, meas, calcCurrentRange(dp, s.omega_rad_s));
    r.peak_current_A = std::max(r.peak_current_A, std::abs(i));
    for (int j = 0; j < 4; ++j) stepDrive(c, i, T / 4, s, e);
    const double err = s.theta_rad - step_rad;
    r.overshoot_rad = std::max(r.overshoot_rad, step_rad > 0 ? err : -err);
    if (std::abs(err) > band) last_out = t + T;
  }
  r.settle_s = last_out < duration - 0.1 ? last_out : -1.0;
  r.final_error_rad = s.theta_rad - step_rad;
  return r;
}

}  // namespace

TEST(PositionLoop, DesignedGainsPlaceATriplePole) {
  const DriveParams d;
  const LoopParams p = designGains(d, 30.0);
  const double J = calcShaftInertia(d), kt = d.torque_constant_Nm_per_A, w = 2 * kPi * 30.0;
  EXPECT_NEAR(p.kp_A_per_rad * kt, 3 * J * w * w, 1e-15);
  EXPECT_NEAR(p.ki_A_per_rad_s * kt, J * w * w * w, 1e-12);
  EXPECT_NEAR(p.kd_A_s_per_rad * kt, 3 * J * w, 1e-15);
  EXPECT_NEAR(p.ka_A_s2_per_rad, J / kt, 1e-18);
  // Sampled at 2.5 kHz the loop is stable; a continuous triple pole at -w maps near
  // z = exp(-w T) = 0.927, moved outwards by the derivative filter and the sampling.
  const StabilityReport s = calcLoopStability(d, p);
  EXPECT_TRUE(s.stable) << s.summary;
  EXPECT_GT(s.spectral_radius, std::exp(-w / 2500.0) - 0.01);
  EXPECT_LT(s.spectral_radius, 0.99);
}

TEST(PositionLoop, EigenvaluesMatchTheContinuousDesignAtAHighRate) {
  // At 100 kHz with a fast derivative filter the sampled loop approaches the continuous one:
  // three poles near exp(-w T) (a triple pole splits as the cube root of the perturbation,
  // hence the loose 2e-3 bound on |z|) and the derivative-filter pole far inside.
  const DriveParams d;
  LoopParams p = designGains(d, 30.0);
  p.rate_Hz = 100000.0;
  p.derivative_cutoff_Hz = 20000.0;
  const StabilityReport s = calcLoopStability(d, p);
  int near = 0;
  for (const auto& z : s.poles)
    if (std::abs(std::abs(z) - std::exp(-2 * kPi * 30.0 / 100000.0)) < 2e-3) ++near;
  EXPECT_EQ(near, 3) << s.summary;
}

TEST(PositionLoop, SmallStepSettlesWithBoundedOvershoot) {
  // 1 rad (652 counts) step against the level-1 spring force (~260 N): stays linear (peak
  // current below the limit). The PID's zeros give overshoot even with a triple pole: the
  // continuous design gives 21 % (25 % without the derivative kick); the sampled loop with its
  // filtered derivative measured 18 %. Bound 25 %; settling within 2 % in 0.1 s (measured
  // 0.05 s; 0.1 s is about 3 time constants of the 30 Hz triple pole).
  const StepResult r = runStep(defaultLoopParams(), 1.0, 260.0);
  EXPECT_LT(r.peak_current_A, 0.7);
  EXPECT_LT(r.overshoot_rad, 0.25) << r.overshoot_rad;
  EXPECT_GT(r.settle_s, 0.0);
  EXPECT_LT(r.settle_s, 0.1) << r.settle_s;
  EXPECT_LT(std::abs(r.final_error_rad), 5.0 / calcCountsPerMotorRad());
}

TEST(PositionLoop, LargeStepSaturatesAndStillSettles) {
  // 50 rad step: the demand saturates at the voltage limit (0.735 A at rest); anti-windup keeps
  // the overshoot small (measured 1.5 % of the step, bound 5 %) and the loop settles within 2 %
  // in 0.15 s (measured 0.057 s).
  const StepResult r = runStep(defaultLoopParams(), 50.0, 260.0, 1.0);
  EXPECT_GT(r.peak_current_A, 0.7);
  EXPECT_LT(r.overshoot_rad, 2.5) << r.overshoot_rad;
  EXPECT_GT(r.settle_s, 0.0);
  EXPECT_LT(r.settle_s, 0.15) << r.settle_s;
}

TEST(PositionLoop, InstabilityIsFoundByEigenvaluesAndBySimulationAlike) {
  // Scale the designed PID gains by s. The eigenvalue check gives the stability boundary s*;
  // the simulation (preview with its settle monitor) must agree away from the boundary:
  // stable at 0.7 s*, failed at 1.4 s* (the margin covers friction, quantisation and the
  // current limit, which the linearised loop leaves out).
  const DriveParams d;
  auto scaled = [&](double s) {
    LoopParams p = defaultLoopParams();
    p.kp_A_per_rad *= s;
    p.ki_A_per_rad_s *= s;
    p.kd_A_s_per_rad *= s;
    return p;
  };
  double lo = 1.0, hi = 1.0;
  while (calcLoopStability(d, scaled(hi)).stable) hi *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (calcLoopStability(d, scaled(mid)).stable ? lo : hi) = mid;
  }
  const double boundary = lo;
  EXPECT_GT(boundary, 2.0);  // the default gains have a gain margin above 2 (measured 7.3)
  for (double f : {0.7, 1.4}) {
    PreviewInputs in;
    in.wearer = fakes::testWearer();
    in.mechanism = &fakes::motorised();
    in.loop = scaled(f * boundary);
    in.arm = makeScript("levels").arm;
    in.initial_mode = 1;
    in.switches = {{0.1, 2}};
    // The 6 mm level step is a 15.03 s move; the monitor judges the loop after it ends and
    // gives up 1 s later, so 17.5 s covers both verdicts.
    in.duration_s = 17.5;
    const PreviewResult r = runPreview(in);
    const bool eig_stable = r.stability.stable;
    EXPECT_EQ(eig_stable, f < 1.0) << r.stability.summary;
    EXPECT_EQ(r.loop_failure.failed, f > 1.0) << f << " " << r.loop_failure.reason;
    if (f > 1.0) {
      bool warned = false;
      for (const auto& w : r.warnings) warned |= w.find("unstable") != std::string::npos;
      EXPECT_TRUE(warned);
    }
  }
}

TEST(PositionLoop, ClearlyWrongGainsAreFlaggedBothWays) {
  // Negative proportional gain (positive feedback) and a derivative gain that overdrives the
  // sampled loop.
  for (int which = 0; which < 2; ++which) {
    PreviewInputs in;
    in.wearer = fakes::testWearer();
    in.mechanism = &fakes::motorised();
    if (which == 0)
      in.loop.kp_A_per_rad = -0.5;
    else
      in.loop.kd_A_s_per_rad *= 40.0;
    in.arm = makeScript("levels").arm;
    in.initial_mode = 1;
    in.switches = {{0.1, 2}};
    in.duration_s = 17.5;  // as above
    const PreviewResult r = runPreview(in);
    EXPECT_FALSE(r.stability.stable) << which;
    EXPECT_TRUE(r.loop_failure.failed) << which;
  }
}

TEST(PositionLoop, ParametersAreChecked) {
  LoopParams p = defaultLoopParams();
  EXPECT_NO_THROW(checkLoopParams(p));
  p.derivative_cutoff_Hz = 1300.0;  // above half the 2.5 kHz rate
  EXPECT_THROW(checkLoopParams(p), InputError);
  EXPECT_TRUE(setLoopParam(p, "rate_Hz", 5000.0));
  EXPECT_NO_THROW(checkLoopParams(p));
  EXPECT_THROW(setLoopParam(p, "rate_Hz", 0.0), InputError);
  EXPECT_FALSE(setLoopParam(p, "nope", 0.0));
}
