#pragma once
// What the 3D view shows, without Qt: the wearer's arm and the chosen device's arm-borne parts
// (assets/meshes, written by tools/make_meshes.py) posed at one shoulder angle, both shoulder
// centres and the sleeve points, and whether the pose collides by core/rom's rule. Positions in
// m, in core/rom's frame 0 (origin at the wearer's shoulder centre CSU, z down the hanging arm,
// y forward, x towards the midline of the body; the right arm).
//
// Posing: the upper arm turns with the wearer's shoulder chain (seed 001 table I: the rotation
// that takes the hanging arm to the pose), the forearm and hand by the task's elbow flexion in
// the arm's flexion plane; a segment mesh is stretched along its axis from the reference
// wearer's length to this wearer's. The device's link, cuff, hinge or pulley follow the
// exoskeleton's chain: turned with the arm, then by the small rotation that points them from the
// CSE at the exoskeleton's sleeve point (core/rom's checkWearerPose); the parts fixed to the back
// (the spring-cam's cam, the pulley generator's shell and drive) stay with the trunk
// (docs/decisions.md D-3D-2).

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "exo/common/csv.hpp"
#include "exo/geometry/mesh.hpp"
#include "exo/rom/coupling.hpp"
#include "exo/rom/design.hpp"

namespace exo::widgets {

/// The meshes of assets/meshes, keyed by their path there without ".obj" ("wearer/upper_arm",
/// "spring_cam/cuff", ...), in metres.
using SceneMeshes = std::map<std::string, geometry::Mesh>;

/// Loads every mesh the scene uses from `meshes_dir` (assets/meshes), in millimetres (the
/// script writes mm). Throws InputError naming the file when one is missing or unreadable.
SceneMeshes loadSceneMeshes(const std::string& meshes_dir);

/// The scene's meshes from the first directory of `search_path` that has a meshes/ folder (the
/// asset search path, exo/common/asset_dir.hpp). `error` says why there are none: no such folder,
/// or what loadSceneMeshes(meshes_dir) threw (the 3D view shows it in place of the scene).
struct FoundSceneMeshes {
  SceneMeshes meshes;
  std::string error;  ///< empty: `meshes` holds every key of sceneMeshKeys()
};
FoundSceneMeshes loadSceneMeshes(const std::vector<std::string>& search_path);

/// The keys loadSceneMeshes reads.
const std::vector<std::string>& sceneMeshKeys();

/// The reference wearer the arm meshes are made for (tools/make_meshes.py): 1.75 m, Winter.
inline constexpr double kReferenceStature_m = 1.75;

/// What the scene is built from (SI).
struct SceneInputs {
  double stature_m = kReferenceStature_m;  ///< scales the trunk
  std::array<double, 3> segment_length_m = {
      0.186 * kReferenceStature_m, 0.146 * kReferenceStature_m,
      0.108 * kReferenceStature_m};  ///< upper arm, forearm, hand
  double elbow_flexion_rad = 0.0;    ///< phi, 0 = straight arm
  rom::ShoulderAngles pose;          ///< the wearer's shoulder angles (rad)
  rom::RomDesign design;             ///< the exoskeleton's shoulder structure
  rom::ExoJointLimits limits;
  std::string mechanism;  ///< a makeMechanism id ("spring_cam", "pulley", "motorised"); empty:
                          ///< the wearer alone
};

/// An RGB colour, 0-255.
using Rgb = std::array<int, 3>;

/// One posed mesh.
struct SceneObject {
  std::string key;                        ///< its SceneMeshes key
  std::vector<Eigen::Vector3d> vertices;  ///< posed, frame 0 (m)
  std::vector<std::array<std::uint32_t, 3>> triangles;
  Rgb colour;
  bool device = false;  ///< a part of the exoskeleton (turns red when the pose collides)
};

/// A labelled point drawn over the scene (always visible, even inside the arm).
struct SceneMarker {
  std::string label;
  Eigen::Vector3d p_m;
  Rgb colour;
};

struct ArmScene {
  std::vector<SceneObject> objects;
  std::vector<SceneMarker> markers;  ///< CSU, CSE, the wearer's and the exoskeleton's sleeve points
  rom::PoseCheck check;              ///< the pose against the exoskeleton
  bool collides = false;             ///< check.cell is not Free
  std::string error;                 ///< the design or limits are invalid: no device, the reason
  Eigen::Vector3d elbow_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d wrist_m = Eigen::Vector3d::Zero();
};

/// Colours of the scene (the software and the OpenGL renderer share them).
inline constexpr Rgb kSkinColour = {222, 178, 150};
inline constexpr Rgb kTrunkColour = {150, 162, 178};
inline constexpr Rgb kDeviceColour = {64, 112, 196};
inline constexpr Rgb kCollideColour = {220, 40, 40};

/// Builds the scene. Parts whose mesh is missing from `meshes` are left out.
ArmScene buildArmScene(const SceneMeshes& meshes, const SceneInputs& in);

/// The scene's pose as one CSV row (the 3D view's "Export data as CSV"): theta_h_deg,
/// theta_s_deg, collides (0/1), then x, y, z in m (frame 0) of the CSU, the CSE, the wearer's and
/// the exoskeleton's sleeve points, the elbow and the wrist.
CsvTable makeArmSceneTable(const ArmScene& scene, rom::ShoulderAngles pose);

/// Rotation of the upper arm from hanging to `pose` (seed 001 table I's chain).
Eigen::Matrix3d calcUpperArmRotation(rom::ShoulderAngles pose);

}  // namespace exo::widgets
