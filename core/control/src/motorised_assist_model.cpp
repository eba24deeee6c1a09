// core/torque's motorised generator as the controller's mechanism (see the header).
//
// For a rod setting beta the torque model fixes, once, everything that does not move with the
// arm or the nut: the rope layout (pulley 3 at beta, pulley 4 fixed), the reference angle theta_r
// where level 1 peaks (D-TORQUE-B-5), the rope length L_A'B'(theta_r) there and the inner
// tangent l_p (seed 002 eq. 3-4). `calcLevelTable` gives the level nut travels
// (x_1 = tau_d / (r K) - l_0 - l_p, then +6 mm each) and the free-mode slack limit (the largest
// travel with a slack wire at every angle of [0, 180 deg]). At any nut travel x_n and arm angle
// theta the spring extension is then the torque model's own
//     dL = L_A'B'(theta) - L_A'B'(theta_r) + x_n + l_0 + l_p,
// F_s = K max(dL, 0), tau = F_s L_exo(theta), E = 1/2 K max(dL, 0)^2: at a level's nut travel
// this is exactly MotorisedMechanism::calcCurve at that level (tested), and in between it is
// the same spring. Unlike a spring that depends on the nut alone, the arm now does work on the
// spring; the preview's energy balance runs through the wire work and is unaffected (D-CONTROL-2).
//
// The per-beta setting costs one level table (four 1801-sample curves); it is computed on first
// use and kept for the last few betas (a capture sets a new beta once). The rope state at one
// arm angle is kept per thread, since the drive asks 16 times per control period at one angle.
#include "exo/control/motorised_assist_model.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/preset.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_beta.hpp"
#include "exo/torque/pulley_geometry.hpp"

namespace exo::control {

namespace mp = torque::motorised_param;

struct MotorisedAssistModel::Setting {
  Setting(double b, torque::MotorisedLevels t, const torque::PulleyGeometry& g)
      : beta(b), table(std::move(t)), solver(g) {}
  double beta;
  torque::MotorisedLevels table;
  torque::RopeSolver solver;
  double length_ref_m = 0.0;  ///< L_A'B'(theta_r)
  double offset_m = 0.0;      ///< l_0 + l_p
  std::uint64_t serial = 0;   ///< unique over the process, for the per-thread rope cache
};

namespace {
constexpr std::size_t kCacheSize = 8;
std::atomic<std::uint64_t> g_serial{0};

struct RopeMemo {
  std::uint64_t serial = 0;  // 0 = empty (serials start at 1)
  double theta = 0.0, length = 0.0, arm = 0.0;
};
thread_local RopeMemo t_memo;
}  // namespace

MotorisedAssistModel::MotorisedAssistModel(const torque::ParamValues& base, const Wearer& wearer,
                                           const AssistTarget& target)
    : p_(torque::motorisedSetForWearer(wearer, base, target)), wearer_(wearer), target_(target) {
  p_[mp::kLevel] = 1.0;
  if (const std::string why = torque::findRangeProblem(mech_, p_); !why.empty())
    throw InputError("params", "motorised set is invalid: " + why);
  (void)settingFor(betaRange().first);  // validates the set for this wearer at the rod's rest
}

std::string MotorisedAssistModel::title() const {
  return mech_.title();
}

std::pair<double, double> MotorisedAssistModel::betaRange() const {
  const ParamMeta& m = mech_.params()[mp::kBeta];
  return {m.min_value, m.max_value};
}

double MotorisedAssistModel::targetTorque() const {
  return p_[mp::kTauLow];
}

torque::ParamValues MotorisedAssistModel::paramsAt(double beta_rad, int level) const {
  torque::ParamValues p = p_;
  p[mp::kBeta] = beta_rad;
  p[mp::kLevel] = level;
  return p;
}

std::shared_ptr<const MotorisedAssistModel::Setting> MotorisedAssistModel::settingFor(
    double beta_rad) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < cache_.size(); ++i)
      if (cache_[i]->beta == beta_rad) {
        if (i > 0)
          std::rotate(cache_.begin(), cache_.begin() + static_cast<std::ptrdiff_t>(i),
                      cache_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        return cache_.front();
      }
  }
  // One source of truth: the level table of core/torque for this wearer (D-CONTROL-1).
  const torque::ParamValues p = paramsAt(beta_rad, 1);
  auto s =
      std::make_shared<Setting>(beta_rad, torque::calcLevelTable(wearer_, beta_rad, p_, target_),
                                torque::motorisedGeometryOf(p));
  const torque::RopeState ref = s->solver.at(s->table.force_arm_angle_rad);
  if (!ref.valid()) throw InputError("params", "motorised set is invalid: " + ref.invalid_reason);
  s->length_ref_m = ref.length_m;
  s->offset_m = p_[mp::kL0] + s->table.inner_tangent_m;
  s->serial = ++g_serial;
  const std::lock_guard<std::mutex> lock(mutex_);
  cache_.insert(cache_.begin(), s);
  if (cache_.size() > kCacheSize) cache_.pop_back();
  return s;
}

