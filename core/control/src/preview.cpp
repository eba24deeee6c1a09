// Controller preview: the mode machine and position loop over a trajectory (see preview.hpp).
//
// Per control period k (t = k T): deliver switch commands whose latency has elapsed; read the
// shoulder angle when the high level samples it; re-plan the move when the mode machine's
// target changed; read the motor encoder (whole counts); PID + feed-forward gives the current
// (limited by the driver's current and voltage); record outputs; integrate the drive over T.
// The settle monitor then decides when a move has arrived and whether the loop failed.
#include "exo/control/preview.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/control/trapezoid.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::control {
namespace {

constexpr int kSubsteps = 4;  // RK4 steps per control period (D-CONTROL-8)

void push(PreviewSeries& s, double t, double arm, double sw, double mode, double pata, double beta,
          double captured, double tgt, double act, double cpr, double kx, double force,
          double torque, double i, const DrivePowers& pw, double ebat, double load,
          double inertial) {
  s.time_s.push_back(t);
  s.arm_rad.push_back(arm);
  s.switch_mode.push_back(sw);
  s.mode.push_back(mode);
  s.pata_rad.push_back(pata);
  s.beta_rad.push_back(beta);
  s.captured.push_back(captured);
  s.motor_target_rad.push_back(tgt);
  s.motor_actual_rad.push_back(act);
  s.motor_target_counts.push_back(std::round(tgt * cpr));
  s.motor_actual_counts.push_back(std::floor(act * cpr));
  s.nut_target_m.push_back(tgt * kx);
  s.nut_travel_m.push_back(act * kx);
  s.spring_force_N.push_back(force);
  s.assist_torque_Nm.push_back(torque);
  s.current_A.push_back(i);
  s.voltage_V.push_back(pw.voltage_V);
  s.electrical_W.push_back(pw.electrical_W);
  s.battery_W.push_back(pw.battery_W);
  s.battery_J.push_back(ebat);
  s.load_torque_Nm.push_back(load);
  s.inertial_torque_Nm.push_back(inertial);
  s.shoulder_torque_Nm.push_back(load + inertial - torque);
}

// Sums of the shoulder effort over the control periods (ShoulderEffort).
struct EffortSums {
  double sq = 0.0, sq_unassisted = 0.0;
  long long n = 0;
  void add(ShoulderEffort& e, double load, double inertial, double assist) {
    const double with = load + inertial - assist, without = load + inertial;
    sq += with * with;
    sq_unassisted += without * without;
    ++n;
    e.peak_Nm = std::max(e.peak_Nm, std::abs(with));
    e.unassisted_peak_Nm = std::max(e.unassisted_peak_Nm, std::abs(without));
    e.peak_inertial_Nm = std::max(e.peak_inertial_Nm, std::abs(inertial));
  }
  void finish(ShoulderEffort& e) const {
    if (n == 0) return;
    e.rms_Nm = std::sqrt(sq / static_cast<double>(n));
    e.unassisted_rms_Nm = std::sqrt(sq_unassisted / static_cast<double>(n));
  }
};

}  // namespace

void checkOutputRate(double output_Hz, double loop_Hz) {
  // Issue 9: one sample every n loop periods, so only loop / n is a rate the series can have
  // (1000 Hz at 2500 Hz used to give 833 Hz while the inputs said 1000; D-BAD-CLI-4).
  const double ratio = loop_Hz / output_Hz;
  const double n = std::round(ratio);
  if (n >= 1.0 && std::abs(ratio - n) <= 1e-6 * ratio) return;
  const double below = loop_Hz / std::ceil(ratio),
               above = loop_Hz / std::max(1.0, std::floor(ratio));
  throw InputError("output_Hz", "Output rate (output_Hz) = " + formatNumber(output_Hz) +
                                    " Hz is not accepted: expected the loop rate " +
                                    formatNumber(loop_Hz) +
                                    " Hz divided by a whole number; the nearest are " +
                                    formatNumber(below) + " and " + formatNumber(above) + " Hz");
}

