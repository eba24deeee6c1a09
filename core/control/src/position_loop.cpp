// Motor position loop and its discrete-time stability check; see position_loop.hpp.
#include "exo/control/position_loop.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/control/param_fields.hpp"

namespace exo::control {

// Triple-pole design and the eigenvalue check: docs/decisions.md D-CONTROL-12.
LoopParams designGains(const DriveParams& d, double bandwidth_Hz) {
  requirePositive("Loop bandwidth", "bandwidth_Hz", bandwidth_Hz, "Hz");
  LoopParams p;
  const double J = calcShaftInertia(d), kt = d.torque_constant_Nm_per_A;
  const double w = 2.0 * kPi * bandwidth_Hz;
  // (s + w)^3 = s^3 + 3 w s^2 + 3 w^2 s + w^3 against J s^3 + kt (kd s^2 + kp s + ki).
  p.kd_A_s_per_rad = 3.0 * J * w / kt;
  p.kp_A_per_rad = 3.0 * J * w * w / kt;
  p.ki_A_per_rad_s = J * w * w * w / kt;
  p.ka_A_s2_per_rad = J / kt;
  p.kv_A_s_per_rad = d.motor_viscous_Nms / kt;
  return p;
}

LoopParams defaultLoopParams() {
  return designGains(DriveParams{});
}

namespace {
DisplayUnit unit(const char* si, const char* sym, double scale) {
  return {si, sym, scale};
}

const std::vector<ParamField<LoopParams>>& fields() {
  using P = LoopParams;
  static const LoopParams d = defaultLoopParams();
  static const std::vector<ParamField<P>> f = {
      {{"rate_Hz", "Position loop rate", "f_s", unit("Hz", "Hz", 1), d.rate_Hz, 100, 20000, 100, 0,
        "Sampling rate of the PID (EPOS4 position loop 2.5 kHz, datasheet from memory)"},
       &P::rate_Hz},
      {{"kp_A_per_rad", "Proportional gain", "k_p", unit("A/rad", "A/rad", 1), d.kp_A_per_rad, -10,
        1000, 0.01, 4, "Default: triple pole at 30 Hz"},
       &P::kp_A_per_rad},
      {{"ki_A_per_rad_s", "Integral gain", "k_i", unit("A/(rad s)", "A/(rad s)", 1),
        d.ki_A_per_rad_s, -1000, 1e5, 0.1, 3, "Default: triple pole at 30 Hz"},
       &P::ki_A_per_rad_s},
      {{"kd_A_s_per_rad", "Derivative gain", "k_d", unit("A s/rad", "mA s/rad", 1e3),
        d.kd_A_s_per_rad, -1, 10, 1e-5, 4, "Default: triple pole at 30 Hz"},
       &P::kd_A_s_per_rad},
      {{"kv_A_s_per_rad", "Velocity feed-forward", "k_v", unit("A s/rad", "uA s/rad", 1e6),
        d.kv_A_s_per_rad, 0, 1, 1e-7, 3, "Default b_m / k_t"},
       &P::kv_A_s_per_rad},
      {{"ka_A_s2_per_rad", "Acceleration feed-forward", "k_a", unit("A s^2/rad", "uA s^2/rad", 1e6),
        d.ka_A_s2_per_rad, 0, 1, 1e-7, 3, "Default J / k_t"},
       &P::ka_A_s2_per_rad},
      {{"derivative_cutoff_Hz", "Derivative filter", "f_d", unit("Hz", "Hz", 1), 500, 1, 1e5, 10, 0,
        "First-order low-pass on the derivative (assumption); must stay below rate/2"},
       &P::derivative_cutoff_Hz},
      {{"max_velocity_rad_s", "Move speed", "v_max", unit("rad/s", "rpm", 60.0 / (2.0 * kPi)),
        d.max_velocity_rad_s, 1, 2000, 1, 0,
        "Cruise speed of level moves at the motor (assumption 8000 rpm, below the 24 V no-load "
        "speed)"},
       &P::max_velocity_rad_s},
      {{"max_acceleration_rad_s2", "Move acceleration", "a_max", unit("rad/s^2", "rad/s^2", 1),
        d.max_acceleration_rad_s2, 10, 1e6, 100, 0,
        "Ramp of level moves at the motor (assumption)"},
       &P::max_acceleration_rad_s2},
      {{"settle_band_counts", "Settle band", "e_s", unit("counts", "counts", 1), 10, 1, 1e6, 1, 0,
        "Encoder counts within which the motor is on target (assumption)"},
       &P::settle_band_counts},
      {{"settle_hold_s", "Settle hold", "t_h", unit("s", "ms", 1e3), 0.05, 0.001, 5, 0.001, 0,
        "Time inside the band that counts as settled (assumption)"},
       &P::settle_hold_s},
      {{"settle_timeout_s", "Settle timeout", "t_to", unit("s", "s", 1), 1.0, 0.01, 60, 0.1, 2,
        "Not settled this long after a move ends: reported as a loop failure"},
       &P::settle_timeout_s},
  };
  return f;
}
}  // namespace

const std::vector<ParamMeta>& loopParams() {
  static const std::vector<ParamMeta> m = metasOf(fields());
  return m;
}

void checkLoopParams(const LoopParams& p) {
  checkFields(fields(), p);
  if (p.derivative_cutoff_Hz >= 0.5 * p.rate_Hz)
    throw InputError(
        "derivative_cutoff_Hz",
        "Derivative filter (derivative_cutoff_Hz) = " + formatNumber(p.derivative_cutoff_Hz) +
            " Hz is not accepted: expected below half the loop rate, " +
            formatNumber(0.5 * p.rate_Hz) + " Hz");
}

bool setLoopParam(LoopParams& p, const std::string& key, double value_si) {
  return setField(fields(), p, key, value_si);
}

std::vector<double> loopParamValues(const LoopParams& p) {
  return valuesOf(fields(), p);
}

PositionController::PositionController(const LoopParams& p) : p_(p) {}

double PositionController::update(double ref, double ref_vel, double ref_acc, double measured,
                                  std::pair<double, double> range) {
  const double T = 1.0 / p_.rate_Hz;
  const double e = ref - measured;
  if (first_) {
    prev_error_ = e;
    first_ = false;
  }
  const double a = T / (T + 1.0 / (2.0 * kPi * p_.derivative_cutoff_Hz));
  deriv_ += a * ((e - prev_error_) / T - deriv_);
  prev_error_ = e;
  const double trial_integral = integral_ + T * e;
  const double base = p_.kp_A_per_rad * e + p_.kd_A_s_per_rad * deriv_ +
                      p_.kv_A_s_per_rad * ref_vel + p_.ka_A_s2_per_rad * ref_acc;
  double demand = base + p_.ki_A_per_rad_s * trial_integral;
  const bool above = demand > range.second, below = demand < range.first;
  // Anti-windup: integrate unless the demand saturates and the error drives it further out.
  if (!((above && p_.ki_A_per_rad_s * e > 0.0) || (below && p_.ki_A_per_rad_s * e < 0.0)))
    integral_ = trial_integral;
  demand = base + p_.ki_A_per_rad_s * integral_;
  saturated_ = demand > range.second || demand < range.first;
  return std::clamp(demand, range.first, range.second);
}

StabilityReport calcLoopStability(const DriveParams& d, const LoopParams& p) {
  // State z_k = (theta_k, omega_k, I_{k-1}, D_{k-1}, e_{k-1}); reference 0 so e_k = -theta_k.
  const double T = 1.0 / p.rate_Hz, J = calcShaftInertia(d), kt = d.torque_constant_Nm_per_A;
  const double b = d.motor_viscous_Nms;
  // Exact ZOH discretisation of J omega' = kt u - b omega.
  double phi12, g1, g2;
  const double c = b / J;
  const double ecT = std::exp(-c * T);
  if (c * T > 1e-9) {
    phi12 = (1.0 - ecT) / c;
    g2 = kt / J * phi12;
    g1 = kt / J * (T - phi12) / c;
  } else {
    phi12 = T;
    g2 = kt / J * T;
    g1 = kt / J * 0.5 * T * T;
  }
  const double a = T / (T + 1.0 / (2.0 * kPi * p.derivative_cutoff_Hz));
  // Row vectors of e_k, I_k, D_k, u_k in terms of z_k.
  Eigen::Matrix<double, 1, 5> E, I, D, U;
  E << -1, 0, 0, 0, 0;
  I << 0, 0, 1, 0, 0;
  I += T * E;
  Eigen::Matrix<double, 1, 5> Dprev, Eprev;
  Dprev << 0, 0, 0, 1, 0;
  Eprev << 0, 0, 0, 0, 1;
  D = (1.0 - a) * Dprev + (a / T) * (E - Eprev);
  U = p.kp_A_per_rad * E + p.ki_A_per_rad_s * I + p.kd_A_s_per_rad * D;
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 1, 5> th, om;
  th << 1, phi12, 0, 0, 0;
  om << 0, ecT, 0, 0, 0;
  A.row(0) = th + g1 * U;
  A.row(1) = om + g2 * U;
  A.row(2) = I;
  A.row(3) = D;
  A.row(4) = E;
  Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(A, false);
  StabilityReport r;
  for (int i = 0; i < 5; ++i) {
    const std::complex<double> z = es.eigenvalues()(i);
    r.poles.push_back(z);
    r.spectral_radius = std::max(r.spectral_radius, std::abs(z));
  }
  r.stable = r.spectral_radius < 1.0;
  r.summary = std::string(r.stable ? "stable" : "UNSTABLE") +
              ": largest closed-loop pole |z| = " + formatNumber(r.spectral_radius, 6) + " at " +
              formatNumber(p.rate_Hz) + " Hz";
  return r;
}

}  // namespace exo::control
