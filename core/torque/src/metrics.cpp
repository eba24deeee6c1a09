// Metrics of any mechanism (see metrics.hpp). Everything is computed from calcCurve, so a new
// mechanism gets them without code of its own.

#include "exo/torque/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/assist_fraction.hpp"

namespace exo::torque {

namespace {
constexpr int kCoarseSamples = 361;  // 0.5 deg over [0, pi]
constexpr int kFineSamples = 41;     // over +- one coarse step: 0.025 deg

std::vector<double> uniformGrid(double from, double to, int n) {
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) g[static_cast<std::size_t>(i)] = from + (to - from) * i / (n - 1);
  g.back() = to;
  return g;
}

std::size_t argmax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}
}  // namespace

double metricsGridStep() {
  return kPi / (kCoarseSamples - 1);
}

std::optional<Peak> calcPeak(const Mechanism& mech, const ParamValues& p) {
  const Curve coarse = mech.calcCurve(p, uniformGrid(0.0, kPi, kCoarseSamples));
  if (!coarse.valid()) return std::nullopt;
  const std::size_t i = argmax(coarse.torque_Nm);
  if (i == 0 || i + 1 == coarse.torque_Nm.size())
    return Peak{coarse.torque_Nm[i], coarse.theta_rad[i]};  // at an end of the range
  const Curve fine = mech.calcCurve(
      p, uniformGrid(coarse.theta_rad[i - 1], coarse.theta_rad[i + 1], kFineSamples));
  if (!fine.valid()) return std::nullopt;
  const auto& f = fine.torque_Nm;
  const std::size_t j = argmax(f);
  if (j == 0 || j + 1 == f.size()) return Peak{f[j], fine.theta_rad[j]};
  const double h = fine.theta_rad[1] - fine.theta_rad[0];
  const double curv = f[j - 1] - 2.0 * f[j] + f[j + 1];
  if (!(curv < 0.0)) return Peak{f[j], fine.theta_rad[j]};  // flat top: the sample itself
  const double shift = 0.5 * (f[j - 1] - f[j + 1]) / curv;  // in steps, within [-0.5, 0.5]
  return Peak{f[j] - 0.125 * (f[j - 1] - f[j + 1]) * (f[j - 1] - f[j + 1]) / curv,
              fine.theta_rad[j] + shift * h};
}

ZoneClass classifyTorque(double torque_Nm) {
  if (torque_Nm > kZeroTorqueTol_Nm) return ZoneClass::Assist;
  if (torque_Nm < -kZeroTorqueTol_Nm) return ZoneClass::Negative;
  return ZoneClass::Zero;
}

bool isNoAssistZone(const Zone& z) {
  return z.kind == "zero" || z.kind == "negative";
}

std::vector<Zone> findZones(const Curve& curve, std::optional<double> critical_rad) {
  std::vector<Zone> zones;
  const auto& th = curve.theta_rad;
  const auto& tau = curve.torque_Nm;
  if (tau.empty()) return zones;
  auto cls = [&](std::size_t i) { return classifyTorque(tau[i]); };
  // Edge between sample a (non-zero) and b (zero): where the line through a and its neighbour
  // of the same class away from b reaches zero, clamped into [a, b]. Between an assisting and a
  // negative sample: where the line through the two crosses zero.
  auto edge = [&](std::size_t a, std::size_t b) {
    if (cls(b) != ZoneClass::Zero)  // sign change
      return th[a] + tau[a] * (th[b] - th[a]) / (tau[a] - tau[b]);
    const std::size_t c = b > a ? (a > 0 ? a - 1 : a) : (a + 1 < tau.size() ? a + 1 : a);
    double x = th[b];
    if (c != a && cls(c) == cls(a) && tau[c] != tau[a]) {
      x = th[a] + tau[a] * (th[a] - th[c]) / (tau[c] - tau[a]);
    }
    return std::clamp(x, std::min(th[a], th[b]), std::max(th[a], th[b]));
  };
  std::size_t start = 0;
  double from = th.front();
  for (std::size_t i = 1; i <= tau.size(); ++i) {
    if (i < tau.size() && cls(i) == cls(start)) continue;
    const ZoneClass k = cls(start);
    const double to = i == tau.size()        ? th.back()
                      : k == ZoneClass::Zero ? edge(i, i - 1)
                                             : edge(i - 1, i);
    if (k == ZoneClass::Zero) {
      zones.push_back({from, to, "zero"});
    } else if (k == ZoneClass::Negative) {
      zones.push_back({from, to, "negative"});
    } else if (critical_rad && *critical_rad > from && *critical_rad < to) {
      zones.push_back({from, *critical_rad, "phase_I"});
      zones.push_back({*critical_rad, to, "phase_II"});
    } else if (critical_rad) {
      zones.push_back({from, to, to <= *critical_rad ? "phase_I" : "phase_II"});
    } else {
      zones.push_back({from, to, "assist"});
    }
    from = to;
    start = i;
  }
  return zones;
}

