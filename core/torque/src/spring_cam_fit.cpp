// Fit of the spring-cam geometry to the published behaviour (see spring_cam_fit.hpp).
// Four scaled residuals (torque at 0 deg, peak torque, PATA, start of the zero-torque zone)
// against seven unknowns (six geometric ones and alpha_0): under-determined, with many local
// optima, so searchSpringCamGeometry runs the fit from the best of many seeded random starts
// (docs/decisions.md D-TORQUE-3).

#include "exo/torque/spring_cam_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque {

namespace {
std::vector<double> coarseGrid() {
  std::vector<double> g;
  const double h = metricsGridStep();
  for (int i = 0; i * h <= kPi + 1e-12; ++i) g.push_back(i * h);
  g.back() = kPi;
  return g;
}

bool features(const Mechanism& mech, const ParamValues& p, SpringCamFitResult& f) {
  const Curve c = mech.calcCurve(p, coarseGrid());
  if (!c.valid()) return false;
  const auto peak = calcPeak(mech, p);
  if (!peak) return false;
  f.torque_at_0_Nm = c.torque_Nm.front();
  f.peak_Nm = peak->torque_Nm;
  f.pata_deg = radToDeg(peak->angle_rad);
  const auto zones = calcZones(mech, p, c, std::nullopt);
  f.zero_from_deg = 180.0;
  if (!zones.empty() && zones.back().kind == "zero")
    f.zero_from_deg = radToDeg(zones.back().from_rad);
  return true;
}

Eigen::VectorXd scaled(const SpringCamFitResult& f, const PublishedSpringCamCurve& t) {
  Eigen::VectorXd r(4);
  r << (f.torque_at_0_Nm - t.torque_at_0_Nm) / t.torque_tol_Nm,
      (f.peak_Nm - t.peak_Nm) / t.torque_tol_Nm, (f.pata_deg - t.pata_deg) / t.angle_tol_deg,
      (f.zero_from_deg - t.zero_from_deg) / t.angle_tol_deg;
  return r;
}
}  // namespace

SpringCamFitResult evaluateSpringCamFeatures(const ParamValues& p,
                                             const PublishedSpringCamCurve& target) {
  const auto mech = makeMechanism("spring_cam");
  SpringCamFitResult f;
  f.params = p;
  if (!features(*mech, p, f)) throw InputError("params", mech->findParamsProblem(p));
  const Eigen::VectorXd r = scaled(f, target);
  f.rms_residual = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  f.status = LsqStatus::Converged;
  return f;
}

SpringCamFitResult fitSpringCamToPublished(const ParamValues& start,
                                           const PublishedSpringCamCurve& target,
                                           const CamSearchBounds& bounds) {
  const auto mech = makeMechanism("spring_cam");
  const std::string problem = mech->findParamsProblem(start);
  if (!problem.empty()) throw InputError("params", problem);
  const auto n = static_cast<Eigen::Index>(bounds.keys.size());
  std::vector<std::size_t> idx;
  Eigen::VectorXd x0(n), lo(n), hi(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    idx.push_back(mech->indexOf(bounds.keys[u]));
    x0[j] = start[idx.back()];
    lo[j] = bounds.lo[u];
    hi[j] = bounds.hi[u];
  }
  auto toParams = [&](const Eigen::VectorXd& x) {
    ParamValues p = start;
    for (Eigen::Index j = 0; j < n; ++j) p[idx[static_cast<std::size_t>(j)]] = x[j];
    return p;
  };
  const ResidualFn fn = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    SpringCamFitResult f;
    if (!features(*mech, toParams(x), f)) return false;
    r = scaled(f, target);
    return true;
  };
  const LsqResult lsq = solveBoundedLeastSquares(fn, x0, lo, hi);
  SpringCamFitResult out = evaluateSpringCamFeatures(toParams(lsq.x), target);
  out.status = lsq.status;
  out.iterations = lsq.iterations;
  return out;
}

SpringCamFitResult searchSpringCamGeometry(const ParamValues& base, int samples, int starts,
                                           unsigned seed, const PublishedSpringCamCurve& target,
                                           const CamSearchBounds& bounds) {
  const auto mech = makeMechanism("spring_cam");
  std::mt19937 rng(seed);
  std::vector<std::pair<double, ParamValues>> valid;
  for (int s = 0; s < samples; ++s) {
    ParamValues p = base;
    for (std::size_t j = 0; j < bounds.keys.size(); ++j) {
      std::uniform_real_distribution<double> u(bounds.lo[j], bounds.hi[j]);
      p[mech->indexOf(bounds.keys[j])] = u(rng);
    }
    SpringCamFitResult f;
    if (!features(*mech, p, f)) continue;
    valid.emplace_back(scaled(f, target).norm(), p);
  }
  if (valid.empty()) throw InputError("params", "no valid spring-cam geometry among the samples");
  std::sort(valid.begin(), valid.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  SpringCamFitResult best;
  best.rms_residual = std::numeric_limits<double>::infinity();
  for (int s = 0; s < starts && s < static_cast<int>(valid.size()); ++s) {
    const SpringCamFitResult f =
        fitSpringCamToPublished(valid[static_cast<std::size_t>(s)].second, target, bounds);
    if (f.rms_residual < best.rms_residual) best = f;
  }
  return best;
}

}  // namespace exo::torque
