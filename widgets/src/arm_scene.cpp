#include "exo/widgets/arm_scene.hpp"

#include <Eigen/Geometry>
#include <filesystem>
#include <limits>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/geometry/mesh_load.hpp"
#include "exo/rom/dh.hpp"
#include "exo/rom/kinematics.hpp"
#include "exo/torque/mechanism_info.hpp"

namespace exo::widgets {

namespace {

constexpr double kRefUpperArm_m = 0.186 * kReferenceStature_m;  // tools/make_meshes.py
constexpr double kRefForearm_m = 0.146 * kReferenceStature_m;
constexpr double kRefHand_m = 0.108 * kReferenceStature_m;
constexpr double kRefDuser_m = 0.160;  // the cuff's centre in the meshes (make_meshes.py)
// Where the spring-cam's cam sits on the back, behind the shoulder (D-3D-2), m.
const Eigen::Vector3d kCamOnBack_m(0.08, -0.125, 0.15);

/// x' = origin + R * (S x), S stretching z by `stretch_z` and everything by `scale`.
SceneObject posed(const SceneMeshes& meshes, const std::string& key, const Eigen::Matrix3d& R,
                  const Eigen::Vector3d& origin, double stretch_z, double scale, const Rgb& colour,
                  bool device) {
  SceneObject o;
  o.key = key;
  o.colour = colour;
  o.device = device;
  const auto it = meshes.find(key);
  if (it == meshes.end()) return o;
  o.triangles = it->second.triangles;
  o.vertices.reserve(it->second.vertices.size());
  for (const Eigen::Vector3d& v : it->second.vertices)
    o.vertices.push_back(origin + R * (scale * Eigen::Vector3d(v.x(), v.y(), v.z() * stretch_z)));
  return o;
}

}  // namespace

const std::vector<std::string>& sceneMeshKeys() {
  static const std::vector<std::string> keys = {"wearer/upper_arm",
                                                "wearer/forearm",
                                                "wearer/hand",
                                                "wearer/trunk",
                                                "spring_cam/cuff",
                                                "spring_cam/arm_link",
                                                "spring_cam/shoulder_hinge",
                                                "spring_cam/cam",
                                                "pulley/cuff",
                                                "pulley/arm_link",
                                                "pulley/pulley_housing",
                                                "pulley/pulley",
                                                "motorised/drive_housing"};
  return keys;
}

SceneMeshes loadSceneMeshes(const std::string& meshes_dir) {
  SceneMeshes out;
  for (const std::string& key : sceneMeshKeys()) {
    const std::filesystem::path path = std::filesystem::path(meshes_dir) / (key + ".obj");
    if (!std::filesystem::is_regular_file(path))
      throw InputError("mesh", "the 3D view's mesh " + path.string() +
                                   " is missing (tools/make_meshes.py writes it)");
    out[key] = geometry::loadMesh(path.string(), geometry::LengthUnit::kMillimetre);
  }
  return out;
}

FoundSceneMeshes loadSceneMeshes(const std::vector<std::string>& search_path) {
  for (const std::string& dir : search_path) {
    const std::string meshes_dir = dir + "/meshes";
    if (!std::filesystem::exists(meshes_dir)) continue;
    try {
      return {loadSceneMeshes(meshes_dir), {}};
    } catch (const InputError& e) {
      return {{}, e.what()};
    }
  }
  return {{}, "no assets/meshes directory found"};
}

CsvTable makeArmSceneTable(const ArmScene& scene, rom::ShoulderAngles pose) {
  CsvTable t;
  auto add = [&t](const std::string& name, double v) {
    t.header.push_back(name);
    t.columns.push_back({v});
  };
  add("theta_h_deg", radToDeg(pose.h_rad));
  add("theta_s_deg", radToDeg(pose.s_rad));
  add("collides", scene.collides ? 1.0 : 0.0);
  const std::pair<const char*, Eigen::Vector3d> points[] = {
      {"csu", Eigen::Vector3d::Zero()},
      {"cse", scene.markers.size() > 2
                  ? scene.markers[2].p_m
                  : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())},
      {"sleeve_user", scene.markers.size() > 1
                          ? scene.markers[1].p_m
                          : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())},
      {"sleeve_exo", scene.markers.size() > 3
                         ? scene.markers[3].p_m
                         : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())},
      {"elbow", scene.elbow_m},
      {"wrist", scene.wrist_m}};
  for (const auto& [name, p] : points)
    for (int k = 0; k < 3; ++k) add(std::string(name) + "_" + "xyz"[k] + "_m", p[k]);
  return t;
}

