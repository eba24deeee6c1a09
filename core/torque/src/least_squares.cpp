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

LsqResult solveBoundedLeastSquares(const ResidualFn& fn, const Eigen::VectorXd& x0,
                                   const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                   const LsqOptions& opt) {
  const Eigen::Index n = x0.size();
  if (lo.size() != n || hi.size() != n)
    throw std::invalid_argument("solveBoundedLeastSquares: bounds differ in size from x0");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(lo[i] < hi[i]))
      throw std::invalid_argument("solveBoundedLeastSquares: lower bound not below upper bound");
  const Eigen::VectorXd span = hi - lo;
  auto toX = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd { return lo + span.cwiseProduct(z); };
  LsqResult res;
  Eigen::VectorXd z = ((x0 - lo).cwiseQuotient(span)).cwiseMax(0.0).cwiseMin(1.0);
  Eigen::VectorXd r;
  auto eval = [&](const Eigen::VectorXd& zz, Eigen::VectorXd& out) {
    ++res.evaluations;
    if (!fn(toX(zz), out)) return false;
    return out.allFinite();
  };
  if (!eval(z, r)) {
    res.x = toX(z);
    res.status = LsqStatus::InvalidStart;
    return res;
  }
  double cost = 0.5 * r.squaredNorm();
  double lambda = 1e-3, nu = 2.0;
  const Eigen::Index m = r.size();
  Eigen::MatrixXd jac(m, n);
  Eigen::VectorXd rp, rm;
  res.status = LsqStatus::MaxIterations;
  bool need_jacobian = true;
  for (res.iterations = 0; res.iterations < opt.max_iterations; ++res.iterations) {
    opt.progress.step(static_cast<double>(res.iterations) / opt.max_iterations);
    if (need_jacobian) {
      bool ok = true;
      for (Eigen::Index j = 0; j < n && ok; ++j) {
        const double h = opt.fd_step;
        Eigen::VectorXd zp = z, zm = z;
        zp[j] = std::min(1.0, z[j] + h);
        zm[j] = std::max(0.0, z[j] - h);
        bool okp = eval(zp, rp), okm = eval(zm, rm);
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
      if (!ok) {
        res.status = LsqStatus::Stalled;
        break;
      }
      need_jacobian = false;
    }
    const Eigen::VectorXd g = jac.transpose() * r;  // gradient of the cost
    // Active set: at a bound with the descent direction -g pointing outward.
    Eigen::VectorXd free_mask = Eigen::VectorXd::Ones(n);
    for (Eigen::Index j = 0; j < n; ++j)
      if ((z[j] <= 0.0 && g[j] > 0.0) || (z[j] >= 1.0 && g[j] < 0.0)) free_mask[j] = 0.0;
    const double pg = g.cwiseProduct(free_mask).lpNorm<Eigen::Infinity>();
    if (pg < opt.gradient_tol || cost == 0.0) {
      res.status = LsqStatus::Converged;
      break;
    }
    Eigen::MatrixXd a = jac.transpose() * jac;
    const Eigen::VectorXd d = a.diagonal();
    bool accepted = false;
    bool small_step = false;
    while (!accepted) {
      Eigen::MatrixXd lhs = a;
      for (Eigen::Index j = 0; j < n; ++j) lhs(j, j) += lambda * (d[j] + 1e-6);
      Eigen::VectorXd rhs = -g;
      for (Eigen::Index j = 0; j < n; ++j)
        if (free_mask[j] == 0.0) {
          lhs.row(j).setZero();
          lhs.col(j).setZero();
          lhs(j, j) = 1.0;
          rhs[j] = 0.0;
        }
      const Eigen::VectorXd step = lhs.ldlt().solve(rhs);
      const Eigen::VectorXd z_new = (z + step).cwiseMax(0.0).cwiseMin(1.0);
      const Eigen::VectorXd actual_step = z_new - z;
      if (actual_step.norm() < opt.step_tol * (z.norm() + opt.step_tol)) {
        small_step = true;
        break;
      }
      Eigen::VectorXd r_new;
      const bool ok = eval(z_new, r_new);
      const double cost_new = ok ? 0.5 * r_new.squaredNorm() : 0.0;
      const double predicted = -(g.dot(actual_step) + 0.5 * actual_step.dot(a * actual_step));
      const double rho = predicted > 0.0 ? (cost - cost_new) / predicted : -1.0;
      if (ok && cost_new < cost && rho > 0.0) {
        const double reduction = (cost - cost_new) / cost;
        z = z_new;
        r = r_new;
        cost = cost_new;
        lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2.0;
        accepted = true;
        need_jacobian = true;
        if (reduction < opt.cost_tol) small_step = true;
      } else {
        lambda *= nu;
        nu *= 2.0;
        if (lambda > 1e16) break;
      }
    }
    if (small_step) {
      res.status = LsqStatus::Converged;
      ++res.iterations;
      break;
    }
    if (!accepted) {
      res.status = LsqStatus::Stalled;
      break;
    }
  }
  res.x = toX(z);
  res.residual = r;
  res.cost = cost;
  return res;
}

}  // namespace exo::torque
