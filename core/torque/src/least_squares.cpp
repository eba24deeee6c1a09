// Bounded Levenberg-Marquardt (see least_squares.hpp). Damping follows Nielsen's update: on an
// accepted step lambda *= max(1/3, 1 - (2 rho - 1)^3), on a rejected one lambda *= nu, nu *= 2,
// with rho the ratio of actual to predicted cost reduction. The damping matrix is
// lambda * (diag(J^T J) + 1e-6 I) in scaled variables, so badly scaled parameters still move.

#include "exo/torque/least_squares.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace exo::torque {

std::string toString(LsqStatus status) {
  switch (status) {
    case LsqStatus::Converged:
      return "converged";
    case LsqStatus::MaxIterations:
      return "max_iterations";
    case LsqStatus::Stalled:
      return "stalled";
    case LsqStatus::InvalidStart:
      return "invalid_start";
  }
  return "unknown";
}

namespace {

// The problem in scaled variables z in [0, 1]^n, x = lo + span z; every evaluation is counted.
struct ScaledProblem {
  const ResidualFn& fn;
  const Eigen::VectorXd& lo;
  const Eigen::VectorXd span;
  LsqResult& res;
  Eigen::VectorXd toX(const Eigen::VectorXd& z) const { return lo + span.cwiseProduct(z); }
  bool eval(const Eigen::VectorXd& zz, Eigen::VectorXd& out) const {
    ++res.evaluations;
    if (!fn(toX(zz), out)) return false;
    return out.allFinite();
  }
};

// The iterate and the damping between iterations.
struct LmState {
  Eigen::VectorXd z, r;  ///< scaled parameters and their residuals
  double cost = 0.0;     ///< 0.5 |r|^2
  double lambda = 1e-3, nu = 2.0;
  bool need_jacobian = true;
};

// Central differences inside the box, one-sided where a neighbour does not evaluate; false
// when neither neighbour of some parameter evaluates.
bool calcJacobian(const ScaledProblem& p, const LmState& s, double h, Eigen::MatrixXd& jac,
                  Eigen::VectorXd& rp, Eigen::VectorXd& rm) {
  const Eigen::VectorXd& z = s.z;
  const Eigen::VectorXd& r = s.r;
  bool ok = true;
  for (Eigen::Index j = 0; j < z.size() && ok; ++j) {
    Eigen::VectorXd zp = z, zm = z;
    zp[j] = std::min(1.0, z[j] + h);
    zm[j] = std::max(0.0, z[j] - h);
    bool okp = p.eval(zp, rp), okm = p.eval(zm, rm);
    if (okp && okm) {
      jac.col(j) = (rp - rm) / (zp[j] - zm[j]);
    } else if (okp) {
      jac.col(j) = (rp - r) / (zp[j] - z[j]);
    } else if (okm) {
      jac.col(j) = (r - rm) / (z[j] - zm[j]);
    } else {
      ok = false;
    }
  }
  return ok;
}

// Active set: 0 where z is at a bound with the descent direction -g pointing outward, else 1.
Eigen::VectorXd freeMask(const Eigen::VectorXd& z, const Eigen::VectorXd& g) {
  Eigen::VectorXd free_mask = Eigen::VectorXd::Ones(z.size());
  for (Eigen::Index j = 0; j < z.size(); ++j)
    if ((z[j] <= 0.0 && g[j] > 0.0) || (z[j] >= 1.0 && g[j] < 0.0)) free_mask[j] = 0.0;
  return free_mask;
}

struct DampedStep {
  bool accepted = false;
  bool small_step = false;  ///< the step or the cost reduction fell below the tolerances
};

// Raises the damping until a step within the box lowers the cost (Nielsen's update), which is
// then taken; or the step gets too small, or lambda exceeds 1e16.
DampedStep takeDampedStep(const ScaledProblem& p, const LsqOptions& opt, const Eigen::MatrixXd& a,
                          const Eigen::VectorXd& g, const Eigen::VectorXd& free_mask, LmState& s) {
  const Eigen::Index n = s.z.size();
  const Eigen::VectorXd d = a.diagonal();
  DampedStep out;
  while (!out.accepted) {
    Eigen::MatrixXd lhs = a;
    for (Eigen::Index j = 0; j < n; ++j) lhs(j, j) += s.lambda * (d[j] + 1e-6);
    Eigen::VectorXd rhs = -g;
    for (Eigen::Index j = 0; j < n; ++j)
      if (free_mask[j] == 0.0) {
        lhs.row(j).setZero();
        lhs.col(j).setZero();
        lhs(j, j) = 1.0;
        rhs[j] = 0.0;
      }
    const Eigen::VectorXd step = lhs.ldlt().solve(rhs);
    const Eigen::VectorXd z_new = (s.z + step).cwiseMax(0.0).cwiseMin(1.0);
    const Eigen::VectorXd actual_step = z_new - s.z;
    if (actual_step.norm() < opt.step_tol * (s.z.norm() + opt.step_tol)) {
      out.small_step = true;
      break;
    }
    Eigen::VectorXd r_new;
    const bool ok = p.eval(z_new, r_new);
    const double cost_new = ok ? 0.5 * r_new.squaredNorm() : 0.0;
    const double predicted = -(g.dot(actual_step) + 0.5 * actual_step.dot(a * actual_step));
    const double rho = predicted > 0.0 ? (s.cost - cost_new) / predicted : -1.0;
    if (ok && cost_new < s.cost && rho > 0.0) {
      const double reduction = (s.cost - cost_new) / s.cost;
      s.z = z_new;
      s.r = r_new;
      s.cost = cost_new;
      s.lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      s.nu = 2.0;
      out.accepted = true;
      s.need_jacobian = true;
      if (reduction < opt.cost_tol) out.small_step = true;
    } else {
      s.lambda *= s.nu;
      s.nu *= 2.0;
      if (s.lambda > 1e16) break;
    }
  }
  return out;
}

}  // namespace

