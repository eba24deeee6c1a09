#pragma once
// Derived metrics of any Mechanism (SPEC 4): peak torque and PATA (peak assistive torque angle),
// assistance and zero-torque zones, stored energy, assist as a fraction of a wearer's load, and
// per-parameter sensitivities. Angles in rad, torques in N m, energies in J.

#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// Torque at or below this is "zero" for the zone metrics (N m). A spring-cam without spring
/// compression gives exactly 0; the tolerance only absorbs rounding.
inline constexpr double kZeroTorqueTol_Nm = 1e-6;

/// Spacing of the coarse grid the peak search starts from (rad): 0.5 deg.
double metricsGridStep();

/// The peak of tau over [0, pi]: the largest sample of a 0.5 deg grid, refined on a 0.025 deg grid
/// around it and then by the vertex of the parabola through the three best samples (smooth in
/// the parameters, so finite-difference sensitivities work). Empty when `p` is invalid.
struct Peak {
  double torque_Nm = 0.0;
  double angle_rad = 0.0;  ///< PATA
};
std::optional<Peak> calcPeak(const Mechanism& mech, const ParamValues& p);

/// The one classification of a torque value that every zone (the summary, the plot, the CLI,
/// the ROM view's torque-side limits) is made of: assisting (tau > tol), zero (|tau| <= tol) or
/// negative (tau < -tol: the device pulls the arm down).
enum class ZoneClass { Assist, Zero, Negative };
ZoneClass classifyTorque(double torque_Nm);

/// A closed angle interval [from, to] (rad) with a kind: "zero" (|tau| <= kZeroTorqueTol_Nm),
/// "negative" (tau < -kZeroTorqueTol_Nm), "phase_I" / "phase_II" (assisting below / above the
/// critical angle), or "assist" (assisting, mechanism without a critical angle).
struct Zone {
  double from_rad = 0.0;
  double to_rad = 0.0;
  std::string kind;
};

/// True for the zones where the device gives no assistance: "zero" and "negative".
bool isNoAssistZone(const Zone& z);

/// Zones of a valid curve on its own grid (which must be increasing). Zone edges between a
/// torque sample and a zero sample are placed where the line through the last two non-zero
/// samples reaches zero (clamped between the two samples), so a linear onset is found exactly;
/// between an assisting and a negative sample, where the line through them crosses zero.
/// `critical_rad` splits assisting zones into phase I and II.
std::vector<Zone> findZones(const Curve& curve, std::optional<double> critical_rad);

/// findZones, then every edge between zones of different classes refined by bisection on the
/// mechanism's torque between its two grid samples (30 halvings: 0.5 deg / 2^30).
std::vector<Zone> calcZones(const Mechanism& mech, const ParamValues& p, const Curve& curve,
                            std::optional<double> critical_rad);

/// Everything the curve command and the panels show. Throws InputError when `p` is invalid
/// (the message is Curve::invalid_reason).
struct Metrics {
  Peak peak;
  std::optional<double> critical_rad;  ///< theta_c where the mechanism has one
  std::vector<Zone> zones;             ///< in angle order, covering [0, pi], edges refined
  double max_energy_J = 0.0;           ///< largest stored energy over [0, pi]
};
Metrics calcMetrics(const Mechanism& mech, const ParamValues& p);

/// tau / tau_load at each sample, empty where the load is below 1 % of its largest value on the
/// grid (near 0 and 180 deg a fraction of an almost-zero load means nothing).
std::vector<std::optional<double>> calcAssistFraction(const Curve& curve,
                                                      const std::vector<double>& load_Nm);

/// d peak / d p and d PATA / d p for one parameter, per SI unit of the parameter.
struct Sensitivity {
  std::string key;
  double step_si = 0.0;             ///< finite-difference step used
  bool central = true;              ///< false: one-sided (the parameter sits at a bound)
  std::optional<double> dpeak_Nm;   ///< N m per SI unit; empty when no valid neighbour
  std::optional<double> dpata_rad;  ///< rad per SI unit
};

/// Central differences with step 1e-4 of each parameter's metadata range (one-sided at a bound
/// or next to an invalid set): the truncation error is O(step^2) ~ 1e-8 of the range squared,
/// far below the 1e-9 N m resolution of the refined peak (docs/decisions.md D-TORQUE-5).
/// Throws InputError when `p` is invalid.
std::vector<Sensitivity> calcSensitivities(const Mechanism& mech, const ParamValues& p);

/// Relative finite-difference step used by calcSensitivities (fraction of the parameter range).
inline constexpr double kSensitivityRelStep = 1e-4;

}  // namespace exo::torque
