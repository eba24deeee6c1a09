#pragma once
// Motorised pulley/wire generator with assistance levels and free mode (HIT-SASE, Tian et al.
// 2025, seed 002; SPEC 4.3), built on the HIT-POSE rope geometry (pulley_geometry.hpp). The
// model is explained at the top of motorised.cpp (the mechanism); the per-set PATA fixed point
// is motorised_setting.cpp, the drive train and the level table motorised_drive.cpp.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/pulley_geometry.hpp"

namespace exo::torque {

/// Drive train of seed 002 (Maxon EC-max 16 + GP 22 S spindle drive + Encoder 16 EASY).
inline constexpr double kSpindlePitch_m = 0.001;   ///< ball-screw pitch p (m per turn)
inline constexpr double kGearRatio = 333.0;        ///< motor turns per spindle turn
inline constexpr int kEncoderLinesPerTurn = 1024;  ///< encoder counts per turn (CPT), 1 channel
inline constexpr int kQuadrature = 4;              ///< EPOS4 counts both edges of A and B
inline constexpr double kLevelStep_m = 0.006;      ///< nut travel between levels (6 mm)
inline constexpr int kMaxLevel = 3;

/// Parameter order of MotorisedMechanism.
namespace motorised_param {
enum : std::size_t {
  kK = 0,   ///< "k": spring group stiffness K (N/m)
  kL0,      ///< "l0": initial tension length l_0 (m)
  kR1,      ///< "r1" (m)
  kR2,      ///< "r2" (m)
  kR3,      ///< "r3" (m)
  kAlpha,   ///< "alpha" (rad)
  kBeta,    ///< "beta" (rad), set by the motor in mode -1
  kRadius,  ///< "r_pulley": R_2 = R_3 (m)
  kDelta,   ///< "delta": parallelogram base angle (rad)
  kTauLow,  ///< "tau_low": low-level peak torque, 0.5 tau_load(90 deg) of the wearer (N m)
  kLevel,   ///< "level": 0 free mode, 1 low, 2 medium, 3 high
  kTravel,  ///< "travel_max": largest spring extension (m)
  kCount
};
}  // namespace motorised_param

class MotorisedMechanism final : public Mechanism {
 public:
  std::string id() const override { return "motorised"; }
  std::string title() const override;
  const std::vector<ParamMeta>& params() const override;
  std::string findParamsProblem(const ParamValues& p) const override;
  /// Level 0 (free mode): zero torque and energy at every angle (the wire is slack).
  Curve calcCurve(const ParamValues& p, const std::vector<double>& theta_rad) const override;
  std::optional<double> calcCriticalAngle(const ParamValues& p) const override;
};

/// The rope layout of a MotorisedMechanism parameter set (pulley 4 fixed: RopeExit::FixedPulley).
PulleyGeometry motorisedGeometryOf(const ParamValues& p);

/// Where the force arm L_exo is largest on [0, 170 deg]: the "force arm at the PATA" r of
/// seed 002 eq. 9 and its angle.
struct ForceArm {
  double angle_rad = 0.0;
  double arm_m = 0.0;
};
/// Scan at 1 deg, then golden-section search to 1e-9 rad. InputError-free: returns arm 0 when
/// the geometry fails (callers check the geometry first).
ForceArm calcForceArm(const PulleyGeometry& g);

/// Pulley travel on the rail d = r2 (tan 30 deg + tan beta) (m), seed 002 eq. 1.
double calcPulleyTravel(double r2_m, double beta_rad);
/// Nut travel that puts pulley 3 at beta, x_n = -d / tan(delta) with d = calcPulleyTravel (m),
/// seed 002 eq. 1-2. `params` are the motorised values (motorised_param; r2 and delta used).
double calcPataNutTravel(const ParamValues& params, double beta_rad);
/// Inner tangent l_p = sqrt(d_c^2 - (R2 + R3)^2), d_c = d + R2 + R3 (m), seed 002 eq. 3-4.
double calcInnerTangent(double pulley_travel_m, double radius_m);
/// Nut travel for low level x_n = tau / (r K) - l_0 - l_p (m), seed 002 eq. 9.
double calcLowLevelNutTravel(double tau_low_Nm, double force_arm_m, double stiffness_N_per_m,
                             double l0_m, double inner_tangent_m);
/// Spindle angle theta_m = (2 pi / p) x_n (rad): SPEC 4.3's unit correction of seed 002 eq. 10.
double calcSpindleAngle(double nut_travel_m);
/// Motor shaft angle = 333 theta_m (rad).
double calcMotorAngle(double nut_travel_m);
/// Motor encoder position in quadrature counts: motor turns x 1024 x 4 (D-TORQUE-B-7).
std::int64_t calcEncoderCounts(double nut_travel_m);

/// One row of the device's level table.
struct MotorLevel {
  int level = 0;              ///< 0 free, 1 low, 2 medium, 3 high
  double nut_travel_m = 0.0;  ///< x_n from the spring's l_0 reference (m)
  double spindle_angle_rad = 0.0;
  double motor_angle_rad = 0.0;
  std::int64_t encoder_counts = 0;
  double peak_torque_Nm = 0.0;  ///< peak of the level's curve (0 in free mode)
  double pata_rad = 0.0;        ///< angle of that peak (0 in free mode)
};

/// What the configuration file needs for one wearer and one beta.
struct MotorisedLevels {
  double beta_rad = 0.0;
  double target_torque_Nm = 0.0;      ///< tau_d = 0.5 tau_load(90 deg) of the wearer
  double pulley_travel_m = 0.0;       ///< d
  double pata_nut_travel_m = 0.0;     ///< x_n = -d / tan(delta) of the set-PATA stroke (mode -1)
  double pata_motor_angle_rad = 0.0;  ///< motor angle of that stroke
  std::int64_t pata_encoder_counts = 0;
  double inner_tangent_m = 0.0;      ///< l_p
  double force_arm_m = 0.0;          ///< r
  double force_arm_angle_rad = 0.0;  ///< where r is taken
  std::vector<MotorLevel> levels;    ///< levels 0, 1, 2, 3
};

/// The level table of `wearer` at `beta_rad`, with the other parameters from `base` (a valid
/// MotorisedMechanism set; its tau_low, beta and level are replaced). Level 0's nut position is
/// the slack limit: the largest nut travel at which the wire is slack at every angle of
/// [0, 180 deg]. Throws InputError for a beta outside [-30, 30] deg or an invalid set.
MotorisedLevels calcLevelTable(const Wearer& wearer, double beta_rad, const ParamValues& base,
                               const AssistTarget& target = {});

}  // namespace exo::torque
