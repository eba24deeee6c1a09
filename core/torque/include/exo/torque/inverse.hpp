#pragma once
// Inverse design over any Mechanism: a bounded least-squares fit of chosen parameters (by key)
// to target points and/or a target peak and PATA, and 1-D solvers that set one parameter so the
// peak torque or the PATA equals a target (pretension, nut travel, beta).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exo/torque/least_squares.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// What to fit to. Points: tau(theta_i) = torque_i, residual weight_i (N m; empty = all 1).
/// Optional features: peak torque (residual in N m) and PATA (residual (PATA - target) /
/// pata_tol_rad, in units of 1 N m per tolerance).
struct FitTarget {
  std::vector<double> theta_rad;
  std::vector<double> torque_Nm;
  std::vector<double> weight;
  std::optional<double> peak_Nm;
  std::optional<double> pata_rad;
  double pata_tol_rad = 0.017453292519943295;  ///< 1 deg
};

struct FitOptions {
  /// Narrower bounds (SI) for some keys; the rest use their metadata range.
  std::vector<std::pair<std::string, std::pair<double, double>>> bounds;
  LsqOptions lsq;
};

struct FitResult {
  ParamValues params;             ///< all parameters, fitted ones replaced
  std::vector<std::string> keys;  ///< the fitted keys
  LsqStatus status = LsqStatus::Stalled;
  int iterations = 0;
  int evaluations = 0;
  double rms_Nm = 0.0;  ///< over the target points (0 when there are none)
  double max_abs_Nm = 0.0;
  double cost = 0.0;  ///< 0.5 |weighted residual|^2, features included
};

/// Throws InputError for an unknown key, an invalid start, a target with mismatched columns,
/// non-finite values or angles outside 0-180 deg, or nothing to fit.
FitResult fitParams(const Mechanism& mech, const ParamValues& start,
                    const std::vector<std::string>& keys, const FitTarget& target,
                    const FitOptions& options = {});

/// Result of a 1-D solve.
struct Solve1DResult {
  ParamValues params;     ///< start with the parameter set to the solution
  double value_si = 0.0;  ///< the parameter's solution (SI)
  double achieved = 0.0;  ///< peak (N m) or PATA (rad) achieved
  bool converged = false;
  std::string message;  ///< why not, naming the reachable range
};

/// Sets parameter `key` so that the peak torque equals `target_Nm`, searching its metadata range
/// (or [lo, hi] when given): 33 samples, then bisection with the Illinois rule on the bracket
/// nearest the start value, to 1e-9 N m or 1e-12 of the range.
Solve1DResult solveForPeak(const Mechanism& mech, const ParamValues& start, const std::string& key,
                           double target_Nm,
                           std::optional<std::pair<double, double>> range = std::nullopt);

/// Same for the PATA (rad), to 1e-9 rad.
Solve1DResult solveForPata(const Mechanism& mech, const ParamValues& start, const std::string& key,
                           double target_rad,
                           std::optional<std::pair<double, double>> range = std::nullopt);

}  // namespace exo::torque