PreviewResult runPreview(const PreviewInputs& in) {
  if (!in.mechanism) throw InputError("mechanism", "the preview needs a mechanism model");
  checkDriveParams(in.drive);
  checkLoopParams(in.loop);
  checkModeParams(in.modes);
  if (in.initial_mode < 0 || in.initial_mode > 3)
    throw InputError("initial_mode",
                     "Initial mode (initial_mode) = " + std::to_string(in.initial_mode) +
                         " is not accepted: expected 0, 1, 2 or 3");
  if (in.arm.time_s.size() < 2 || in.arm.time_s.size() != in.arm.theta_rad.size())
    throw InputError("trajectory", "the arm trajectory needs at least 2 samples of time and angle");
  const double duration = in.duration_s > 0.0 ? in.duration_s : in.arm.duration();
  requireInRange("Run duration", "duration_s", duration, kPreviewDurationMin_s,
                 kPreviewDurationMax_s, "s");
  requireInRange("Output rate", "output_Hz", in.output_Hz, 0.1, in.loop.rate_Hz, "Hz");
  checkOutputRate(in.output_Hz, in.loop.rate_Hz);
  std::vector<SwitchEvent> events = in.switches;
  for (const auto& e : events) {
    requireInRange("Switch time", "switch", e.time_s, 0.0, 1e6, "s");
    if (!isValidMode(e.mode))
      throw InputError("switch", "Switch mode (switch) = " + std::to_string(e.mode) +
                                     " is not accepted: expected -1, 0, 1, 2 or 3");
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const SwitchEvent& a, const SwitchEvent& b) { return a.time_s < b.time_s; });

  const DriveParams& dp = in.drive;
  const LoopParams& lp = in.loop;
  const double T = 1.0 / lp.rate_Hz, kx = calcNutPerMotorRad(), cpr = calcCountsPerMotorRad();
  const double band_rad = lp.settle_band_counts / cpr;
  const MotionLimits limits{lp.max_velocity_rad_s, lp.max_acceleration_rad_s2};

  PreviewResult r;
  r.target_torque_Nm = in.mechanism->targetTorque();
  // The mechanism's levels are built for one wearer and target (seed 002 eq. 7, D-PART-8): it
  // must be this one.
  const double tau_wearer = calcAssistTarget(in.wearer, in.target);
  if (std::abs(r.target_torque_Nm - tau_wearer) > 1e-9 * tau_wearer)
    throw InputError(
        "mechanism",
        "the mechanism's levels are built for tau_d = " + formatNumber(r.target_torque_Nm) +
            " N m, but this wearer's is " + formatNumber(tau_wearer) + " N m");
  // The arm's side (D-CONTROL-16): the load case is checked against this wearer here.
  const LoadMoments arm_moments = calcLoadMoments(in.wearer, in.load);
  r.effort.arm_inertia_kgm2 = calcArmInertia(in.wearer, in.load);
  EffortSums effort;
  r.stability = calcLoopStability(dp, lp);
  ModeMachine mm(*in.mechanism, in.modes);
  if (in.initial_mode > 0) mm.command(in.initial_mode, 0.0);
  DriveState s;
  s.theta_rad = mm.nutTarget() / kx;  // at rest on the initial mode's travel
  TrapezoidProfile profile(s.theta_rad);
  int version = mm.targetVersion();
  PositionController ctrl(lp);
  EnergyLedger e;
  const double ke0 = 0.0;  // starts at rest

  const auto steps = static_cast<long long>(std::ceil(duration / T - 1e-9));
  const long long arm_every = std::max(1LL, std::llround(lp.rate_Hz / in.modes.arm_sample_Hz));
  const long long out_every = std::max(1LL, std::llround(lp.rate_Hz / in.output_Hz));
  std::size_t next_event = 0;
  int switch_mode = in.initial_mode;
  std::vector<std::pair<double, int>> pending;  // (arrival time, mode) in order
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t open = kNone;  // transition being timed
  bool in_band = false;
  double in_band_since = 0.0;
  double last_good = 0.0;  // last time the loop was settled (or the move ended)
  bool was_moving = false;

  auto openTransition = [&](double t, double press, const std::string& kind, int from, int to,
                            double from_m) {
    if (open != kNone) r.transitions[open].ended = "superseded";
    Transition tr;
    tr.kind = kind;
    tr.from_mode = from;
    tr.to_mode = to;
    tr.start_s = press;
    tr.command_s = t;
    tr.from_m = from_m;
    tr.to_m = mm.nutTarget();
    tr.profile_s = profile.endTime() - t;
    r.transitions.push_back(tr);
    open = r.transitions.size() - 1;
  };
  // Battery energy at each transition's start.
  std::vector<double> start_energy;

  // Progress every 1024 control periods (0.4 s simulated at 2.5 kHz, about a millisecond of
  // computing): nothing beside the drive's RK4 steps, and Cancel lands at once (D-TASK-5).
  constexpr long long kProgressEvery = 1024;
  for (long long k = 0; k <= steps; ++k) {
    if (k % kProgressEvery == 0)
      in.progress.step(static_cast<double>(k) / static_cast<double>(steps + 1));
    const double t = static_cast<double>(k) * T;
    while (next_event < events.size() && events[next_event].time_s <= t) {
      // The paper's 74 ms is this latency, not the move (D-CONTROL-9).
      pending.emplace_back(events[next_event].time_s + in.modes.command_latency_s,
                           events[next_event].mode);
      switch_mode = events[next_event].mode;
      ++next_event;
    }
    const int mode_before = mm.mode();
    const double target_before = mm.nutTarget();
    std::string kind;
    double press = t;
    while (!pending.empty() && pending.front().first <= t + 1e-12) {
      press = pending.front().first - in.modes.command_latency_s;
      mm.command(pending.front().second, pending.front().first);
      pending.erase(pending.begin());
      kind = "switch";
    }
    const double arm = in.arm.at(t);
    if (k % arm_every == 0) {
      const bool had = mm.capture().has_value();
      mm.armSample(t, arm);
      if (!had && mm.capture()) {
        kind = "pata_rod";
        press = t;
      }
    }
    if (mm.targetVersion() != version) {
      version = mm.targetVersion();
      const ProfileSample ref = profile.at(t);
      profile = TrapezoidProfile::plan(t, ref.position, ref.velocity, mm.nutTarget() / kx, limits);
      if (kind.empty()) kind = "switch";
      openTransition(t, press, kind, mode_before, mm.mode(), target_before);
      start_energy.resize(r.transitions.size(), 0.0);
      start_energy.back() = e.battery_J;
      in_band = false;
    }
    const ProfileSample ref = profile.at(t);
    const double measured = std::floor(s.theta_rad * cpr) / cpr;  // whole encoder counts
    const double i = ctrl.update(ref.position, ref.velocity, ref.acceleration, measured,
                                 calcCurrentRange(dp, s.omega_rad_s));
    r.peak_current_A = std::max(r.peak_current_A, std::abs(i));
    if (open != kNone)
      r.transitions[open].peak_current_A =
          std::max(r.transitions[open].peak_current_A, std::abs(i));

    // Settle monitor: after the profile ends, inside the band for settle_hold_s = settled.
    const bool moving = t < profile.endTime();
    if (moving) {
      in_band = false;
      was_moving = true;
    } else {
      if (was_moving) {
        last_good = t;
        was_moving = false;
      }
      if (std::abs(profile.target() - measured) <= band_rad) {
        if (!in_band) {
          in_band = true;
          in_band_since = t;
        }
        if (t - in_band_since >= lp.settle_hold_s) {  // settle monitor, D-CONTROL-12
          last_good = t;
          if (open != kNone) {
            Transition& tr = r.transitions[open];
            tr.reached = true;
            tr.ended = "reached";
            tr.reached_s = in_band_since;
            tr.duration_s = tr.reached_s - tr.start_s;
            tr.settled_travel_m = s.theta_rad * kx;
            open = kNone;
            const bool latched = mm.ratchetLatched();
            mm.nutArrived(t);
            if (!latched && mm.ratchetLatched()) r.task_levels = mm.levels();
          }
        }
      } else {
        in_band = false;
      }
      if (!r.loop_failure.failed && t - last_good > lp.settle_timeout_s + lp.settle_hold_s) {
        r.loop_failure = {true, t,
                          "the motor did not settle within " + formatNumber(lp.settle_band_counts) +
                              " counts of its target within " + formatNumber(lp.settle_timeout_s) +
                              " s after the move ended (error " +
                              formatNumber(std::abs(profile.target() - measured) * cpr, 4) +
                              " counts at " + formatFixed(t, 3) +
                              " s): the position loop is "
                              "unstable or too weak"};
      }
    }

    const PlantContext ctx{&dp, in.mechanism, mm.beta(), arm};
    const AssistState as{s.theta_rad * kx, mm.beta(), arm};
    const double assist = in.mechanism->calcAssistTorque(as);
    const double load = calcLoadTorque(arm_moments, arm);
    const double inertial = r.effort.arm_inertia_kgm2 * calcArmAcceleration(in.arm, t);
    effort.add(r.effort, load, inertial, assist);
    if (k % out_every == 0) {
      push(r.series, t, arm, switch_mode, mm.mode(), mm.pata(), mm.beta(), mm.capture() ? 1.0 : 0.0,
           ref.position, s.theta_rad, cpr, kx, in.mechanism->calcSpringForce(as), assist, i,
           calcDrivePowers(dp, s, i), e.battery_J, load, inertial);
    }
    if (k == steps) break;
    for (int j = 0; j < kSubsteps; ++j) stepDrive(ctx, i, T / kSubsteps, s, e);
    if (!std::isfinite(s.theta_rad) || !std::isfinite(s.omega_rad_s)) {
      r.loop_failure = {true, t,
                        "the drive state became non-finite at " + formatFixed(t, 3) + " s"};
      break;
    }
    if (open != kNone) {
      Transition& tr = r.transitions[open];
      tr.energy_J = e.battery_J - start_energy[open];
    }
  }
  in.progress.step(1.0);
  effort.finish(r.effort);
  for (std::size_t n = 0; n < r.transitions.size(); ++n) {
    Transition& tr = r.transitions[n];
    if (tr.ended.empty()) tr.ended = r.loop_failure.failed ? "loop failure" : "run ended";
    if (tr.reached && tr.duration_s > 0.0) tr.mean_power_W = tr.energy_J / tr.duration_s;
  }
  // Energy of a reached transition: battery energy from its start to its settling time.
  // (Accumulated above until the period it settled in; the error is one period's draw.)
  r.energy = e;
  r.kinetic_J = 0.5 * calcShaftInertia(dp) * s.omega_rad_s * s.omega_rad_s;
  // Balance through the wire work (D-CONTROL-2).
  r.balance_residual_J = e.battery_J - (e.copper_J + e.motor_friction_J + e.transmission_J +
                                        e.driver_J + (r.kinetic_J - ke0) + e.wire_work_J);
  r.duration_s = duration;
  r.mean_battery_W = e.battery_J / duration;
  // Duty-cycle life; the paper's method is in comparePaper (D-CONTROL-13).
  r.battery_life_h =
      r.mean_battery_W > 0.0 ? dp.battery_energy_J / (dp.motors * r.mean_battery_W) / 3600.0 : 0.0;
  if (mm.capture()) {
    r.captured_pata_rad = mm.capture()->mean_rad;
    r.capture_time_s = mm.capturedAt();
  }
  r.levels = mm.levels();
  r.log = mm.log();
  r.warnings = mm.warnings();
  if (!r.stability.stable)
    r.warnings.push_back("linearised position loop is unstable: " + r.stability.summary);
  if (r.loop_failure.failed) r.warnings.push_back("simulation: " + r.loop_failure.reason);
  return r;
}

