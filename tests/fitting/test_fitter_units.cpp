// The fitter's units: exact conversions (the inch and the pound are defined exactly), rounding
// that never shows 12 inches.

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/fitting/fitter_units.hpp"

using namespace exo::fitting;

TEST(FitterUnits, StatureInCentimetresOrFeetAndInches) {
  EXPECT_EQ(formatStature(1.75, UnitSystem::Metric), "175.0 cm");
  EXPECT_EQ(formatStature(1.75, UnitSystem::Imperial), "5 ft 8.9 in");  // 68.898 in
  EXPECT_EQ(formatStature(6 * 12 * kMetresPerInch, UnitSystem::Imperial), "6 ft 0.0 in");
  // 71.97 in rounds to 72.0: six feet, not 5 ft 12.0 in.
  EXPECT_EQ(formatStature(71.97 * kMetresPerInch, UnitSystem::Imperial), "6 ft 0.0 in");
}

TEST(FitterUnits, MassInKilogramsOrPounds) {
  EXPECT_EQ(formatMass(70.0, UnitSystem::Metric), "70.0 kg");
  EXPECT_EQ(formatMass(70.0, UnitSystem::Imperial), "154.3 lb");  // 154.324
  EXPECT_EQ(formatMass(100.0 * kKilogramsPerPound, UnitSystem::Imperial), "100.0 lb");
}

TEST(FitterUnits, NamesRoundTripAndOthersAreRefused) {
  for (UnitSystem u : {UnitSystem::Metric, UnitSystem::Imperial})
    EXPECT_EQ(parseUnitSystem(toString(u)), u);
  EXPECT_THROW(parseUnitSystem("cm"), exo::InputError);
}
