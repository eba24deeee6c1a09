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

TEST(Population, MetadataRangesAreWhatTheCalculationAccepts) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  PopulationGrid g;
  g.height_count = g.mass_count = 1;
  const auto& metas = populationParams();
  ASSERT_EQ(metas.size(), 3u);
  const ParamMeta& task = *findParam(metas, "task_rad");
  const ParamMeta& lo = *findParam(metas, "band_lo");
  const ParamMeta& hi = *findParam(metas, "band_hi");
  // 1e-9 inside or outside an edge: far below an editor's step, far above rounding of deg/rad.
  EXPECT_NO_THROW(calcPopulation(*m, p, task.min_value + 1e-12, g));
  EXPECT_NO_THROW(calcPopulation(*m, p, task.max_value - 1e-12, g));
  EXPECT_THROW(calcPopulation(*m, p, task.min_value - 1e-9, g), InputError);
  EXPECT_THROW(calcPopulation(*m, p, task.max_value + 1e-9, g), InputError);
  EXPECT_NO_THROW(calcPopulation(*m, p, task.default_value, g, lo.min_value, hi.max_value));
  EXPECT_THROW(calcPopulation(*m, p, task.default_value, g, lo.min_value - 1e-9, 0.5), InputError);
  EXPECT_THROW(calcPopulation(*m, p, task.default_value, g, 0.5, hi.max_value + 1e-9), InputError);
  EXPECT_NO_THROW(calcPopulation(*m, p, task.default_value, g, lo.default_value, hi.default_value));
  EXPECT_DOUBLE_EQ(lo.default_value, 0.3);  // the CLI's default band, 30-70 %
  EXPECT_DOUBLE_EQ(hi.default_value, 0.7);
}
