#pragma once
// One descriptor per torque generator: what the pages and commands need to know of a generator
// besides its physics (Mechanism). It is the only place where a generator's id decides
// anything (the QGroundControl FirmwarePlugin habit): which parameters follow the wearer and by
// which rule, the stature range its paper states, how it is drawn, whether a "beta" places its
// peak, whether that beta sits in rail slots, whether it has a motor with levels (the controller
// preview), and its parts in the 3D view.
//
// Adding a generator: its Mechanism in its own files, its MechanismInfo, and one line in
// registeredMechanisms() (core/torque/src/mechanism_factory.cpp); docs/architecture.md has the
// recipe. Tests and plug-ins add one at run time with registerMechanism (D-ONE-13).

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// How the mechanism view draws a generator (mechanism_drawing.hpp).
enum class DrawingKind {
  None,            ///< no drawing: the view says so
  Rope,            ///< the pulley generator (HIT-POSE)
  RopeWithMotor,   ///< the same rope with HIT-SASE's motor and nut
  SpringCam,       ///< seed 000's spring-cam
  SpringCamPaper,  ///< the same, with the appendix's formulas
};

/// The generator's parts in the 3D view, by mesh name under assets/meshes (empty: the arm only).
struct SceneParts {
  std::vector<std::string> on_link;  ///< turn with the exoskeleton's arm link
  std::vector<std::string> at_cse;   ///< fixed at the CSE (the generator's shell)
  std::vector<std::string> on_back;  ///< on the back
  std::string cuff;                  ///< the sleeve on the upper arm
};

struct MechanismInfo {
  std::string id;                                    ///< Mechanism::id()
  std::function<std::unique_ptr<Mechanism>()> make;  ///< a new model
  /// The parameters the wearer sets (read-only in editors, refused as flags) and the rule that
  /// sets them; no rule: the values do not depend on the wearer.
  std::vector<std::string> wearer_keys;
  std::function<ParamValues(const Wearer&, ParamValues, const AssistTarget&)> for_wearer;
  std::optional<FitRange> fit_range;  ///< the stature range its paper states, if any
  DrawingKind drawing = DrawingKind::None;
  /// A "beta" parameter places the peak (PATA): solve-beta and the fitting page set it for the
  /// task angle.
  bool pata_by_beta = false;
  /// That beta is set by a rail slot (HIT-POSE): the fitting page rounds it to the nearest one.
  bool beta_in_slots = false;
  /// The exoskeleton stops at seed 001's 170 deg safety limit (the rope generators): a task
  /// above it, seen from the wearer, is refused.
  bool safety_stop = false;
  /// A motor sets levels and a free mode: the controller preview and the semi-active device
  /// file apply (HIT-SASE).
  bool has_levels = false;
  SceneParts scene;
};

/// Every registered generator, in registration order (the built-in ones first). A deque: a
/// descriptor stays where it is when another is registered.
const std::deque<MechanismInfo>& registeredMechanisms();

/// The descriptor of `id`; InputError naming the registered ids otherwise.
const MechanismInfo& mechanismInfo(const std::string& id);
/// The descriptor of `id`, or nullptr (an empty id: no generator chosen).
const MechanismInfo* findMechanismInfo(const std::string& id);

/// Adds a generator at run time (a test's, a plug-in's), before any thread asks the registry.
/// InputError when its id is empty, already registered, or it has no factory.
void registerMechanism(MechanismInfo info);

}  // namespace exo::torque
