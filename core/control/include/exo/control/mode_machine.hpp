#pragma once
// The high-level controller of seed 002 (table II, section II-C): the mode switch, the PATA
// capture, the ratchet and its reset. It turns switch commands and joint-encoder samples into
// the nut travel the position loop must reach; it knows the mechanism only through AssistModel.
//
// Modes: -1 set PATA, 0 free, 1 low, 2 medium, 3 high.
//  * 0 (free): the nut goes to `free_slack_m` below the mechanism's slack limit (the travel
//    below which the wire is slack at every arm angle), so the spring group carries no force
//    and the arm moves freely.
//  * 1, 2, 3: the mechanism's level travels (core/torque's calcLevelTable: level 1 gives
//    tau_d = 0.5 tau_load(90 deg) of this wearer, 2 and 3 add 6 mm = 6 spindle turns each).
//  * -1 entered while the ratchet holds a rod setting (after a task) is the RESET: the nut
//    slackens the wire, then the user pulls the pawl's rope and the rod returns to beta = -30 deg
//    (modelled as done the moment the nut is slack, D-CONTROL-10).
//  * -1 entered with the ratchet free is the CAPTURE: the nut slackens the wire and the joint
//    angle is read in 1 s non-overlapping windows from the first sample in this mode; the first
//    window with max - min < 10 deg gives the PATA (its mean). Only that first value is used.
//    beta is then set for that PATA (clamped to the rail, with a warning), the nut pushes the
//    rod to calcRodNutTravel(beta) and, when it arrives, the ratchet latches beta.
// A command that arrives while the rod is being pushed leaves the rod where it was (warning).
// A level chosen before any capture uses the rod where it is (beta = -30 deg at power-on).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "exo/common/hold_window_stream.hpp"
#include "exo/common/param.hpp"
#include "exo/control/assist_model.hpp"

namespace exo::control {

struct ModeParams {
  double window_s = kHoldWindowS;          ///< capture window (seed 002: 1 s)
  double max_spread_rad = kHoldSpreadRad;  ///< capture spread limit (seed 002: 10 deg)
  double free_slack_m = 1e-3;        ///< free mode: nut this far below the slack limit (assumption)
  double nut_min_m = -80e-3;         ///< spindle stroke, lower end (assumption)
  double nut_max_m = 50e-3;          ///< spindle stroke, upper end (assumption)
  double command_latency_s = 0.074;  ///< switch to motor command (seed 002 measured 74 ms)
  double arm_sample_Hz = 100.0;      ///< joint encoder read rate (assumption)
  double arm_encoder_counts = 4096.0;  ///< joint encoder counts per turn (seed 002: 1024 P/R, x4)
};

const std::vector<ParamMeta>& modeParams();
void checkModeParams(const ModeParams& p);
bool setModeParam(ModeParams& p, const std::string& key, double value_si);
/// The values of every field, in modeParams() order.
std::vector<double> modeParamValues(const ModeParams& p);

/// The nut travels of the modes for one rod setting.
struct ModeTravelTable {
  double beta_rad = 0.0;
  double pata_rad = 0.0;
  double taut_m = 0.0;                ///< slack limit: above this the wire is taut at some angle
  double free_m = 0.0;                ///< free-mode travel
  std::array<double, 3> travel_m{};   ///< levels 1, 2, 3
  std::array<double, 3> torque_Nm{};  ///< peak torque of each level
};

/// The table for rod setting beta from the mechanism's mode travels. InputError when the low
/// level lies outside the stroke; levels 2 and 3 beyond the stroke are clamped to it and noted
/// in `warnings` (when given).
ModeTravelTable calcModeTravelTable(const AssistModel& m, const ModeParams& p, double beta_rad,
                                    std::vector<std::string>* warnings = nullptr);

/// True for -1, 0, 1, 2, 3.
bool isValidMode(int mode);

class ModeMachine {
 public:
  /// Starts in free mode with the rod at its rest (lowest beta), ratchet free.
  ModeMachine(const AssistModel& m, const ModeParams& p);

  /// A switch command reaching the controller at time t (s). InputError for a mode outside
  /// -1..3.
  void command(int mode, double t_s);
  /// A joint-encoder sample (rad) at time t (s).
  void armSample(double t_s, double theta_rad);
  /// The position loop reports the current target reached at time t.
  void nutArrived(double t_s);

  int mode() const { return mode_; }
  double nutTarget() const { return target_m_; }
  /// Increments whenever nutTarget() changes (the loop re-plans its move).
  int targetVersion() const { return version_; }
  double beta() const { return beta_; }
  double pata() const { return table_.pata_rad; }
  bool ratchetLatched() const { return latched_; }
  /// The PATA captured in the current or last capture, if any (rad), and its window.
  const std::optional<HeldWindow>& capture() const { return capture_; }
  std::optional<double> capturedAt() const { return captured_at_; }
  const ModeTravelTable& levels() const { return table_; }
  /// What happened, with times: "12.074 s: mode -1 (capture armed)".
  const std::vector<std::string>& log() const { return log_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  enum class Phase { Idle, Capturing, PushingRod, Resetting };
  void setTarget(double x);
  void rebuildTable();
  void note(double t, const std::string& what);
  double targetForMode() const;

  const AssistModel& model_;
  ModeParams p_;
  int mode_ = 0;
  Phase phase_ = Phase::Idle;
  double beta_ = 0.0, pending_beta_ = 0.0;
  bool latched_ = false;
  double target_m_ = 0.0;
  int version_ = 0;
  ModeTravelTable table_;
  HeldWindowTracker tracker_;
  std::optional<HeldWindow> capture_;
  std::optional<double> captured_at_;
  std::vector<std::string> log_, warnings_;
};

}  // namespace exo::control
