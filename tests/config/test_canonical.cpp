// Canonical JSON (D-CONFIG-2): one text per value, idempotent, no ambiguity left to the writer.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exo/config/canonical_json.hpp"

using exo::config::canonicalCompact;
using exo::config::canonicalNumber;
using exo::config::canonicalPretty;
using nlohmann::json;

TEST(Canonical, KeysAreSortedAndCompactHasNoWhitespace) {
  const json j = json::parse(R"({"b": 1, "a": {"z": [1, 2], "c": "x y"}})");
  EXPECT_EQ(canonicalCompact(j), R"({"a":{"c":"x y","z":[1,2]},"b":1})");
}

TEST(Canonical, PrettyFormIsOneMemberPerLineWithTwoSpaces) {
  const json j = json::parse(R"({"b": [], "a": {"k": 1.5}, "c": {}})");
  EXPECT_EQ(canonicalPretty(j),
            "{\n  \"a\": {\n    \"k\": 1.5\n  },\n  \"b\": [],\n  \"c\": {}\n}\n");
}

TEST(Canonical, NumbersHaveNineSignificantDigitsAndNoNegativeZero) {
  EXPECT_EQ(canonicalNumber(0.1), "0.1");
  EXPECT_EQ(canonicalNumber(2.0), "2");
  EXPECT_EQ(canonicalNumber(-0.0), "0");
  EXPECT_EQ(canonicalNumber(1.0 / 3.0), "0.333333333");
  EXPECT_EQ(canonicalNumber(1e-5), "1e-05");
  EXPECT_EQ(canonicalNumber(2.9670597283903604), "2.96705973");
  EXPECT_THROW(canonicalNumber(std::nan("")), std::invalid_argument);
  EXPECT_THROW(canonicalNumber(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Canonical, ReparsingTheTextGivesTheSameTextForRandomValues) {
  // Fixed-seed LCG over many magnitudes: format(parse(format(x))) == format(x) must hold, or a
  // file written by the studio would not read back as canonical on the device.
  std::uint64_t state = 12345;
  for (int i = 0; i < 20000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double mant = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    const double x = mant * std::pow(10.0, static_cast<int>((state >> 3) % 24) - 12);
    const json j = {{"x", x}};
    const std::string once = canonicalCompact(j);
    EXPECT_EQ(canonicalCompact(json::parse(once)), once) << once;
  }
}

TEST(Canonical, IntegersStayIntegersAndStringsAreEscaped) {
  const json j = {{"n", -14100233}, {"s", "a\"b\n\u00e9"}};
  EXPECT_EQ(canonicalCompact(j), "{\"n\":-14100233,\"s\":\"a\\\"b\\n\u00e9\"}");
}

TEST(Canonical, DeepNestingIsRefusedNotARecursionCrash) {
  json j = 1;
  for (int i = 0; i < 100; ++i) j = json::array({j});
  EXPECT_THROW(canonicalCompact(j), std::invalid_argument);
}
