// The list of mechanisms. One line per mechanism.

#include "exo/common/check.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque {

std::vector<std::string> mechanismIds() {
  return {"spring_cam", "spring_cam_paper", "pulley", "motorised"};
}

std::unique_ptr<Mechanism> makeMechanism(const std::string& id) {
  if (id == "spring_cam") return std::make_unique<SpringCam>(SpringCam::Variant::ExactTangent);
  if (id == "spring_cam_paper")
    return std::make_unique<SpringCam>(SpringCam::Variant::PaperFormula);
  if (id == "pulley") return std::make_unique<PulleyMechanism>();
  if (id == "motorised") return std::make_unique<MotorisedMechanism>();
  std::string known;
  for (const auto& i : mechanismIds()) known += (known.empty() ? "" : ", ") + i;
  throw InputError("mechanism", "unknown mechanism '" + id + "': expected one of " + known);
}

}  // namespace exo::torque