Eigen::Matrix3d calcUpperArmRotation(rom::ShoulderAngles pose) {
  // Table I's sleeve frame at the pose, relative to the same frame with the arm hanging.
  const auto at = [](rom::ShoulderAngles a) {
    const auto rows = rom::wearerDhRows(1.0, a);
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // the rows' rotations, in order
    for (const rom::DhRow& row : rows) R = R * rom::dhTransform(row).rotation();
    return R;
  };
  return at(pose) * at({}).transpose();
}

ArmScene buildArmScene(const SceneMeshes& meshes, const SceneInputs& in) {
  ArmScene scene;
  const Eigen::Matrix3d R_arm = calcUpperArmRotation(in.pose);
  // Elbow flexion turns the forearm forward in the arm's flexion plane (about the arm's x).
  const Eigen::Matrix3d R_fore =
      R_arm * Eigen::AngleAxisd(-in.elbow_flexion_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double l_ua = in.segment_length_m[0], l_fa = in.segment_length_m[1],
               l_h = in.segment_length_m[2];
  scene.elbow_m = R_arm * Eigen::Vector3d(0, 0, l_ua);
  scene.wrist_m = scene.elbow_m + R_fore * Eigen::Vector3d(0, 0, l_fa);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  scene.objects.push_back(posed(meshes, "wearer/trunk", I, Eigen::Vector3d::Zero(), 1.0,
                                in.stature_m / kReferenceStature_m, kTrunkColour, false));
  scene.objects.push_back(posed(meshes, "wearer/upper_arm", R_arm, Eigen::Vector3d::Zero(),
                                l_ua / kRefUpperArm_m, 1.0, kSkinColour, false));
  scene.objects.push_back(posed(meshes, "wearer/forearm", R_fore, scene.elbow_m,
                                l_fa / kRefForearm_m, 1.0, kSkinColour, false));
  scene.objects.push_back(posed(meshes, "wearer/hand", R_fore, scene.wrist_m, l_h / kRefHand_m, 1.0,
                                kSkinColour, false));
  scene.markers.push_back({"CSU (wearer)", Eigen::Vector3d::Zero(), {200, 90, 0}});
  scene.markers.push_back(
      {"sleeve (wearer)", rom::calcWearerSleeve(in.design.duser_m, in.pose), {200, 90, 0}});

  try {
    rom::checkRomDesign(in.design);
    rom::checkExoJointLimits(in.limits);
  } catch (const InputError& e) {
    scene.error = e.what();
    return scene;
  }
  scene.check = rom::checkWearerPose(in.design, in.limits, in.pose);
  scene.collides = scene.check.cell != rom::RomCell::Free;
  const Eigen::Vector3d cse = rom::getCse(in.design);
  const Eigen::Vector3d exo_sleeve = rom::calcExoSleeve(in.design, scene.check.exo);
  scene.markers.push_back({"CSE (exoskeleton)", cse, {30, 60, 150}});
  scene.markers.push_back({"sleeve (exoskeleton)", exo_sleeve, {30, 60, 150}});
  if (in.mechanism.empty()) return scene;

  const Rgb device = scene.collides ? kCollideColour : kDeviceColour;
  // The link turns with the arm, then points from the CSE at the exoskeleton's sleeve point.
  const Eigen::Vector3d u = R_arm * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d d = (exo_sleeve - cse).normalized();
  const Eigen::Matrix3d R_link =
      Eigen::Quaterniond::FromTwoVectors(u, d).toRotationMatrix() * R_arm;
  const torque::MechanismInfo* info = torque::findMechanismInfo(in.mechanism);
  const torque::SceneParts parts = info ? info->scene : torque::SceneParts{};
  if (const std::string& cuff = parts.cuff; !cuff.empty())  // on the arm, at D_user
    scene.objects.push_back(
        posed(meshes, cuff, R_arm, u * (in.design.duser_m - kRefDuser_m), 1.0, 1.0, device, true));
  for (const std::string& key : parts.on_link)
    scene.objects.push_back(posed(meshes, key, R_link, cse, 1.0, 1.0, device, true));
  for (const std::string& key : parts.at_cse)
    scene.objects.push_back(posed(meshes, key, I, cse, 1.0, 1.0, device, true));
  for (const std::string& key : parts.on_back)
    scene.objects.push_back(posed(meshes, key, I, kCamOnBack_m, 1.0, 1.0, device, true));
  return scene;
}

}  // namespace exo::widgets
