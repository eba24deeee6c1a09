// The one strict version parser (version.hpp, docs/decisions.md D-BAD-DEV-1): the device
// checker's --firmware, the file's firmware range and studio_version all go through it. #9

#include <gtest/gtest.h>

#include "exo/common/check.hpp"
#include "exo/config/codec.hpp"
#include "exo/config/schema.hpp"
#include "exo/config/validate.hpp"
#include "exo/config/version.hpp"
#include "fixtures.hpp"

using namespace exo::config;
using namespace exo::project;

namespace {
std::string problemOf(const std::string& text) {
  try {
    parseVersionOrThrow(text, "--firmware");
  } catch (const exo::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Version, ParsesMajorMinorPatchAndOrdersNumerically) {
  ASSERT_TRUE(parseVersion("1.10.0"));
  EXPECT_EQ(*parseVersion("1.10.0"), (Version{1, 10, 0}));
  EXPECT_LT(*parseVersion("1.9.0"), *parseVersion("1.10.0"));
  EXPECT_EQ(*parseVersion("2.0.0"), *parseVersion("2.0.0"));
  EXPECT_GT(*parseVersion("2.0.1"), *parseVersion("2.0.0"));
  EXPECT_EQ(*parseVersion("0.0.0"), (Version{0, 0, 0}));
  EXPECT_EQ(*parseVersion("9999.9999.9999"), (Version{9999, 9999, 9999}));
  EXPECT_EQ(toString(Version{1, 999, 999}), "1.999.999");
}

TEST(Version, RefusesEveryLooseFormWithTheReason) {  // #9
  const std::pair<const char*, const char*> cases[] = {
      {"1", "it has 1 part, not 3"},
      {"1.0", "it has 2 parts, not 3"},
      {"1.0.0.0", "it has 4 parts, not 3"},
      {" 1.0.0", "decimal digits"},
      {"1.0.0 ", "decimal digits"},
      {"1.0.0junk", "decimal digits"},
      {"abc", "decimal digits"},
      {"1..0", "decimal digits"},
      {"", "it is empty"},
      {"01.0.0", "leading zero"},
      {"1.00.0", "leading zero"},
      {"10000.0.0", "more than 4 digits"},
      {"1.0.0-rc1", "pre-release and build tags"},
      {"1.0.0+build5", "pre-release and build tags"},
      {"-1.0.0", "decimal digits"},
  };
  for (const auto& [text, why] : cases) {
    EXPECT_FALSE(parseVersion(text)) << text;
    const std::string msg = problemOf(text);
    EXPECT_NE(msg.find(why), std::string::npos) << text << ": " << msg;
    EXPECT_NE(msg.find("expected a version major.minor.patch"), std::string::npos) << msg;
  }
  EXPECT_NE(problemOf("1.0.0-rc1").find("--firmware = '1.0.0-rc1'"), std::string::npos);
}

TEST(Version, TheFilesVersionFieldsUseTheSameParser) {  // #9
  for (const char* field : {"firmware_min_version", "firmware_max_version"}) {
    for (const char* bad : {"1.0.0-rc1", "01.0.0", "1.0"}) {
      nlohmann::json b = toBody(fixture::sampleSemiActive());
      b["device"][field] = bad;
      const auto problems = validateBodyStructure(b);
      ASSERT_EQ(problems.size(), 1u) << field << " " << bad;
      EXPECT_NE(problems[0].find(std::string("device.") + field), std::string::npos);
      EXPECT_NE(problems[0].find("expected a version major.minor.patch"), std::string::npos)
          << problems[0];
    }
  }
  // validateConfig (run by the export before anything is written) refuses them too.
  DeviceConfig c = fixture::sampleSemiActive();
  c.device.firmware_max_version = "2.0.0-rc1";
  const auto reasons = validateConfig(c);
  ASSERT_EQ(reasons.size(), 1u);
  EXPECT_NE(reasons[0].find("device.firmware_max_version = '2.0.0-rc1' is not accepted"),
            std::string::npos)
      << reasons[0];
  c.device.firmware_min_version = "1.10.0";
  c.device.firmware_max_version = "1.9.0";
  const auto order = validateConfig(c);
  ASSERT_EQ(order.size(), 1u);
  EXPECT_NE(order[0].find("is newer than"), std::string::npos);
}
