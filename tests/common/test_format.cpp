// Number formatting is the same under every locale (docs/decisions.md D7): the studio runs with
// LC_NUMERIC from the environment (Qt sets it), and a comma must never reach a file.

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "exo/common/format.hpp"
#include "exo/testing/scratch_dir.hpp"

using exo::formatFixed;
using exo::formatNumber;

TEST(Format, SignificantDigitsAndFixedDecimals) {
  EXPECT_EQ(formatNumber(10.302), "10.302");
  EXPECT_EQ(formatNumber(1.0 / 3.0, 4), "0.3333");
  EXPECT_EQ(formatNumber(123456789.0, 4), "1.235e+08");
  EXPECT_EQ(formatNumber(0.5), "0.5");
  EXPECT_EQ(formatNumber(-2.0), "-2");
  EXPECT_EQ(formatFixed(5.149, 2), "5.15");
  EXPECT_EQ(formatFixed(-0.001, 2), "0.00");  // no "-0.00"
  EXPECT_EQ(formatFixed(-1.25, 1), "-1.2");   // round half to even on the binary value
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatFixed(-std::numeric_limits<double>::infinity(), 1), "-inf");
  EXPECT_EQ(formatFixed(1e300, 2).size(), 304u);  // 301 digits, the point, 2 decimals
}

namespace {
// A comma-decimal locale compiled into a scratch directory (localedef from Debian's libc-bin and
// locales), so the test needs no locale installed system-wide. Empty when it cannot be made.
std::string makeGermanLocale() {
  const std::string dir = exo::testing::scratchDir("locale");
  const std::string cmd = "localedef -i de_DE -f UTF-8 " + dir + "/de_DE.UTF-8 >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  ::setenv("LOCPATH", dir.c_str(), 1);
  return "de_DE.UTF-8";
}
}  // namespace

TEST(Format, IgnoresACommaDecimalLocale) {
  const std::string name = makeGermanLocale();
  ASSERT_FALSE(name.empty()) << "localedef could not build de_DE (Debian package locales)";
  ASSERT_NE(std::setlocale(LC_NUMERIC, name.c_str()), nullptr);
  char probe[16];
  std::snprintf(probe, sizeof probe, "%.1f", 1.5);
  EXPECT_STREQ(probe, "1,5");  // the locale is really in force: snprintf writes a comma
  EXPECT_EQ(formatNumber(1.5), "1.5");
  EXPECT_EQ(formatFixed(6.254, 3), "6.254");
  EXPECT_EQ(formatNumber(2.5e-7, 3), "2.5e-07");
  std::setlocale(LC_NUMERIC, "C");
  ::unsetenv("LOCPATH");
}
