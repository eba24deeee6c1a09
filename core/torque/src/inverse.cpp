// Inverse design (see inverse.hpp). The fit maps the chosen parameters into the generic bounded
// Levenberg-Marquardt of least_squares.cpp; a parameter set outside the mechanism's geometry is a
// refused point, so the fit never walks through invalid geometry.

#include "exo/torque/inverse.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"

namespace exo::torque {

namespace {
void checkTarget(const FitTarget& t) {
  if (t.theta_rad.size() != t.torque_Nm.size())
    throw InputError("target", "target has " + std::to_string(t.theta_rad.size()) + " angles for " +
                                   std::to_string(t.torque_Nm.size()) + " torques");
  if (!t.weight.empty() && t.weight.size() != t.theta_rad.size())
    throw InputError("target", "target weights differ in count from its points");
  for (std::size_t i = 0; i < t.theta_rad.size(); ++i) {
    requireInRange("Target angle", "angle_deg", radToDeg(t.theta_rad[i]), 0.0, 180.0, "deg");
    if (!std::isfinite(t.torque_Nm[i]))
      throw InputError("torque_Nm", "target torque " + formatNumber(t.torque_Nm[i]) +
                                        " N m is not accepted: expected a finite value");
  }
  if (t.theta_rad.empty() && !t.peak_Nm && !t.pata_rad)
    throw InputError("target", "nothing to fit: give target points, a peak torque or a PATA");
}
}  // namespace

FitResult fitParams(const Mechanism& mech, const ParamValues& start,
                    const std::vector<std::string>& keys, const FitTarget& target,
                    const FitOptions& options) {
  checkTarget(target);
  if (keys.empty()) throw InputError("fit", "no parameters to fit");
  const std::string problem = mech.findParamsProblem(start);
  if (!problem.empty()) throw InputError("params", "the start parameters are invalid: " + problem);
  const auto n = static_cast<Eigen::Index>(keys.size());
  std::vector<std::size_t> idx;
  Eigen::VectorXd x0(n), lo(n), hi(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::string& key = keys[static_cast<std::size_t>(j)];
    const std::size_t i = mech.indexOf(key);
    if (std::find(idx.begin(), idx.end(), i) != idx.end())
      throw InputError(key, "parameter '" + key + "' is listed twice");
    idx.push_back(i);
    const ParamMeta& meta = mech.params()[i];
    lo[j] = meta.min_value;
    hi[j] = meta.max_value;
    for (const auto& b : options.bounds)
      if (b.first == key) {
        checkParam(meta, b.second.first);
        checkParam(meta, b.second.second);
        lo[j] = b.second.first;
        hi[j] = b.second.second;
      }
    if (!(lo[j] < hi[j])) throw InputError(key, "empty fit range for '" + key + "'");
    x0[j] = std::clamp(start[i], lo[j], hi[j]);
  }
  auto toParams = [&](const Eigen::VectorXd& x) {
    ParamValues p = start;
    for (Eigen::Index j = 0; j < n; ++j) p[idx[static_cast<std::size_t>(j)]] = x[j];
    return p;
  };
  const std::size_t np = target.theta_rad.size();
  const Eigen::Index m =
      static_cast<Eigen::Index>(np) + (target.peak_Nm ? 1 : 0) + (target.pata_rad ? 1 : 0);
  const ResidualFn fn = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const ParamValues p = toParams(x);
    r.resize(m);
    if (np > 0) {
      const Curve c = mech.calcCurve(p, target.theta_rad);
      if (!c.valid()) return false;
      for (std::size_t i = 0; i < np; ++i) {
        const double w = target.weight.empty() ? 1.0 : target.weight[i];
        r[static_cast<Eigen::Index>(i)] = w * (c.torque_Nm[i] - target.torque_Nm[i]);
      }
    }
    Eigen::Index k = static_cast<Eigen::Index>(np);
    if (target.peak_Nm || target.pata_rad) {
      const auto peak = calcPeak(mech, p);
      if (!peak) return false;
      if (target.peak_Nm) r[k++] = peak->torque_Nm - *target.peak_Nm;
      if (target.pata_rad) r[k++] = (peak->angle_rad - *target.pata_rad) / target.pata_tol_rad;
    }
    return true;
  };
  const LsqResult lsq = solveBoundedLeastSquares(fn, x0, lo, hi, options.lsq);
  FitResult out;
  out.params = toParams(lsq.x);
  out.keys = keys;
  out.status = lsq.status;
  out.iterations = lsq.iterations;
  out.evaluations = lsq.evaluations;
  out.cost = lsq.cost;
  if (np > 0) {
    const Curve c = mech.calcCurve(out.params, target.theta_rad);
    double sum = 0.0;
    for (std::size_t i = 0; i < np; ++i) {
      const double e = c.torque_Nm[i] - target.torque_Nm[i];
      sum += e * e;
      out.max_abs_Nm = std::max(out.max_abs_Nm, std::abs(e));
    }
    out.rms_Nm = std::sqrt(sum / static_cast<double>(np));
  }
  return out;
}

