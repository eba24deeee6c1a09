// The one JSON text reader of core/: depth limit before parsing, messages for people.

#include <gtest/gtest.h>

#include <string>

#include "exo/common/check.hpp"
#include "exo/common/json_text.hpp"

namespace exo {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseJsonText(text, "f.json", "file", "preset");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int depth, const std::string& inner = "1") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

TEST(JsonText, DeepNestingIsRefusedBeforeParsingWithAShortMessage) {
  // 100 000 levels crashed the preset reader (the message dumped the value recursively).
  const std::string e = errorOf("{\"version\": " + nested(100000) + "}");
  EXPECT_NE(e.find("nested deeper than 64 levels at line 1"), std::string::npos) << e;
  EXPECT_LT(e.size(), 200u);
  EXPECT_EQ(findJsonNestingExcess(nested(64)), 0u);  // the limit itself is accepted
  EXPECT_EQ(findJsonNestingExcess("\n\n" + nested(65)), 3u);
  EXPECT_NO_THROW(parseJsonText(nested(64), "f", "file", "preset"));
}

TEST(JsonText, BracketsInsideStringsDoNotCount) {
  EXPECT_EQ(findJsonNestingExcess("[\"" + std::string(100, '[') + "\"]"), 0u);
  // An escaped quote does not end the string; an escaped backslash does not escape the quote.
  EXPECT_EQ(findJsonNestingExcess("[\"\\\"" + std::string(100, '{') + "\"]"), 0u);
  EXPECT_EQ(findJsonNestingExcess("[\"\\\\\", " + nested(70) + "]"), 1u);
}

TEST(JsonText, SyntaxErrorsAreSaidForPeopleWithTheDetailsAfter) {
  const std::string cut = errorOf("{\n  \"a\": 1,\n  \"b\": [1, 2");
  EXPECT_EQ(cut.substr(0, cut.find('\n')),
            "f.json: the file is cut off at line 3 (it ends before the JSON text is complete)");
  EXPECT_NE(cut.find("\nDetails: [json.exception.parse_error.101]"), std::string::npos) << cut;
  const std::string bad = errorOf("{\n  \"a\": 1\n  \"b\": 2}");
  EXPECT_EQ(bad.substr(0, bad.find('\n')),
            "f.json: the file is not valid JSON at line 3, column 5; this is not a preset file");
  EXPECT_EQ(errorOf(" \n "), "f.json: the file is empty (a preset is a JSON object)");
}

TEST(JsonText, TheDetailsQuoteOnlyAnExcerptOfTheToken) {
  // The parser's text quotes the token it stopped at: a 100 000-character string cut off.
  const std::string e = errorOf("{\"a\": \"" + std::string(100000, 'x'));
  EXPECT_NE(e.find("cut off at line 1"), std::string::npos);
  EXPECT_LT(e.size(), 400u);
}

TEST(JsonText, ABinaryFileIsNotJsonAndSaysSo) {
  std::string binary = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 256; ++i) binary += static_cast<char>(i);
  const std::string e = errorOf(binary);
  EXPECT_EQ(e.rfind("f.json: the file is not valid JSON at line 1", 0), 0u) << e;
  EXPECT_LT(e.size(), 400u);
}

TEST(JsonText, ANumberTooLargeNamesItsKeyAndLine) {
  // 1e400 was "[json.exception.out_of_range.406] number overflow" with no key or line.
  const std::string e = errorOf("{\n  \"height_m\": 1e400\n}");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "f.json: \"height_m\" is '1e400', too large (numbers must be finite) at line 2");
}

TEST(JsonText, ValuesAreDescribedShortly) {
  EXPECT_EQ(describeJsonValue(nlohmann::json(std::string(5000, 'x'))),
            "the text '" + std::string(40, 'x') + "...'");
  EXPECT_EQ(describeJsonValue(nlohmann::json::parse(nested(60))), "an array");
  EXPECT_EQ(describeJsonValue(nlohmann::json(4294967297LL)), "the number 4294967297");
  EXPECT_EQ(describeJsonValue(nlohmann::json(nullptr)), "null");
}

}  // namespace
}  // namespace exo
