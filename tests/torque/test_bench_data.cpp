// Measured curves: the CSV reader's line-numbered errors, and comparison and fit against a model.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/csv_read.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/bench_data.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/spring_cam.hpp"

using namespace exo;
using namespace exo::torque;

TEST(CsvRead, ParsesRequiredColumnsSkippingCommentsAndBlankLines) {
  const auto r = parseCsv("# bench run 3\ntorque_Nm, angle_deg,extra\r\n1.5,10,7\n\n2.5,20,8\n",
                          {"angle_deg", "torque_Nm"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.columns[0], (std::vector<double>{10, 20}));
  EXPECT_EQ(r.columns[1], (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(r.lines, (std::vector<std::size_t>{3, 5}));
}

TEST(CsvRead, ReportsEveryBadRowWithItsLineNumber) {
  const auto r = parseCsv("angle_deg,torque_Nm\n1,2\nx,3\n4\n5,inf\n", {"angle_deg", "torque_Nm"});
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0], "line 3: 'x' in column 'angle_deg' is not a finite number");
  EXPECT_EQ(r.errors[1], "line 5: 'inf' in column 'torque_Nm' is not a finite number");
  // A row cut short is a warning (left out), not an error (issue 9, D-BAD-CSV-2).
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("line 4: 1 field where the header has 2", 0), 0u);
  EXPECT_NE(parseCsv("a,b\n1,2\n", {"angle_deg"}).errors.at(0).find("missing column 'angle_deg'"),
            std::string::npos);
  EXPECT_NE(parseCsv("", {"a"}).errors.at(0).find("empty"), std::string::npos);
  EXPECT_NE(parseCsv("a\n", {"a"}).errors.at(0).find("no data rows"), std::string::npos);
  EXPECT_FALSE(readCsvFile("/no/such/file.csv", {"a"}).ok());
}

// Fixed-seed garbage never crashes the parser.
TEST(CsvRead, SurvivesGarbage) {
  unsigned state = 12345u;
  for (int t = 0; t < 200; ++t) {
    std::string s;
    for (int i = 0; i < 200; ++i) {
      state = state * 1103515245u + 12345u;
      s += "0123456789,.-e\n# xyz"[(state >> 16) % 20];
    }
    (void)parseCsv(s, {"a", "b"});
  }
  SUCCEED();
}

TEST(BenchData, MeasuredCurveErrorsNameTheLines) {
  try {
    parseMeasuredCurve("angle_deg,torque_Nm\n10,1\n200,2\nabc,1\n", "bench.csv");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bench.csv"), std::string::npos);
    EXPECT_NE(m.find("line 4: 'abc'"), std::string::npos) << m;
  }
  EXPECT_THROW(parseMeasuredCurve("angle_deg,torque_Nm\n10,1\n200,2\n", "b"), InputError);
}

// Issue 9: a bench file cut in its last row is read with a warning naming the file and the line;
// a byte-order mark is accepted.
TEST(BenchData, ACutFileIsReadWithAWarningNamingTheLine) {
  const MeasuredCurve m = parseMeasuredCurve(
      "\xEF\xBB\xBF"
      "angle_deg,torque_Nm\n10,1\n20,2\n30",
      "bench.csv");
  EXPECT_EQ(m.theta_rad.size(), 2u);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0].rfind("bench.csv: line 4: 1 field where the header has 2", 0), 0u)
      << m.warnings[0];
  EXPECT_TRUE(parseMeasuredCurve("angle_deg,torque_Nm\n10,1\n", "b").warnings.empty());
}

// A measurement equal to the model plus 0.2 N m: RMS and max are 0.2, the error at the PATA is
// -0.2, and fitting k brings the RMS to the best constant-offset compromise.
TEST(BenchData, ComparisonAndFitAgainstAShiftedModelCurve) {
  const auto m = makeMechanism("spring_cam");
  const ParamValues p = m->defaults();
  MeasuredCurve meas;
  for (double d = 0.0; d <= 180.0; d += 1.0) meas.theta_rad.push_back(degToRad(d));
  meas.torque_Nm = m->calcCurve(p, meas.theta_rad).torque_Nm;
  for (double& t : meas.torque_Nm) t += 0.2;
  const MeasuredComparison c = compareToMeasured(*m, p, meas);
  EXPECT_EQ(c.points, 181u);
  EXPECT_NEAR(c.rms_Nm, 0.2, 1e-12);
  EXPECT_NEAR(c.max_abs_Nm, 0.2, 1e-12);
  ASSERT_TRUE(c.error_at_pata_Nm.has_value());
  // Linear interpolation of the measured curve between 1 deg samples around the peak sits
  // below the true peak by at most |tau''| h^2 / 8 = 15 N m/rad^2 * (0.01745 rad)^2 / 8 ~ 6e-4 N m.
  EXPECT_NEAR(*c.error_at_pata_Nm, -0.2, 1e-3);
  const FitResult f = fitToMeasured(*m, p, {"k"}, meas);
  EXPECT_LT(f.rms_Nm, c.rms_Nm);
  EXPECT_GT(f.params[kSpringK], p[kSpringK]);
}