LsqResult solveBoundedLeastSquares(const ResidualFn& fn, const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                   const LsqOptions& opt) {
  const Eigen::Index n = x0.size();
  if (lo.size() != n || hi.size() != n)
    throw std::invalid_argument("solveBoundedLeastSquares: bounds differ in size from x0");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(lo[i] < hi[i]))
      throw std::invalid_argument("solveBoundedLeastSquares: lower bound not below upper bound");
  LsqResult res;
  const ScaledProblem p{fn, lo, hi - lo, res};
  LmState s;
  s.z = ((x0 - lo).cwiseQuotient(p.span)).cwiseMax(0.0).cwiseMin(1.0);
  if (!p.eval(s.z, s.r)) {
    res.x = p.toX(s.z);
    res.status = LsqStatus::InvalidStart;
    return res;
  }
  s.cost = 0.5 * s.r.squaredNorm();
  Eigen::MatrixXd jac(s.r.size(), n);
  Eigen::VectorXd rp, rm;
  res.status = LsqStatus::MaxIterations;
  for (res.iterations = 0; res.iterations < opt.max_iterations; ++res.iterations) {
    opt.progress.step(static_cast<double>(res.iterations) / opt.max_iterations);
    if (s.need_jacobian) {
      if (!calcJacobian(p, s, opt.fd_step, jac, rp, rm)) {
        res.status = LsqStatus::Stalled;
        break;
      }
      s.need_jacobian = false;
    }
    const Eigen::VectorXd g = jac.transpose() * s.r;  // gradient of the cost
    const Eigen::VectorXd free_mask = freeMask(s.z, g);
    const double pg = g.cwiseProduct(free_mask).lpNorm<Eigen::Infinity>();
    if (pg < opt.gradient_tol || s.cost == 0.0) {
      res.status = LsqStatus::Converged;
      break;
    }
    const Eigen::MatrixXd a = jac.transpose() * jac;
    const DampedStep step = takeDampedStep(p, opt, a, g, free_mask, s);
    if (step.small_step) {
      res.status = LsqStatus::Converged;
      ++res.iterations;
      break;
    }
    if (!step.accepted) {
      res.status = LsqStatus::Stalled;
      break;
    }
  }
  res.x = p.toX(s.z);
  res.residual = s.r;
  res.cost = s.cost;
  return res;
}

}  // namespace exo::torque
