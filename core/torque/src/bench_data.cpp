#include "exo/torque/bench_data.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "exo/common/check.hpp"
#include "exo/common/csv_read.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"

namespace exo::torque {

namespace {
MeasuredCurve fromCsv(const CsvReadResult& csv, const std::string& origin) {
  std::vector<std::string> errors = csv.errors;
  MeasuredCurve m;
  for (const auto& w : csv.warnings) m.warnings.push_back(origin + ": " + w);
  if (csv.ok()) {
    for (std::size_t i = 0; i < csv.lines.size(); ++i) {
      const double a = csv.columns[0][i];
      if (a < 0.0 || a > 180.0) {
        errors.push_back("line " + std::to_string(csv.lines[i]) +
                         ": angle_deg = " + formatNumber(a) + " is outside 0 to 180 deg");
        continue;
      }
      m.theta_rad.push_back(degToRad(a));
      m.torque_Nm.push_back(csv.columns[1][i]);
    }
  }
  if (!errors.empty()) {
    std::string msg = origin + ": bad measured curve (columns angle_deg,torque_Nm):";
    for (const auto& e : errors) msg += "\n  " + e;
    for (const auto& w : csv.warnings) msg += "\n  warning: " + w;
    throw InputError("csv", msg);
  }
  return m;
}
}  // namespace

MeasuredCurve parseMeasuredCurve(std::string_view text, const std::string& origin) {
  return fromCsv(parseCsv(text, {"angle_deg", "torque_Nm"}), origin);
}

MeasuredCurve readMeasuredCurve(const std::string& path) {
  return fromCsv(readCsvFile(path, {"angle_deg", "torque_Nm"}), path);
}

MeasuredComparison compareToMeasured(const Mechanism& mech, const ParamValues& p,
                                     const MeasuredCurve& measured) {
  const Curve c = mech.calcCurve(p, measured.theta_rad);
  if (!c.valid()) throw InputError("params", c.invalid_reason);
  const auto peak = calcPeak(mech, p);
  MeasuredComparison out;
  out.points = measured.theta_rad.size();
  out.pata_rad = peak->angle_rad;
  out.model_peak_Nm = peak->torque_Nm;
  double sum = 0.0;
  for (std::size_t i = 0; i < out.points; ++i) {
    const double e = c.torque_Nm[i] - measured.torque_Nm[i];
    sum += e * e;
    if (std::abs(e) > out.max_abs_Nm) {
      out.max_abs_Nm = std::abs(e);
      out.max_at_rad = measured.theta_rad[i];
    }
  }
  out.rms_Nm = out.points ? std::sqrt(sum / static_cast<double>(out.points)) : 0.0;
  // Nearest measured angles below and above the PATA.
  std::optional<std::size_t> below, above;
  for (std::size_t i = 0; i < out.points; ++i) {
    const double a = measured.theta_rad[i];
    if (a <= out.pata_rad && (!below || a > measured.theta_rad[*below])) below = i;
    if (a >= out.pata_rad && (!above || a < measured.theta_rad[*above])) above = i;
  }
  if (below && above) {
    const double a0 = measured.theta_rad[*below], a1 = measured.theta_rad[*above];
    const double t0 = measured.torque_Nm[*below], t1 = measured.torque_Nm[*above];
    const double v = a1 > a0 ? t0 + (t1 - t0) * (out.pata_rad - a0) / (a1 - a0) : t0;
    out.measured_at_pata_Nm = v;
    out.error_at_pata_Nm = peak->torque_Nm - v;
  }
  return out;
}

FitResult fitToMeasured(const Mechanism& mech, const ParamValues& start,
                        const std::vector<std::string>& keys, const MeasuredCurve& measured,
                        const FitOptions& options) {
  FitTarget t;
  t.theta_rad = measured.theta_rad;
  t.torque_Nm = measured.torque_Nm;
  return fitParams(mech, start, keys, t, options);
}

}  // namespace exo::torque