namespace {
using MetricFn = std::function<std::optional<double>(const ParamValues&)>;

Solve1DResult solve1D(const Mechanism& mech, const ParamValues& start, const std::string& key,
                      double target, double tol, const MetricFn& metric, const std::string& what,
                      const std::string& unit, double unit_scale,
                      std::optional<std::pair<double, double>> range) {
  const std::size_t i = mech.indexOf(key);
  const ParamMeta& meta = mech.params()[i];
  if (start.size() != mech.params().size())
    throw InputError("params", "wrong number of parameter values");
  double lo = meta.min_value, hi = meta.max_value;
  if (range) {
    checkParam(meta, range->first);
    checkParam(meta, range->second);
    lo = std::min(range->first, range->second);
    hi = std::max(range->first, range->second);
  }
  if (!std::isfinite(target)) throw InputError(what, "target " + what + " must be finite");
  auto at = [&](double v) {
    ParamValues p = start;
    p[i] = v;
    return p;
  };
  constexpr int kSamples = 33;
  std::vector<double> xs, fs;
  double fmin = INFINITY, fmax = -INFINITY;
  for (int s = 0; s < kSamples; ++s) {
    const double v = lo + (hi - lo) * s / (kSamples - 1);
    const auto f = metric(at(v));
    if (!f) continue;
    xs.push_back(v);
    fs.push_back(*f - target);
    fmin = std::min(fmin, *f);
    fmax = std::max(fmax, *f);
  }
  Solve1DResult res;
  res.params = start;
  res.value_si = start[i];
  const auto show = [&](double v) { return formatNumber(v * unit_scale, 5) + " " + unit; };
  if (xs.empty()) {
    res.message = "no valid parameter set with " + key + " in its range";
    return res;
  }
  // Bracket nearest the start value.
  std::optional<std::size_t> best;
  for (std::size_t s = 0; s + 1 < xs.size(); ++s) {
    if (fs[s] == 0.0 || (fs[s] < 0.0) != (fs[s + 1] < 0.0)) {
      if (!best || std::abs(0.5 * (xs[s] + xs[s + 1]) - start[i]) <
                       std::abs(0.5 * (xs[*best] + xs[*best + 1]) - start[i]))
        best = s;
    }
  }
  if (!best) {
    res.message = "the target " + what + " " + show(target) + " is not reachable with " + key +
                  " from " + formatNumber(meta.unit.toDisplay(lo)) + " to " +
                  formatNumber(meta.unit.toDisplay(hi)) + " " + meta.unit.symbol + ": the " + what +
                  " ranges from " + show(fmin) + " to " + show(fmax);
    return res;
  }
  double a = xs[*best], b = xs[*best + 1], fa = fs[*best], fb = fs[*best + 1];
  int side = 0;
  double x = a, fx = fa;
  for (int it = 0; it < 200 && std::abs(fx) > tol && (b - a) > 1e-12 * (hi - lo); ++it) {
    x = (fa != fb) ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    const auto f = metric(at(x));
    if (!f) {  // an invalid set inside the bracket: fall back to bisection of that side
      x = 0.5 * (a + b);
      const auto g = metric(at(x));
      if (!g) break;
      fx = *g - target;
    } else {
      fx = *f - target;
    }
    if ((fx < 0.0) == (fa < 0.0)) {
      a = x;
      fa = fx;
      if (side == -1) fb *= 0.5;  // Illinois
      side = -1;
    } else {
      b = x;
      fb = fx;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  res.value_si = x;
  res.params = at(x);
  res.achieved = fx + target;
  res.converged = std::abs(fx) <= std::max(tol, 1e-6 * std::abs(target));
  if (!res.converged)
    res.message = "the " + what + " jumps near " + key + " = " +
                  formatNumber(meta.unit.toDisplay(x)) + " " + meta.unit.symbol + " (from " +
                  show(fa + target) + " to " + show(fb + target) + "): the target lies in the gap";
  return res;
}
}  // namespace

Solve1DResult solveForPeak(const Mechanism& mech, const ParamValues& start, const std::string& key,
                           double target_Nm, std::optional<std::pair<double, double>> range) {
  const MetricFn f = [&](const ParamValues& p) -> std::optional<double> {
    const auto pk = calcPeak(mech, p);
    if (!pk) return std::nullopt;
    return pk->torque_Nm;
  };
  return solve1D(mech, start, key, target_Nm, 1e-9, f, "peak torque", "N m", 1.0, range);
}

Solve1DResult solveForPata(const Mechanism& mech, const ParamValues& start, const std::string& key,
                           double target_rad, std::optional<std::pair<double, double>> range) {
  const MetricFn f = [&](const ParamValues& p) -> std::optional<double> {
    const auto pk = calcPeak(mech, p);
    if (!pk) return std::nullopt;
    return pk->angle_rad;
  };
  return solve1D(mech, start, key, target_rad, 1e-9, f, "PATA", "deg", 180.0 / kPi, range);
}

}  // namespace exo::torque
