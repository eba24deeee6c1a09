// Arm trajectories (CSV and built-in scripts) and switch events; see arm_script.hpp.
#include "exo/control/arm_script.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/csv_read.hpp"
#include "exo/common/format.hpp"
#include "exo/common/parse_number.hpp"
#include "exo/common/units.hpp"

namespace exo::control {

double ArmTrajectory::at(double t) const {
  if (time_s.empty()) return 0.0;
  if (t <= time_s.front()) return theta_rad.front();
  if (t >= time_s.back()) return theta_rad.back();
  const auto it = std::upper_bound(time_s.begin(), time_s.end(), t);
  const auto i = static_cast<std::size_t>(it - time_s.begin());
  const double u = (t - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
  return theta_rad[i - 1] + u * (theta_rad[i] - theta_rad[i - 1]);
}

double calcArmAcceleration(const ArmTrajectory& arm, double t_s, double half_width_s) {
  requireInRange("Acceleration window", "half_width_s", half_width_s, 1e-3, 1.0, "s");
  const double h = half_width_s;
  return (arm.at(t_s + h) - 2.0 * arm.at(t_s) + arm.at(t_s - h)) / (h * h);
}

namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw InputError("trajectory", "trajectory " + name +
                                     (line ? " line " + std::to_string(line) : "") + ": " + what);
}

}  // namespace

ArmTrajectory parseTrajectoryCsv(const std::string& text, const std::string& name) {
  // core/common's CSV reader (the project's one): header, '#' comments, quotes, line numbers.
  const CsvReadResult csv = parseCsv(text, {"time_s", "shoulder_deg"});
  if (!csv.ok()) {
    std::string all;
    for (const std::string& e : csv.errors) all += (all.empty() ? "" : "; ") + e;
    fail(name, 0, all);
  }
  ArmTrajectory traj;
  traj.source = name;
  for (const std::string& w : csv.warnings) traj.warnings.push_back("trajectory " + name + " " + w);
  if (csv.lines.size() > 10'000'000) fail(name, csv.lines.back(), "more than 10 million samples");
  for (std::size_t i = 0; i < csv.lines.size(); ++i) {
    const std::size_t lineno = csv.lines[i];
    const double tv = csv.columns[0][i], av = csv.columns[1][i];
    if (av < -90.0 || av > 200.0)
      fail(name, lineno, "shoulder_deg = " + formatNumber(av) + " deg is outside -90 to 200 deg");
    if (tv < 0.0) fail(name, lineno, "time_s = " + formatNumber(tv) + " s is negative");
    if (!traj.time_s.empty() && tv <= traj.time_s.back())
      fail(name, lineno, "time_s = " + formatNumber(tv) + " s does not increase");
    traj.time_s.push_back(tv);
    traj.theta_rad.push_back(degToRad(av));
  }
  if (traj.time_s.size() < 2) fail(name, 0, "needs at least 2 samples");
  return traj;
}

ArmTrajectory loadTrajectoryCsv(const std::string& path) {
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::runtime_error& e) {
    throw InputError("trajectory", std::string("trajectory file: ") + e.what());
  }
  return parseTrajectoryCsv(text, path);
}

SwitchEvent parseSwitchEvent(const std::string& text) {
  auto trimmed = [](std::string_view v) {
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
    return v;
  };
  const auto eq = text.find('=');
  const std::string_view sv(text);
  const auto tp = eq == std::string::npos ? std::nullopt : parseNumber(trimmed(sv.substr(0, eq)));
  const auto mp = eq == std::string::npos ? std::nullopt : parseNumber(trimmed(sv.substr(eq + 1)));
  const double t = tp.value_or(0.0), m = mp.value_or(0.0);
  if (!tp || !mp)
    throw InputError("switch", "switch event \"" + text +
                                   "\" is not accepted: expected T=MODE, "
                                   "e.g. 12.5=1 (time in s, mode -1, 0, 1, 2 or 3)");
  requireInRange("Switch time", "switch", t, 0.0, 1e6, "s");
  if (m != std::round(m) || m < -1 || m > 3)
    throw InputError("switch",
                     "Switch mode in \"" + text + "\" is not accepted: expected -1, 0, 1, 2 or 3");
  return {t, static_cast<int>(m)};
}

