// Population view: each cell's fraction equals the mechanism's torque over that wearer's load.

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/population.hpp"

using namespace exo;
using namespace exo::torque;

TEST(Population, FractionIsAssistOverLoadForEveryCell) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  const double task = degToRad(110.0);
  PopulationGrid g;
  g.height_count = 6;
  g.mass_count = 4;
  const PopulationResult r = calcPopulation(*m, p, task, g, 0.3, 0.7);
  ASSERT_EQ(r.cells.size(), 2u * 6u * 4u);
  EXPECT_DOUBLE_EQ(r.assist_Nm, m->calcCurve(p, {task}).torque_Nm[0]);
  std::size_t inside = 0;
  for (const auto& c : r.cells) {
    const Wearer w = makeWearer({c.height_m, c.mass_kg, c.sex, SegmentTableId::Winter2009});
    const double load = calcLoadTorque(w, LoadCase{}, task);
    EXPECT_DOUBLE_EQ(c.load_Nm, load);
    EXPECT_DOUBLE_EQ(c.fraction, r.assist_Nm / load);
    EXPECT_EQ(c.inside, c.fraction >= 0.3 && c.fraction <= 0.7);
    inside += c.inside;
  }
  EXPECT_EQ(inside, r.inside_count);
  EXPECT_DOUBLE_EQ(r.cells.front().height_m, 1.50);
  EXPECT_DOUBLE_EQ(r.cells.back().mass_kg, 120.0);
  // Heavier, taller wearers have larger loads, so a smaller fraction.
  EXPECT_GT(r.cells.front().fraction, r.cells[23].fraction);
}

TEST(Population, BadInputsAreInputErrors) {
  const auto m = makeMechanism("spring_cam");
  PopulationGrid g;
  EXPECT_THROW(calcPopulation(*m, m->defaults(), degToRad(200.0), g), InputError);
  EXPECT_THROW(calcPopulation(*m, m->defaults(), 1.0, g, 0.7, 0.3), InputError);
  g.height_min_m = 1.0;  // below the wearer model's 1.20 m
  EXPECT_THROW(calcPopulation(*m, m->defaults(), 1.0, g), InputError);
}
