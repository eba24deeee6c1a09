// Parameter metadata of the ROM checker. Ranges (display units):
//   phi 0-30 deg: seed 001's design sets go up to 15 deg; 0 = untilted linkage; twice the
//     chosen value bounds what the linkage can tilt before it leaves the wearer's shoulder line.
//   d_v 50-120 mm: the CSU lies about 20 mm below the acromion and rises about 60 mm during
//     elevation (seed 001, refs [31], [32]): the paper's 80 mm is that sum; below 50 mm the joint
//     would sit within the upper arm's own radius (45 mm), 120 mm is 1.5 times the chosen value.
//   d_b -20-40 mm: negative = CSE in front of the CSU (shown to hurt); seed 001 calls large d_b
//     uncomfortable, 40 mm is four times the chosen value.
//   D_user, D_exo 80-300 mm: the sleeve sits on the upper arm (0.186 H: 0.30 m at 1.6 m stature,
//     0.43 m at 2.3 m); 80 mm keeps it clear of the shoulder and twice the largest |d_b|.
//   arm clearance 20-60 mm: upper-arm radius at the deltoid, about 45 mm for an adult upper-arm
//     circumference of 0.28 m (docs/decisions.md D-ROM-5).
//   joint limits: the sagittal joint's maximum is seed 001's 170 deg ("the maximum value of
//     theta_s,exo, which is set to 170 deg due to the safety limit"); the others are not
//     published: horizontal -90..90 deg, sagittal minimum -45 deg (docs/decisions.md D-ROM-6).

#include "exo/rom/design.hpp"

#include <cmath>
#include <iterator>
#include <string>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/rom/kinematics.hpp"

namespace exo::rom {
namespace {
/// RomDesign's fields in romDesignParams() order: the one place that pairs them.
constexpr double RomDesign::*kDesignFields[] = {&RomDesign::phi_rad, &RomDesign::dv_m,
                                                &RomDesign::db_m,    &RomDesign::duser_m,
                                                &RomDesign::dexo_m,  &RomDesign::arm_clearance_m};
}  // namespace

const std::vector<ParamMeta>& romDesignParams() {
  static const std::vector<ParamMeta> metas = {
      {"phi_rad", "Linkage pitch", "phi", units::degree(), degToRad(15.0), 0.0, degToRad(30.0),
       degToRad(0.5), 1,
       "Pitch of the front-and-rear adjustable linkage against the horizontal plane"},
      {"dv_m", "Vertical distance", "d_v", units::millimetre(), 0.080, 0.050, 0.120, 0.001, 0,
       "Distance from the shoulder centre to the horizontal F/E joint along its axis"},
      {"db_m", "Bias distance", "d_b", units::millimetre(), 0.010, -0.020, 0.040, 0.001, 0,
       "Exoskeleton shoulder centre behind the wearer's, seen from above (negative = in front)"},
      {"duser_m", "Sleeve distance (wearer)", "D_user", units::millimetre(), 0.160, 0.080, 0.300,
       0.005, 0, "Wearer's shoulder centre to the arm sleeve"},
      {"dexo_m", "Sleeve distance (exoskeleton)", "D_exo", units::millimetre(), 0.160, 0.080, 0.300,
       0.005, 0, "Exoskeleton's shoulder centre to the arm sleeve"},
      {"arm_clearance_m", "Arm clearance", "r_arm", units::millimetre(), 0.045, 0.020, 0.060, 0.001,
       0, "Least distance of the upper-arm axis from the horizontal joint's centre"},
  };
  return metas;
}

std::vector<double> toValues(const RomDesign& design) {
  std::vector<double> v;
  for (const auto field : kDesignFields) v.push_back(design.*field);
  return v;
}

RomDesign romDesignFromValues(const std::vector<double>& values) {
  constexpr std::size_t n = std::size(kDesignFields);
  if (values.size() != n)
    throw InputError("rom_design", "a ROM design needs " + std::to_string(n) + " values, not " +
                                       std::to_string(values.size()));
  RomDesign d;
  for (std::size_t i = 0; i < n; ++i) d.*kDesignFields[i] = values[i];
  return d;
}

void checkRomDesign(const RomDesign& d) {
  const auto& m = romDesignParams();
  for (std::size_t i = 0; i < m.size(); ++i) checkParam(m[i], d.*kDesignFields[i]);
  const double reach = calcHorizontalJointCentre(d).norm();
  if (!(d.arm_clearance_m < reach))
    throw InputError("arm_clearance_m",
                     "arm clearance (arm_clearance_m) = " + formatNumber(d.arm_clearance_m * 1e3) +
                         " mm is not accepted: it must be smaller than the distance from the "
                         "wearer's shoulder centre to the horizontal joint, " +
                         formatNumber(reach * 1e3, 4) + " mm for this d_v, d_b and phi");
}

const std::vector<ParamMeta>& exoJointLimitParams() {
  static const std::vector<ParamMeta> metas = {
      {"exo_h_min_rad", "Horizontal joint lower stop", "theta_h,exo,min", units::degree(),
       degToRad(-90.0), degToRad(-180.0), 0.0, degToRad(1.0), 0,
       "Lower stop of the exoskeleton's horizontal F/E joint (negative = across the body)"},
      {"exo_h_max_rad", "Horizontal joint upper stop", "theta_h,exo,max", units::degree(),
       degToRad(90.0), 0.0, degToRad(180.0), degToRad(1.0), 0,
       "Upper stop of the exoskeleton's horizontal F/E joint (positive = outward)"},
      {"exo_s_min_rad", "Sagittal joint lower stop", "theta_s,exo,min", units::degree(),
       degToRad(-45.0), degToRad(-90.0), 0.0, degToRad(1.0), 0,
       "Lower stop of the exoskeleton's sagittal F/E joint (negative = extension)"},
      {"exo_s_max_rad", "Sagittal joint upper stop", "theta_s,exo,max", units::degree(),
       degToRad(170.0), degToRad(90.0), degToRad(200.0), degToRad(1.0), 0,
       "Upper stop of the exoskeleton's sagittal F/E joint (170 deg safety limit)"},
  };
  return metas;
}

void checkExoJointLimits(const ExoJointLimits& l) {
  const auto& m = exoJointLimitParams();
  checkParam(m[0], l.h_min_rad);
  checkParam(m[1], l.h_max_rad);
  checkParam(m[2], l.s_min_rad);
  checkParam(m[3], l.s_max_rad);
}

}  // namespace exo::rom