namespace {

// Piecewise script built at 100 Hz from a function of time.
template <class F>
ArmTrajectory sampleArm(const std::string& name, double duration, F f) {
  ArmTrajectory a;
  a.source = name;
  const int n = static_cast<int>(std::round(duration * 100.0));
  for (int i = 0; i <= n; ++i) {
    const double t = i / 100.0;
    a.time_s.push_back(t);
    a.theta_rad.push_back(degToRad(f(t)));
  }
  return a;
}

// Smooth step from a to b over [t0, t1] (cosine blend).
double blend(double t, double t0, double t1, double a, double b) {
  if (t <= t0) return a;
  if (t >= t1) return b;
  return a + (b - a) * 0.5 * (1.0 - std::cos(kPi * (t - t0) / (t1 - t0)));
}

}  // namespace

std::vector<std::string> scriptNames() {
  return {"paper", "levels", "free"};
}

Script makeScript(const std::string& name) {
  Script s;
  s.name = name;
  if (name == "paper") {
    s.description =
        "seed 002's sequence: walk in free mode; -1 at 5 s, raise the arm to 110 deg and hold "
        "(PATA capture), lower it; levels 1, 2, 3 with overhead work, back to 1; -1 (reset); 0";
    s.duration_s = 420.0;  // mode 0 at 310 s re-takes the slack of the released rod (~100 s)
    s.arm = sampleArm(name, s.duration_s, [](double t) {
      const double walk = 15.0 + 8.0 * std::sin(2.0 * kPi * 0.9 * t);  // arm swing while walking
      if (t < 6.0) return walk;
      if (t < 7.5) return blend(t, 6.0, 7.5, walk, 110.0);
      if (t < 12.0) return 110.0 + 1.5 * std::sin(2.0 * kPi * 1.3 * t);  // held, tremor
      if (t < 13.5) return blend(t, 12.0, 13.5, 110.0, 20.0);
      if (t < 90.0) return 20.0;
      if (t < 92.0) return blend(t, 90.0, 92.0, 20.0, 110.0);
      if (t < 150.0)
        return 110.0 + 10.0 * std::sin(2.0 * kPi * 0.25 * (t - 92.0));  // overhead work
      if (t < 152.0) return blend(t, 150.0, 152.0, 110.0, 20.0);
      return 20.0;
    });
    // Times leave every move room to finish at 0.4 mm/s (the rod push ends near 37 s, level 1
    // near 85 s, the reset near 302 s, free mode near 410 s).
    s.switches = {{5.0, -1},  {40.0, 1},   {100.0, 2}, {120.0, 3},
                  {150.0, 1}, {185.0, -1}, {310.0, 0}};
  } else if (name == "levels") {
    s.description =
        "starts at level 1 (rod at rest, PATA 149.5 deg), arm at 90 deg; 2 at 1 s, 3 at 18 s";
    s.duration_s = 35.0;
    s.initial_mode = 1;
    s.arm = sampleArm(name, s.duration_s, [](double) { return 90.0; });
    s.switches = {{1.0, 2}, {18.0, 3}};
  } else if (name == "free") {
    s.description = "free mode throughout; the arm swings 0-150 deg (walking, reaching, drinking)";
    s.duration_s = 20.0;
    s.arm = sampleArm(name, s.duration_s,
                      [](double t) { return 75.0 - 75.0 * std::cos(2.0 * kPi * 0.2 * t); });
  } else {
    std::string names;
    for (const auto& n : scriptNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("script", "script \"" + name + "\" is not accepted: expected one of " + names);
  }
  return s;
}

}  // namespace exo::control
