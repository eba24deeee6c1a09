// The list of torque generators: one MechanismInfo per generator (mechanism_info.hpp), one line
// each in builtIn(). Every other file asks the descriptor, never the id.

#include "exo/common/check.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/spring_cam.hpp"

namespace exo::torque {
namespace {

MechanismInfo springCamInfo(SpringCam::Variant variant) {
  const bool paper = variant == SpringCam::Variant::PaperFormula;
  MechanismInfo i;
  i.id = paper ? "spring_cam_paper" : "spring_cam";
  i.make = [variant] { return std::make_unique<SpringCam>(variant); };
  if (!paper) i.fit_range = fitRangeBowdenCable();  // seed 000's device (1.65-1.85 m)
  i.drawing = paper ? DrawingKind::SpringCamPaper : DrawingKind::SpringCam;
  i.scene = {{"spring_cam/arm_link", "spring_cam/shoulder_hinge"},
             {},
             {"spring_cam/cam"},
             "spring_cam/cuff"};
  return i;
}

MechanismInfo pulleyInfo() {
  MechanismInfo i;
  i.id = "pulley";
  i.make = [] { return std::make_unique<PulleyMechanism>(); };
  i.drawing = DrawingKind::Rope;
  i.pata_by_beta = true;
  i.beta_in_slots = true;  // HIT-POSE's rail slots (seed 001)
  i.safety_stop = true;
  i.scene = {{"pulley/arm_link", "pulley/pulley"}, {"pulley/pulley_housing"}, {}, "pulley/cuff"};
  return i;
}

MechanismInfo motorisedInfo() {
  MechanismInfo i;
  i.id = "motorised";
  i.make = [] { return std::make_unique<MotorisedMechanism>(); };
  i.wearer_keys = {"tau_low"};  // seed 002 eq. 7: the low level follows the wearer
  i.for_wearer = [](const Wearer& w, ParamValues v, const AssistTarget& t) {
    return motorisedSetForWearer(w, std::move(v), t);
  };
  i.drawing = DrawingKind::RopeWithMotor;
  i.pata_by_beta = true;  // the motor sets any beta
  i.safety_stop = true;
  i.has_levels = true;
  i.scene = {{"pulley/arm_link", "pulley/pulley"},
             {"pulley/pulley_housing", "motorised/drive_housing"},
             {},
             "pulley/cuff"};
  return i;
}

std::deque<MechanismInfo>& registry() {
  static std::deque<MechanismInfo> all = {
      springCamInfo(SpringCam::Variant::ExactTangent),
      springCamInfo(SpringCam::Variant::PaperFormula),
      pulleyInfo(),
      motorisedInfo(),
  };
  return all;
}

std::string knownIds() {
  std::string known;
  for (const MechanismInfo& i : registry()) known += (known.empty() ? "" : ", ") + i.id;
  return known;
}

}  // namespace

const std::deque<MechanismInfo>& registeredMechanisms() {
  return registry();
}

const MechanismInfo* findMechanismInfo(const std::string& id) {
  for (const MechanismInfo& i : registry())
    if (i.id == id) return &i;
  return nullptr;
}

const MechanismInfo& mechanismInfo(const std::string& id) {
  if (const MechanismInfo* i = findMechanismInfo(id)) return *i;
  throw InputError("mechanism", "unknown mechanism '" + id + "': expected one of " + knownIds());
}

void registerMechanism(MechanismInfo info) {
  if (info.id.empty() || !info.make)
    throw InputError("mechanism", "a generator needs an id and a factory to be registered");
  for (const MechanismInfo& i : registry())
    if (i.id == info.id)
      throw InputError("mechanism", "a generator '" + info.id + "' is already registered");
  registry().push_back(std::move(info));
}

std::vector<std::string> mechanismIds() {
  std::vector<std::string> ids;
  for (const MechanismInfo& i : registry()) ids.push_back(i.id);
  return ids;
}

std::unique_ptr<Mechanism> makeMechanism(const std::string& id) {
  return mechanismInfo(id).make();
}

}  // namespace exo::torque
