// quoteExcerpt: at most 40 characters, every one of them visible, always valid UTF-8 (issue 9).

#include <gtest/gtest.h>

#include "exo/common/parse_number.hpp"

using exo::quoteExcerpt;

TEST(QuoteExcerpt, ShowsInvisibleCharactersByTheirCode) {
  EXPECT_EQ(quoteExcerpt("\xEF\xBB\xBFtime_s"), "'U+FEFFtime_s'");  // a byte-order mark
  EXPECT_EQ(quoteExcerpt("a\tb\r"), "'aU+0009bU+000D'");
  EXPECT_EQ(quoteExcerpt("1\xC2\xA0"
                         "5"),
            "'1U+00A05'");                                  // a no-break space
  EXPECT_EQ(quoteExcerpt("x\xE2\x80\x8Fy"), "'xU+200Fy'");  // a direction mark
  EXPECT_EQ(quoteExcerpt("\xFF\xC3"), "'\\xFF\\xC3'");      // not UTF-8; a cut sequence
  EXPECT_EQ(quoteExcerpt("\xC0\xAF"), "'\\xC0\\xAF'");      // overlong "/"
  EXPECT_EQ(quoteExcerpt("Gr\xC3\xBC\xC3\x9F"
                         "e 12 \xE2\x84\x83"),
            "'Gr\xC3\xBC\xC3\x9F"
            "e 12 \xE2\x84\x83'");
}

TEST(QuoteExcerpt, CutsAtFortyCharactersNotBytes) {
  std::string umlauts;
  for (int i = 0; i < 50; ++i) umlauts += "\xC3\xBC";
  std::string forty;
  for (int i = 0; i < 40; ++i) forty += "\xC3\xBC";
  EXPECT_EQ(quoteExcerpt(umlauts), "'" + forty + "...'");  // never half a character
  EXPECT_EQ(quoteExcerpt(std::string(40, 'a')), "'" + std::string(40, 'a') + "'");
  EXPECT_EQ(quoteExcerpt(std::string(41, 'a')), "'" + std::string(40, 'a') + "...'");
  EXPECT_EQ(quoteExcerpt(""), "''");
}
