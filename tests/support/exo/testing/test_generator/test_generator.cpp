#include "test_generator.hpp"

#include <cmath>

#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/mechanism_info.hpp"

namespace exo::testing {
namespace {

class TorsionSpring : public torque::Mechanism {
 public:
  std::string id() const override { return kTestGeneratorId; }
  std::string title() const override { return "Torsion spring (a test-only generator)"; }
  const std::vector<ParamMeta>& params() const override {
    static const std::vector<ParamMeta> metas = {
        {"k_t",
         "Spring rate",
         "K",
         {"N m/rad", "N m/rad", 1.0},
         3.0,
         0.5,
         10.0,
         0.1,
         1,
         "Torque per radian below the free angle"},
        {"theta_free", "Free angle", "theta_free", units::degree(), degToRad(150.0), degToRad(60.0),
         degToRad(180.0), degToRad(1.0), 0, "Shoulder flexion above which the spring is slack"},
    };
    return metas;
  }
  std::string findParamsProblem(const torque::ParamValues& p) const override {
    return torque::findRangeProblem(*this, p);
  }
  torque::Curve calcCurve(const torque::ParamValues& p,
                          const std::vector<double>& theta_rad) const override {
    torque::Curve c;
    c.theta_rad = theta_rad;
    c.invalid_reason = findParamsProblem(p);
    if (!c.valid()) return c;
    for (double theta : theta_rad) {
      const double wind = std::max(0.0, p[1] - theta);
      c.torque_Nm.push_back(p[0] * wind);
      c.energy_J.push_back(0.5 * p[0] * wind * wind);
    }
    return c;
  }
};

}  // namespace

void registerTestGenerator() {
  if (torque::findMechanismInfo(kTestGeneratorId)) return;
  torque::MechanismInfo info;
  info.id = kTestGeneratorId;
  info.make = [] { return std::make_unique<TorsionSpring>(); };
  torque::registerMechanism(std::move(info));  // everything else: the defaults (none applies)
}

std::string testGeneratorPreset(const std::string& name) {
  return R"j({"format": "exostudio-preset", "version": 1, "name": ")j" + name +
         R"j(", "mechanism": "test_torsion", "title": "Torsion spring (test)",
  "description": "A test-only generator", "source": "tests/support",
  "params": {"k_t": 4.0, "theta_free": 2.6}})j";
}

}  // namespace exo::testing
