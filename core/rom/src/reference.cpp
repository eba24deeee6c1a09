// Measured ROM tables transcribed from the seed papers (values in deg, stored in rad).

#include "exo/rom/reference.hpp"

#include "exo/common/units.hpp"

namespace exo::rom {
namespace {

MeasuredRom row(std::string key, std::string label, double wo, double wo_sd, double w,
                double w_sd) {
  return {std::move(key),  std::move(label), degToRad(wo),
          degToRad(wo_sd), degToRad(w),      degToRad(w_sd)};
}

}  // namespace

const MeasuredRomTable& measuredRomHitPose() {
  static const MeasuredRomTable t{
      "hit_pose_2025",
      "HIT-POSE passive shoulder exoskeleton",
      "Tian et al. 2025 (seed 001), table V 'Measured ROM without and with HIT-POSE'",
      "5 healthy males, right shoulder, VICON motion capture at 100 Hz; mean +- SD",
      {row("sagittal_fe", "Maximum sagittal F/E angle", 165.13, 2.15, 164.46, 2.21),
       row("horizontal_fe", "Maximum horizontal F/E angle", 159.74, 6.27, 158.28, 7.20)}};
  return t;
}

const MeasuredRomTable& measuredRomBowdenCable() {
  static const MeasuredRomTable t{
      "bowden_cable_2023",
      "Passive Bowden-cable shoulder exoskeleton",
      "Ding et al. 2023 (seed 000), table 2 'Measured ROM of the shoulder joint with and "
      "without the SE'",
      "1 healthy subject, Vicon Vero motion capture, Plug-in-Gait; mean +- SD of five trials",
      {row("flexion", "Flexion", 155.16, 4.88, 150.72, 2.97),
       row("extension", "Extension", 45.22, 2.57, 34.88, 3.63),
       row("abduction", "Abduction", 140.48, 2.53, 136.59, 0.43),
       row("adduction", "Adduction", 36.02, 5.45, 17.23, 1.84),
       row("external_rotation", "External rotation", 77.18, 3.45, 74.99, 3.37),
       row("internal_rotation", "Internal rotation", 64.62, 1.47, 55.79, 1.83)}};
  return t;
}

std::vector<const MeasuredRomTable*> measuredRomTables() {
  return {&measuredRomHitPose(), &measuredRomBowdenCable()};
}

}  // namespace exo::rom
