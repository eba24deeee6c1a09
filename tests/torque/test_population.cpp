// Population view: each cell's fraction equals the mechanism's torque over that wearer's load.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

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
  g.load.task_angle_rad = task;
  const PopulationResult r = calcPopulation(*m, p, g, 0.3, 0.7);
  ASSERT_EQ(r.cells.size(), 2u * 6u * 4u);
  EXPECT_DOUBLE_EQ(r.assist_Nm, m->calcCurve(p, {task}).torque_Nm[0]);
  std::size_t inside = 0;
  for (const auto& c : r.cells) {
    const Wearer w = makeWearer({c.height_m, c.mass_kg, c.sex, SegmentTableId::Winter2009});
    const double load = calcLoadTorque(w, g.load, task);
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
  g.load.task_angle_rad = degToRad(200.0);
  EXPECT_THROW(calcPopulation(*m, m->defaults(), g), InputError);
  g.load.task_angle_rad = degToRad(110.0);
  EXPECT_THROW(calcPopulation(*m, m->defaults(), g, 0.7, 0.3), InputError);
  g.height_min_m = 1.0;  // below the wearer model's 1.20 m
  EXPECT_THROW(calcPopulation(*m, m->defaults(), g), InputError);
}

TEST(Population, MetadataRangesAreWhatTheCalculationAccepts) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  PopulationGrid g;
  g.height_count = g.mass_count = 1;
  const auto& metas = populationParams();
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_EQ(findParam(metas, "task_rad"), nullptr);  // the task is the project's (D-ONE-10)
  const ParamMeta& task = loadCaseParams()[load_case_param::kTaskAngle];
  const ParamMeta& lo = *findParam(metas, "band_lo");
  const ParamMeta& hi = *findParam(metas, "band_hi");
  const auto at = [&](double task_rad) {
    PopulationGrid t = g;
    t.load.task_angle_rad = task_rad;
    return t;
  };
  // 1e-9 inside or outside an edge: far below an editor's step, far above rounding of deg/rad.
  EXPECT_NO_THROW(calcPopulation(*m, p, at(task.min_value + 1e-12)));
  EXPECT_NO_THROW(calcPopulation(*m, p, at(task.max_value - 1e-12)));
  EXPECT_THROW(calcPopulation(*m, p, at(task.min_value - 1e-9)), InputError);
  EXPECT_THROW(calcPopulation(*m, p, at(task.max_value + 1e-9)), InputError);
  // The stated ends themselves, as a person types them (deg -> rad).
  EXPECT_NO_THROW(calcPopulation(*m, p, at(task.unit.fromDisplay(displayMin(task)))));
  EXPECT_NO_THROW(calcPopulation(*m, p, at(task.unit.fromDisplay(displayMax(task)))));
  EXPECT_NO_THROW(calcPopulation(*m, p, g, lo.min_value, hi.max_value));
  EXPECT_THROW(calcPopulation(*m, p, g, lo.min_value - 1e-9, 0.5), InputError);
  EXPECT_THROW(calcPopulation(*m, p, g, 0.5, hi.max_value + 1e-9), InputError);
  EXPECT_NO_THROW(calcPopulation(*m, p, g, lo.default_value, hi.default_value));
  EXPECT_DOUBLE_EQ(lo.default_value, 0.3);  // the CLI's default band, 30-70 %
  EXPECT_DOUBLE_EQ(hi.default_value, 0.7);
}

TEST(PopulationGridSteps, DefaultStepsAreTheDefaultGrid) {
  const auto& gp = populationGridParams();
  ASSERT_EQ(gp.size(), 2u);
  const PopulationGrid g = makePopulationGrid(gp[0].default_value, gp[1].default_value);
  const PopulationGrid d;
  EXPECT_EQ(g.height_count, d.height_count);  // 11 statures, 16 masses
  EXPECT_EQ(g.mass_count, d.mass_count);
  EXPECT_DOUBLE_EQ(g.height_max_m, d.height_max_m);
  EXPECT_DOUBLE_EQ(g.mass_max_kg, d.mass_max_kg);
}

TEST(PopulationGridSteps, FineAndUnevenStepsStayInsideTheSpan) {
  // 1 mm and 0.1 kg, the finest steps: 501 statures, 751 masses, the span's edges included.
  const PopulationGrid fine = makePopulationGrid(0.001, 0.1);
  EXPECT_EQ(fine.height_count, 501);
  EXPECT_EQ(fine.mass_count, 751);
  EXPECT_LE(fine.height_max_m, 2.0);
  EXPECT_NEAR(fine.height_max_m, 2.0, 1e-12);
  EXPECT_LE(fine.mass_max_kg, 120.0);
  EXPECT_NEAR(fine.mass_max_kg, 120.0, 1e-9);
  // 0.07 m does not divide 0.50 m: 1.50, 1.57, ..., 1.99 (8 statures); 40 kg: 45 and 85 kg.
  const PopulationGrid uneven = makePopulationGrid(0.07, 40.0);
  EXPECT_EQ(uneven.height_count, 8);
  EXPECT_NEAR(uneven.height_max_m, 1.99, 1e-12);
  EXPECT_EQ(uneven.mass_count, 2);
  EXPECT_DOUBLE_EQ(uneven.mass_max_kg, 85.0);
  // The largest steps are the span itself: its two edges.
  const PopulationGrid edges = makePopulationGrid(0.5, 75.0);
  EXPECT_EQ(edges.height_count, 2);
  const auto m = makeMechanism("spring_cam");
  const PopulationResult r = calcPopulation(*m, m->defaults(), uneven);
  ASSERT_EQ(r.cells.size(), 2u * 8u * 2u);
  EXPECT_NEAR(r.cells[2].height_m, 1.57, 1e-12);  // the second stature row
  EXPECT_DOUBLE_EQ(r.cells[1].mass_kg, 85.0);
  EXPECT_EQ(edges.mass_count, 2);
}

TEST(PopulationGridSteps, StepsOutsideTheirRangeNameTheField) {
  try {
    makePopulationGrid(0.0005, 5.0);
    FAIL() << "a 0.5 mm step was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Stature step"), std::string::npos) << e.what();
  }
  try {
    makePopulationGrid(0.05, 0.0);
    FAIL() << "a 0 kg step was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Mass step"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makePopulationGrid(std::nan(""), 5.0), InputError);
}

TEST(PopulationProgress, ReportsEveryRowAndStopsWhenCancelled) {
  const auto m = makeMechanism("spring_cam");
  const PopulationGrid g = makePopulationGrid(0.01, 1.0);  // 51 x 76 x 2
  std::atomic<double> fraction{0.0};
  std::atomic<bool> cancel{false};
  const PopulationResult r =
      calcPopulation(*m, m->defaults(), g, 0.3, 0.7, Progress(&fraction, &cancel));
  EXPECT_EQ(r.cells.size(), 2u * 51u * 76u);
  EXPECT_DOUBLE_EQ(fraction.load(), 1.0);
  // The same result as without a Progress: reporting changes nothing.
  const PopulationResult plain = calcPopulation(*m, m->defaults(), g);
  EXPECT_EQ(plain.inside_count, r.inside_count);
  EXPECT_DOUBLE_EQ(plain.cells.back().fraction, r.cells.back().fraction);
  cancel = true;
  fraction = 0.0;
  EXPECT_THROW(calcPopulation(*m, m->defaults(), g, 0.3, 0.7, Progress(&fraction, &cancel)),
               Cancelled);
  EXPECT_DOUBLE_EQ(fraction.load(), 1.0 / (2.0 * 51.0));  // stopped after the first row
}
