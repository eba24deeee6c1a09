// Drive model: transmission constants, limits, steady states and the energy ledger.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/drive.hpp"
#include "exo/torque/motorised.hpp"
#include "test_models.hpp"

using namespace exo;
using namespace exo::control;

using fakes::ConstantForce;

TEST(Drive, SixMillimetresAreSixSpindleTurnsAnd1998MotorTurns) {
  const DriveParams p;
  const double kx = calcNutPerMotorRad();
  EXPECT_NEAR(6e-3 / kx / (2 * kPi), 6.0 * 333.0, 1e-9);
  // Encoder 1024 CPT read in quadrature: 4096 counts per motor turn, 8 183 808 for 6 mm, the
  // same as core/torque's level table counts (one transmission for both).
  EXPECT_NEAR(6e-3 / kx * calcCountsPerMotorRad(), 8183808.0, 1e-6);
  EXPECT_NEAR(calcCountsPerMotorRad() * 2 * kPi, 4096.0, 1e-9);
  EXPECT_EQ(torque::calcEncoderCounts(6e-3), 8183808);
  for (double x : {-0.0301, -0.0123, 0.0042})
    EXPECT_NEAR(x / kx * calcCountsPerMotorRad(), static_cast<double>(torque::calcEncoderCounts(x)),
                0.5);
  EXPECT_NEAR(calcTransmissionEfficiency(p), 0.65 * 0.9 * 0.81, 1e-12);
}

TEST(Drive, CurrentIsLimitedByTheDriverAndByTheVoltage) {
  const DriveParams p;
  auto [lo, hi] = calcCurrentRange(p, 0.0);
  EXPECT_DOUBLE_EQ(hi, 0.9 * 24.0 / 29.4);  // at rest the voltage allows 0.735 A < 1.5 A
  EXPECT_DOUBLE_EQ(lo, -hi);
  const double w_noload = 0.9 * 24.0 / 0.0206;  // back-EMF uses up the voltage
  auto [lo2, hi2] = calcCurrentRange(p, w_noload);
  EXPECT_NEAR(hi2, 0.0, 1e-12);
  EXPECT_LT(lo2, 0.0);
}

TEST(Drive, NoLoadSpeedAtFullVoltageMatchesTheFrictionModel) {
  // With the winding at V_max and no spring, the motor settles where
  // k_t i = c_m + c_t + b_m w and i = (V - k_e w)/R: w = (k_t V/R - c) / (k_t^2/R + b_m).
  const DriveParams p;
  const ConstantForce none(0.0);
  const PlantContext c{&p, &none, 0.0, 0.0};
  DriveState s;
  EnergyLedger e;
  const double V = p.max_duty * p.bus_voltage_V, R = p.resistance_ohm,
               kt = p.torque_constant_Nm_per_A;
  for (int k = 0; k < 20000; ++k) {  // 2 s at 0.1 ms
    const double i = (V - kt * s.omega_rad_s) / R;
    stepDrive(c, i, 1e-4, s, e);
  }
  const double cf = p.motor_friction_Nm + p.transmission_friction_Nm;
  const double w = (kt * V / R - cf) / (kt * kt / R + p.motor_viscous_Nms);
  EXPECT_NEAR(s.omega_rad_s, w, 1e-3 * w);  // 0.1 %: tanh(w/0.5) = 1 to 1e-900 at w ~ 1000 rad/s
  EXPECT_NEAR(s.omega_rad_s * 60 / (2 * kPi), 9500.0, 500.0);  // roughly the 24 V no-load speed
}

TEST(Drive, LedgerBalancesAndLoadedLossesFollowTheEfficiency) {
  // Constant current against a 300 N spring force: electrical energy = copper + frictions +
  // transmission + kinetic + wire work, and the loaded part of the transmission loss is
  // (1/eta - 1) times the wire work.
  const DriveParams p;
  const ConstantForce spring(300.0);
  const PlantContext c{&p, &spring, 0.0, 1.0};
  DriveState s;
  EnergyLedger e;
  for (int k = 0; k < 10000; ++k) stepDrive(c, 0.05, 1e-4, s, e);
  const double ke = 0.5 * calcShaftInertia(p) * s.omega_rad_s * s.omega_rad_s;
  const double mech = e.copper_J + e.motor_friction_J + e.transmission_J + ke + e.wire_work_J;
  EXPECT_NEAR(e.electrical_J, mech, 1e-9 * e.electrical_J);  // RK4 on a smooth ODE: round-off level
  EXPECT_NEAR(e.battery_J, e.electrical_J + e.driver_J, 1e-12);
  EXPECT_NEAR(e.wire_work_J, 300.0 * s.theta_rad * calcNutPerMotorRad(), 1e-9);
  const double eta = calcTransmissionEfficiency(p);
  // Unloaded transmission drag c_t * theta (the motor ran one way) is the rest of the loss.
  const double loaded = e.transmission_J - p.transmission_friction_Nm * s.theta_rad;
  EXPECT_NEAR(loaded, (1 / eta - 1) * e.wire_work_J, 1e-3 * loaded);  // tanh start-up: 0.1 %
  EXPECT_GT(s.omega_rad_s, 0.0);
}

TEST(Drive, ParametersAreCheckedAndEditable) {
  DriveParams p;
  EXPECT_NO_THROW(checkDriveParams(p));
  EXPECT_TRUE(setDriveParam(p, "bus_voltage_V", 36.0));
  EXPECT_EQ(p.bus_voltage_V, 36.0);
  // The transmission is core/torque's, not a second editable copy (D-CONTROL-4).
  EXPECT_FALSE(setDriveParam(p, "gear_ratio", 250.0));
  EXPECT_FALSE(setDriveParam(p, "encoder_cpt", 512.0));
  EXPECT_THROW(setDriveParam(p, "resistance_ohm", -1.0), InputError);
  EXPECT_FALSE(setDriveParam(p, "nope", 1.0));
  for (const auto& m : driveParams()) {
    EXPECT_FALSE(m.description.empty()) << m.key;  // every constant states its source
    EXPECT_LE(m.min_value, m.default_value) << m.key;
    EXPECT_GE(m.max_value, m.default_value) << m.key;
  }
}
