// beta for a target PATA (pulley_beta.hpp).

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_beta.hpp"

using namespace exo;
using namespace exo::torque;

TEST(SolveBeta, RecoversTheBetaThatProducedAPata) {
  const PulleyMechanism m;
  for (double beta : {-25.0, -7.5, 0.0, 12.0, 28.0}) {
    ParamValues p = m.defaults();
    p[pulley_param::kBeta] = degToRad(beta);
    const double pata = calcPata(m, p);
    const BetaSolution s = solveBetaForPata(m, m.defaults(), pata);
    EXPECT_NEAR(radToDeg(s.beta_rad), beta, 1e-3);  // bisection to 1e-4 deg on a smooth PATA(beta)
    EXPECT_NEAR(radToDeg(s.pata_rad), radToDeg(pata), 1e-3);
  }
}

TEST(SolveBeta, TaskAngle120IsReachableForBothRopePresets) {
  for (const Mechanism* m :
       std::initializer_list<const Mechanism*>{new PulleyMechanism, new MotorisedMechanism}) {
    const BetaSolution s = solveBetaForPata(*m, m->defaults(), degToRad(120.0));
    EXPECT_NEAR(radToDeg(s.pata_rad), 120.0, 0.01);
    EXPECT_GT(s.beta_rad, degToRad(-30.0));
    EXPECT_LT(s.beta_rad, degToRad(30.0));
    delete m;
  }
}

TEST(SolveBeta, UnreachableTaskNamesTheReachableRange) {
  const PulleyMechanism m;
  try {
    solveBetaForPata(m, m.defaults(), degToRad(170.0));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "task_deg");
    const std::string msg = e.what();
    EXPECT_NE(msg.find("between 91.6 and 149.5 deg"), std::string::npos) << msg;
  }
  EXPECT_THROW(solveBetaForPata(m, m.defaults(), degToRad(60.0)), InputError);
}

TEST(SolveBeta, FreeModeHasNoPata) {
  const MotorisedMechanism m;
  ParamValues p = m.defaults();
  p[motorised_param::kLevel] = 0.0;
  EXPECT_THROW(calcPata(m, p), InputError);
}