torque::MotorisedLevels MotorisedAssistModel::levelTable(double beta_rad) const {
  return settingFor(beta_rad)->table;
}

double MotorisedAssistModel::calcPata(double beta_rad) const {
  return settingFor(beta_rad)->table.levels[1].pata_rad;
}

double MotorisedAssistModel::calcBetaForPata(double pata_rad) const {
  const auto [lo, hi] = betaRange();
  if (pata_rad >= calcPata(lo)) return lo;  // PATA falls as beta rises (tested in core/torque)
  if (pata_rad <= calcPata(hi)) return hi;
  return torque::solveBetaForPata(mech_, paramsAt(0.0, 1), pata_rad).beta_rad;
}

double MotorisedAssistModel::calcRodNutTravel(double beta_rad) const {
  return torque::calcPataNutTravel(p_, beta_rad);  // eq. 1-2
}

ModeTravels MotorisedAssistModel::calcModeTravels(double beta_rad) const {
  const auto s = settingFor(beta_rad);
  const torque::MotorisedLevels& t = s->table;
  ModeTravels m;
  m.slack_limit_m = t.levels[0].nut_travel_m;
  for (std::size_t i = 0; i < 3; ++i) {
    m.level_m[i] = t.levels[i + 1].nut_travel_m;
    m.peak_torque_Nm[i] = t.levels[i + 1].peak_torque_Nm;
  }
  m.pata_rad = t.levels[1].pata_rad;
  return m;
}

std::pair<double, double> MotorisedAssistModel::calcExtension(const AssistState& st) const {
  const auto s = settingFor(st.beta_rad);
  const double theta = std::clamp(st.theta_rad, 0.0, kPi);  // the set is checked on [0, pi]
  RopeMemo& m = t_memo;
  if (m.serial != s->serial || m.theta != theta) {
    const torque::RopeState rope = s->solver.at(theta);
    // A set valid on calcLevelTable's 0.1 deg grid has a rope path between its samples; should
    // one ever fail, the spring is taken as slack rather than producing NaN.
    m = {s->serial, theta, rope.valid() ? rope.length_m : -1.0,
         rope.valid() ? rope.moment_arm_m : 0.0};
    if (!rope.valid()) m.length = s->length_ref_m - s->offset_m - 1.0;  // 1 m slack
  }
  const double ext = std::max(0.0, m.length - s->length_ref_m + st.nut_travel_m + s->offset_m);
  return {ext, m.arm};
}

double MotorisedAssistModel::calcSpringForce(const AssistState& s) const {
  return p_[mp::kK] * calcExtension(s).first;
}

double MotorisedAssistModel::calcAssistTorque(const AssistState& s) const {
  const auto [ext, arm] = calcExtension(s);
  return p_[mp::kK] * ext * arm;
}

double MotorisedAssistModel::calcSpringEnergy(const AssistState& s) const {
  const double ext = calcExtension(s).first;
  return 0.5 * p_[mp::kK] * ext * ext;
}

std::unique_ptr<MotorisedAssistModel> makeDefaultAssistModel(
    const Wearer& wearer, const std::vector<std::string>& search_dirs, const AssistTarget& target) {
  const torque::Preset preset = torque::findPreset(kDefaultMotorisedPreset, search_dirs);
  if (preset.mechanism != "motorised")
    throw InputError("preset", preset.origin + ": mechanism is \"" + preset.mechanism +
                                   "\", the controller preview needs \"motorised\"");
  return std::make_unique<MotorisedAssistModel>(preset.params, wearer, target);
}

}  // namespace exo::control
