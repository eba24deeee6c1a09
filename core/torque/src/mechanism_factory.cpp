// The list of mechanisms. One line per mechanism; torque-b adds "pulley" and "motorised".

#include "exo/common/check.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque {

std::vector<std::string> mechanismIds() { return {"spring_cam", "spring_cam_paper"}; }

std::unique_ptr<Mechanism> makeMechanism(const std::string& id) {
  if (id == "spring_cam") return std::make_unique<SpringCam>(SpringCam::Variant::ExactTangent);
  if (id == "spring_cam_paper") return std::make_unique<SpringCam>(SpringCam::Variant::PaperFormula);
  std::string known;
  for (const auto& i : mechanismIds()) known += (known.empty() ? "" : ", ") + i;
  throw InputError("mechanism", "unknown mechanism '" + id + "': expected one of " + known);
}

}  // namespace exo::torque
