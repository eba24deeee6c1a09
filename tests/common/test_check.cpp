#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/param.hpp"
#include "exo/common/units.hpp"

using namespace exo;

TEST(Check, AcceptsValuesInsideTheRangeIncludingEnds) {
  EXPECT_NO_THROW(requireInRange("Stature", "height_m", 1.2, 1.2, 2.3, "m"));
  EXPECT_NO_THROW(requireInRange("Stature", "height_m", 2.3, 1.2, 2.3, "m"));
}

TEST(Check, MessageNamesFieldValueAndRange) {
  try {
    requireInRange("Stature", "height_m", 3.0, 1.2, 2.3, "m");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "height_m");
    EXPECT_STREQ(e.what(),
                 "Stature (height_m) = 3 m is not accepted: expected a value from 1.2 to 2.3 m");
  }
}

TEST(Check, NanAndInfinityAreRejectedAndSpelledOut) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    try {
      requireInRange("Stature", "height_m", bad, 1.2, 2.3, "m");
      FAIL() << "no throw for " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a finite value"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(formatNumber(bad)), std::string::npos) << e.what();
    }
  }
}

TEST(Check, RequirePositiveRejectsZeroAndNegative) {
  EXPECT_THROW(requirePositive("Step", "step", 0.0, "deg"), InputError);
  EXPECT_THROW(requirePositive("Step", "step", -1.0, "deg"), InputError);
  EXPECT_NO_THROW(requirePositive("Step", "step", 1e-9, "deg"));
}

TEST(Param, CheckParamReportsInDisplayUnits) {
  ParamMeta m{"elbow_flexion",
              "Elbow flexion",
              "phi",
              units::degree(),
              0.0,
              0.0,
              degToRad(150.0),
              degToRad(5.0),
              0,
              ""};
  try {
    checkParam(m, degToRad(170.0));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "Elbow flexion (elbow_flexion) = 170 deg is not accepted: expected a value from 0 "
                 "to 150 deg");
  }
}

TEST(Format, FixedNeverPrintsNegativeZero) {
  EXPECT_EQ(formatFixed(-0.0001, 2), "0.00");
  EXPECT_EQ(formatFixed(-0.01, 2), "-0.01");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.3");
}
