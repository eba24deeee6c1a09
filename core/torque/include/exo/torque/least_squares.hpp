#pragma once
// Bounded nonlinear least squares: minimise 0.5 |r(x)|^2 over lo <= x <= hi.
// Levenberg-Marquardt in variables scaled to [0, 1] by the bounds, with a projected step and an
// active set (a variable at a bound whose gradient pushes outward is frozen for that iteration).
// The Jacobian is by central differences in the scaled variables (one-sided at a bound).
// Own implementation rather than Eigen's unsupported LM: docs/decisions.md D-TORQUE-9.
// A residual function may refuse a point (return false: outside the model's geometry); the
// step is then rejected like an uphill step.

#include <Eigen/Core>
#include <functional>
#include <string>

#include "exo/common/progress.hpp"

namespace exo::torque {

/// Residuals at x; return false when x is not a valid point of the model.
using ResidualFn = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& residual)>;

enum class LsqStatus {
  Converged,      ///< gradient, step or cost reduction below tolerance
  MaxIterations,  ///< stopped at max_iterations
  Stalled,        ///< no acceptable step (damping grew past its limit)
  InvalidStart,   ///< the residual function refused the start point
};

/// "converged", "max_iterations", "stalled", "invalid_start".
std::string toString(LsqStatus status);

struct LsqOptions {
  int max_iterations = 200;
  double gradient_tol = 1e-10;  ///< on the projected gradient in scaled variables
  double step_tol = 1e-10;      ///< on the scaled step norm
  double cost_tol = 1e-14;      ///< relative cost reduction of an accepted step
  double fd_step = 1e-6;        ///< central-difference step in scaled variables (fraction of range)
  /// Stepped before each iteration (iterations / max_iterations): a cancel throws exo::Cancelled
  /// (the studio's bench fit runs on a worker thread with Cancel).
  Progress progress;
};

struct LsqResult {
  Eigen::VectorXd x;
  Eigen::VectorXd residual;
  double cost = 0.0;  ///< 0.5 |r|^2 at x
  int iterations = 0;
  int evaluations = 0;
  LsqStatus status = LsqStatus::Stalled;
};

/// x0 is clamped into [lo, hi]; requires lo < hi componentwise (std::invalid_argument otherwise).
LsqResult solveBoundedLeastSquares(const ResidualFn& fn, const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                   const LsqOptions& options = {});

}  // namespace exo::torque
