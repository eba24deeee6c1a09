// The project's one number parser (parse_number.hpp).

#include <gtest/gtest.h>

#include <clocale>

#include "exo/common/check.hpp"
#include "exo/common/parse_number.hpp"

using namespace exo;

TEST(ParseNumber, AcceptsDecimalNumbersOnly) {
  EXPECT_EQ(parseNumber("12"), 12.0);
  EXPECT_EQ(parseNumber("-0.5"), -0.5);
  EXPECT_EQ(parseNumber("+3"), 3.0);
  EXPECT_EQ(parseNumber("1e-3"), 1e-3);
  EXPECT_EQ(parseNumber(".5"), 0.5);
  EXPECT_EQ(parseNumber("010"), 10.0);  // decimal, never octal
  for (const char* bad : {"", " ", " 1", "1 ", "0x10", "inf", "-inf", "nan", "1,5", "1e999", "+",
                          "-", "++1", "abc", "1.2.3", "--1", "+-1", "-nan"})
    EXPECT_FALSE(parseNumber(bad)) << "'" << bad << "'";
}

TEST(ParseNumber, IntegersAreDecimal) {
  EXPECT_EQ(parseInteger("010"), 10);  // not 8
  EXPECT_EQ(parseInteger("-7"), -7);
  EXPECT_EQ(parseInteger("+7"), 7);
  for (const char* bad : {"", "0x10", "1.0", "1e3", " 1", "99999999999999999999"})
    EXPECT_FALSE(parseInteger(bad)) << "'" << bad << "'";
}

TEST(ParseNumber, IgnoresTheLocale) {
  // A German LC_NUMERIC reads "1,5" as 1.5 in strtod; the project's parser never does.
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8")) {
    EXPECT_EQ(parseNumber("1.5"), 1.5);
    EXPECT_FALSE(parseNumber("1,5"));
    std::setlocale(LC_NUMERIC, "C");
  }
}

TEST(ParseNumber, TheErrorNamesTheFieldAndQuotesAShortExcerpt) {
  try {
    (void)parseNumberOrThrow(std::string(1000, '['), "height_m", "Stature (height_m)");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "height_m");
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
    EXPECT_NE(std::string(e.what()).find("...'"), std::string::npos);
  }
}