PaperComparison comparePaper(const PreviewInputs& in, const PreviewResult& r) {
  PaperComparison c;
  c.latency_s = in.modes.command_latency_s;
  double sum_step = 0, sum_t = 0, sum_e = 0;
  // Settled travel before each transition = the previous reached transition's settled travel.
  std::optional<double> last_settled;
  for (const auto& tr : r.transitions) {
    const bool level_up =
        tr.kind == "switch" && tr.from_mode >= 1 && tr.to_mode == tr.from_mode + 1;
    if (tr.reached && level_up) {
      const double step = tr.settled_travel_m - (last_settled ? *last_settled : tr.from_m);
      ++c.level_steps;
      sum_step += step;
      sum_t += tr.duration_s;
      sum_e += tr.energy_J;
      c.max_step_error_m = std::max(c.max_step_error_m, std::abs(step - torque::kLevelStep_m));
    }
    if (tr.reached) last_settled = tr.settled_travel_m;
  }
  if (c.level_steps > 0) {
    c.mean_step_m = sum_step / c.level_steps;
    c.mean_step_time_s = sum_t / c.level_steps;
    c.mean_step_energy_J = sum_e / c.level_steps;
    c.mean_step_power_W = sum_e / sum_t;
    c.paper_style_life_h =
        in.drive.battery_energy_J / (in.drive.motors * c.mean_step_power_W) / 3600.0;
  }
  return c;
}

}  // namespace exo::control
