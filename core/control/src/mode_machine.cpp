// Mode machine, PATA capture and ratchet (seed 002 section II-C); see mode_machine.hpp.
#include "exo/control/mode_machine.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/control/param_fields.hpp"

namespace exo::control {
namespace {
DisplayUnit unit(const char* si, const char* sym, double scale) {
  return {si, sym, scale};
}

const std::vector<ParamField<ModeParams>>& fields() {
  using P = ModeParams;
  static const std::vector<ParamField<P>> f = {
      {{"window_s", "Capture window", "w", unit("s", "s", 1), kHoldWindowS, 0.1, 10, 0.1, 2,
        "PATA capture window length (HIT-SASE: 1 s)"},
       &P::window_s},
      {{"max_spread_rad", "Capture spread limit", "max-min", units::degree(), kHoldSpreadRad,
        degToRad(0.5), degToRad(45.0), degToRad(0.5), 1,
        "A window is held when max - min is below this (HIT-SASE: 10 deg)"},
       &P::max_spread_rad},
      {{"free_slack_m", "Free-mode slack", "s_f", units::millimetre(), 1e-3, 0.0, 10e-3, 0.1e-3, 1,
        "Free mode parks the nut this far below the torque model's slack limit (assumption)"},
       &P::free_slack_m},
      {{"nut_min_m", "Stroke lower end", "x_min", units::millimetre(), -80e-3, -200e-3, 0.0, 1e-3,
        0, "Lowest nut travel (assumption)"},
       &P::nut_min_m},
      {{"nut_max_m", "Stroke upper end", "x_max", units::millimetre(), 50e-3, 0.0, 200e-3, 1e-3, 0,
        "Highest nut travel (assumption)"},
       &P::nut_max_m},
      {{"command_latency_s", "Command latency", "t_c", unit("s", "ms", 1e3), 0.074, 0.0, 1.0, 0.001,
        0, "Switch to motor command; HIT-SASE measured 73.72 +- 36.68 ms, used as given"},
       &P::command_latency_s},
      {{"arm_sample_Hz", "Joint encoder rate", "f_a", unit("Hz", "Hz", 1), 100, 10, 2500, 10, 0,
        "Rate at which the high level reads the shoulder angle (assumption)"},
       &P::arm_sample_Hz},
      {{"arm_encoder_counts", "Joint encoder counts", "n_a", units::dimensionless(), 4096, 64,
        1 << 20, 1, 0, "Per turn: KN35 1024 P/R read in quadrature (as in HIT-SASE)"},
       &P::arm_encoder_counts},
  };
  return f;
}
}  // namespace

const std::vector<ParamMeta>& modeParams() {
  static const std::vector<ParamMeta> m = metasOf(fields());
  return m;
}

void checkModeParams(const ModeParams& p) {
  checkFields(fields(), p);
}

bool setModeParam(ModeParams& p, const std::string& key, double value_si) {
  return setField(fields(), p, key, value_si);
}

std::vector<double> modeParamValues(const ModeParams& p) {
  return valuesOf(fields(), p);
}

bool isValidMode(int mode) {
  return mode >= -1 && mode <= 3;
}

ModeTravelTable calcModeTravelTable(const AssistModel& m, const ModeParams& p, double beta_rad,
                                    std::vector<std::string>* warnings) {
  // Level and free travels from the mechanism (core/torque's calcLevelTable), D-CONTROL-14.
  const ModeTravels mt = m.calcModeTravels(beta_rad);
  ModeTravelTable t;
  t.beta_rad = beta_rad;
  t.pata_rad = mt.pata_rad;
  t.taut_m = mt.slack_limit_m;
  t.free_m = std::max(p.nut_min_m, t.taut_m - p.free_slack_m);
  if (mt.level_m[0] < p.nut_min_m || mt.level_m[0] > p.nut_max_m)
    throw InputError("target_torque_Nm",
                     "Level torque (target_torque_Nm) = " + formatNumber(m.targetTorque()) +
                         " N m is not accepted: level 1 needs nut travel " +
                         formatNumber(mt.level_m[0] * 1e3, 4) + " mm, outside the stroke " +
                         formatNumber(p.nut_min_m * 1e3) + " to " +
                         formatNumber(p.nut_max_m * 1e3) + " mm");
  for (std::size_t i = 0; i < 3; ++i) {
    double x = mt.level_m[i];
    t.torque_Nm[i] = mt.peak_torque_Nm[i];
    if (x > p.nut_max_m) {
      if (warnings)
        warnings->push_back("level " + std::to_string(i + 1) + " needs nut travel " +
                            formatNumber(x * 1e3, 4) + " mm beyond the stroke end " +
                            formatNumber(p.nut_max_m * 1e3, 4) + " mm: clamped");
      x = p.nut_max_m;
      t.torque_Nm[i] = m.calcAssistTorque({x, beta_rad, t.pata_rad});
    }
    t.travel_m[i] = x;
  }
  return t;
}

ModeMachine::ModeMachine(const AssistModel& m, const ModeParams& p)
    : model_(m), p_(p), tracker_(p.window_s, p.max_spread_rad) {
  checkModeParams(p_);
  beta_ = model_.betaRange().first;
  rebuildTable();
  target_m_ = table_.free_m;
}

void ModeMachine::note(double t, const std::string& what) {
  log_.push_back(formatFixed(t, 3) + " s: " + what);
}

void ModeMachine::rebuildTable() {
  table_ = calcModeTravelTable(model_, p_, beta_, &warnings_);
}

void ModeMachine::setTarget(double x) {
  if (x == target_m_) return;
  target_m_ = x;
  ++version_;
}

double ModeMachine::targetForMode() const {
  if (mode_ <= 0) return table_.free_m;
  return table_.travel_m[static_cast<std::size_t>(mode_ - 1)];
}

// Protocol of the switch, ratchet and reset: docs/decisions.md D-CONTROL-10.
void ModeMachine::command(int mode, double t) {
  if (!isValidMode(mode))
    throw InputError("mode", "Switch mode (mode) = " + std::to_string(mode) +
                                 " is not accepted: expected -1, 0, 1, 2 or 3");
  if (mode == mode_) return;
  if (phase_ == Phase::PushingRod) {
    warnings_.push_back(formatFixed(t, 3) + " s: mode " + std::to_string(mode) +
                        " while the rod was being pushed: the rod stays at beta " +
                        formatNumber(radToDeg(beta_), 4) + " deg");
  }
  mode_ = mode;
  phase_ = Phase::Idle;
  if (mode_ == -1) {
    if (latched_) {
      phase_ = Phase::Resetting;
      note(t, "mode -1: reset (slacken the wire, then release the ratchet)");
    } else {
      phase_ = Phase::Capturing;
      tracker_.reset();
      capture_.reset();
      captured_at_.reset();
      note(t, "mode -1: PATA capture armed");
    }
  } else {
    note(t, "mode " + std::to_string(mode_));
    if (mode_ > 0 && !latched_ && !captured_at_)
      warnings_.push_back(formatFixed(t, 3) + " s: level " + std::to_string(mode_) +
                          " chosen before a PATA was captured: the rod is at beta " +
                          formatNumber(radToDeg(beta_), 4) + " deg (PATA " +
                          formatNumber(radToDeg(pata()), 4) + " deg)");
  }
  setTarget(targetForMode());
}

// The published capture rule, streamed (D-CONTROL-11).
void ModeMachine::armSample(double t, double theta) {
  if (phase_ != Phase::Capturing) return;
  // The joint encoder reads whole counts (seed 002: 1024 P/R).
  const double q = 2.0 * kPi / p_.arm_encoder_counts;
  const auto w = tracker_.feed(t, std::round(theta / q) * q);
  if (!w) return;
  capture_ = w;
  captured_at_ = t;
  const double want = w->mean_rad;
  pending_beta_ = model_.calcBetaForPata(want);
  const double got = model_.calcPata(pending_beta_);
  // solveBetaForPata meets the PATA within 0.01 deg; a larger gap is the rail's end.
  note(t, "PATA captured: " + formatNumber(radToDeg(want), 5) + " deg (window from " +
              formatFixed(w->start_s, 3) + " s, spread " +
              formatNumber(radToDeg(w->spread_rad), 3) + " deg); beta " +
              formatNumber(radToDeg(pending_beta_), 4) + " deg");
  if (std::abs(got - want) > degToRad(0.02))
    warnings_.push_back(formatFixed(t, 3) + " s: captured PATA " + formatNumber(radToDeg(want), 4) +
                        " deg is outside the settable range; beta clamped to " +
                        formatNumber(radToDeg(pending_beta_), 4) + " deg (PATA " +
                        formatNumber(radToDeg(got), 4) + " deg)");
  phase_ = Phase::PushingRod;
  setTarget(model_.calcRodNutTravel(pending_beta_));
}

void ModeMachine::nutArrived(double t) {
  if (phase_ == Phase::PushingRod) {
    beta_ = pending_beta_;
    latched_ = true;
    phase_ = Phase::Idle;
    rebuildTable();
    note(t, "rod at beta " + formatNumber(radToDeg(beta_), 4) + " deg: ratchet latched (PATA " +
                formatNumber(radToDeg(pata()), 5) + " deg)");
  } else if (phase_ == Phase::Resetting) {
    beta_ = model_.betaRange().first;
    latched_ = false;
    phase_ = Phase::Idle;
    rebuildTable();
    note(t, "ratchet released: rod back at beta " + formatNumber(radToDeg(beta_), 4) + " deg");
  }
}

}  // namespace exo::control
