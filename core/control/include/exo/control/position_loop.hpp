#pragma once
// The low-level controller (seed 002 fig. 5): a motor position loop, PID on the encoder angle
// with velocity and acceleration feed-forward from the move profile, giving the winding current
// demand, run at a fixed rate (default 2.5 kHz, the EPOS4 position-loop rate: datasheet, from
// memory). Per period k, with measured angle theta_k (encoder counts -> rad):
//
//   e_k   = theta_d,k - theta_k
//   I_k   = I_{k-1} + T e_k                         (held while the demand saturates and e_k
//                                                    would push it further: anti-windup)
//   D_k   = D_{k-1} + a (e_k - e_{k-1}) / T - a D_{k-1},  a = T / (T + 1 / (2 pi f_d))
//   i_k   = k_p e_k + k_i I_k + k_d D_k + k_v omega_d,k + k_a alpha_d,k
//
// and i_k is held over the period. designGains() places the three closed-loop poles of the
// continuous loop k_t / (J s^2) at -omega_c (a triple pole: no oscillatory mode) and sets the
// feed-forward to the plant's inverse (k_a = J / k_t, k_v = b_m / k_t).
//
// Stability of the sampled loop: calcLoopStability() builds the closed-loop state matrix of the
// linearised loop (plant discretised exactly with a zero-order hold, viscous friction only,
// no limits, no quantisation) and reports its spectral radius; the loop is stable when it is
// below 1. The simulation reports a loop that fails to settle (preview.hpp); the two checks are
// compared in tests/control/test_position_loop.cpp.

#include <complex>
#include <string>
#include <vector>

#include "exo/common/param.hpp"
#include "exo/control/drive.hpp"

namespace exo::control {

struct LoopParams {
  double rate_Hz = 2500.0;              ///< position loop rate (EPOS4, datasheet from memory)
  double kp_A_per_rad = 0.0;            ///< proportional gain (designGains default)
  double ki_A_per_rad_s = 0.0;          ///< integral gain
  double kd_A_s_per_rad = 0.0;          ///< derivative gain
  double kv_A_s_per_rad = 0.0;          ///< velocity feed-forward
  double ka_A_s2_per_rad = 0.0;         ///< acceleration feed-forward
  double derivative_cutoff_Hz = 500.0;  ///< first-order filter on the derivative (assumption)
  double max_velocity_rad_s =
      8000.0 * 2.0 * 3.141592653589793 / 60.0;  ///< move speed (assumption: 8000 rpm)
  double max_acceleration_rad_s2 = 20000.0;     ///< move acceleration (assumption)
  double settle_band_counts = 10.0;             ///< |error| counted as on target (assumption)
  double settle_hold_s = 0.05;    ///< time inside the band to count as settled (assumption)
  double settle_timeout_s = 1.0;  ///< after the move, not settled by then = loop failure
};

/// PID gains from pole placement (triple pole at -2 pi bandwidth_Hz) and plant-inverse
/// feed-forward for `drive`; other fields of LoopParams keep their defaults.
LoopParams designGains(const DriveParams& drive, double bandwidth_Hz = 30.0);

/// The default loop: designGains(DriveParams{}).
LoopParams defaultLoopParams();

/// Metadata of every LoopParams field (defaults from defaultLoopParams()).
const std::vector<ParamMeta>& loopParams();
void checkLoopParams(const LoopParams& p);
bool setLoopParam(LoopParams& p, const std::string& key, double value_si);
/// The values of every field, in loopParams() order.
std::vector<double> loopParamValues(const LoopParams& p);

/// The controller's memory between periods.
class PositionController {
 public:
  explicit PositionController(const LoopParams& p);
  /// One period: reference angle, speed, acceleration (rad, rad/s, rad/s^2) and measured angle
  /// (rad); `range` is the current the driver can give now. Returns the current demand clamped
  /// to `range` (A).
  double update(double ref_rad, double ref_vel, double ref_acc, double measured_rad,
                std::pair<double, double> range);
  bool saturated() const { return saturated_; }

 private:
  LoopParams p_;
  double integral_ = 0.0, deriv_ = 0.0, prev_error_ = 0.0;
  bool first_ = true, saturated_ = false;
};

struct StabilityReport {
  double spectral_radius = 0.0;             ///< largest |pole| of the sampled closed loop
  bool stable = false;                      ///< spectral_radius < 1
  std::vector<std::complex<double>> poles;  ///< closed-loop poles (z-plane)
  std::string summary;                      ///< one line for reports
};

StabilityReport calcLoopStability(const DriveParams& drive, const LoopParams& loop);

}  // namespace exo::control