std::vector<Zone> calcZones(const Mechanism& mech, const ParamValues& p, const Curve& curve,
                            std::optional<double> critical_rad) {
  std::vector<Zone> zones = findZones(curve, critical_rad);
  const auto& th = curve.theta_rad;
  auto classAt = [&](double t) {
    const Curve c = mech.calcCurve(p, {t});
    return c.valid() ? classifyTorque(c.torque_Nm[0]) : ZoneClass::Zero;
  };
  auto classOf = [](const Zone& z) {
    return z.kind == "zero"       ? ZoneClass::Zero
           : z.kind == "negative" ? ZoneClass::Negative
                                  : ZoneClass::Assist;
  };
  for (std::size_t z = 0; z + 1 < zones.size(); ++z) {
    const ZoneClass left = classOf(zones[z]), right = classOf(zones[z + 1]);
    if (left == right) continue;  // a phase_I / phase_II split at theta_c
    const double edge = zones[z].to_rad;
    // The grid samples around the edge.
    const auto it = std::upper_bound(th.begin(), th.end(), edge);
    if (it == th.begin() || it == th.end()) continue;
    double lo = *(it - 1), hi = *it;  // lo on the left zone's side
    if (edge == lo && it - 1 != th.begin()) lo = *(it - 2);
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (lo + hi);
      (classAt(mid) == left ? lo : hi) = mid;
    }
    zones[z].to_rad = zones[z + 1].from_rad = 0.5 * (lo + hi);
  }
  return zones;
}

Metrics calcMetrics(const Mechanism& mech, const ParamValues& p) {
  const Curve curve = mech.calcCurve(p, uniformGrid(0.0, kPi, kCoarseSamples));
  if (!curve.valid()) throw InputError("params", curve.invalid_reason);
  Metrics m;
  m.peak = *calcPeak(mech, p);
  m.critical_rad = mech.calcCriticalAngle(p);
  m.zones = calcZones(mech, p, curve, m.critical_rad);
  m.max_energy_J = *std::max_element(curve.energy_J.begin(), curve.energy_J.end());
  return m;
}

std::vector<std::optional<double>> calcAssistFraction(const Curve& curve,
                                                      const std::vector<double>& load_Nm) {
  std::vector<std::optional<double>> out(curve.torque_Nm.size());
  if (load_Nm.size() != curve.torque_Nm.size())
    throw std::invalid_argument("calcAssistFraction: load and torque differ in length");
  double max_load = 0.0;
  for (double l : load_Nm) max_load = std::max(max_load, l);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = calcAssistFractionAt(curve.torque_Nm[i], load_Nm[i], max_load);
  return out;
}

std::optional<double> calcAssistFractionAt(double torque_Nm, double load_Nm, double peak_load_Nm) {
  if (load_Nm > kAssistFractionMinLoadShare * peak_load_Nm && load_Nm > 0.0)
    return torque_Nm / load_Nm;
  return std::nullopt;
}

std::vector<Sensitivity> calcSensitivities(const Mechanism& mech, const ParamValues& p) {
  const auto base = calcPeak(mech, p);
  if (!base) throw InputError("params", mech.findParamsProblem(p));
  std::vector<Sensitivity> out;
  const auto& metas = mech.params();
  for (std::size_t i = 0; i < metas.size(); ++i) {
    Sensitivity s;
    s.key = metas[i].key;
    const double h = kSensitivityRelStep * (metas[i].max_value - metas[i].min_value);
    s.step_si = h;
    ParamValues up = p, down = p;
    up[i] = p[i] + h;
    down[i] = p[i] - h;
    const std::optional<Peak> pu = up[i] <= metas[i].max_value ? calcPeak(mech, up) : std::nullopt;
    const std::optional<Peak> pd =
        down[i] >= metas[i].min_value ? calcPeak(mech, down) : std::nullopt;
    if (pu && pd) {
      s.dpeak_Nm = (pu->torque_Nm - pd->torque_Nm) / (2.0 * h);
      s.dpata_rad = (pu->angle_rad - pd->angle_rad) / (2.0 * h);
    } else if (pu || pd) {
      s.central = false;
      const Peak& q = pu ? *pu : *pd;
      const double dh = pu ? h : -h;
      s.dpeak_Nm = (q.torque_Nm - base->torque_Nm) / dh;
      s.dpata_rad = (q.angle_rad - base->angle_rad) / dh;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace exo::torque
