// The shared CSV reader on bad input (issue 9): a byte-order mark, a file cut short, invisible
// characters in the messages. Its ordinary behaviour is tested with the bench curves
// (tests/torque/test_bench_data.cpp).

#include <gtest/gtest.h>

#include "exo/common/csv_read.hpp"

using namespace exo;

// Issue 9: a CSV saved by a spreadsheet as "CSV UTF-8" starts with a byte-order mark.
TEST(CsvReadBadInput, AcceptsAUtf8ByteOrderMark) {
  const auto r = parseCsv("\xEF\xBB\xBFtime_s,shoulder_deg\n0,10\n1,20\n", {"time_s"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.header.front(), "time_s");
  EXPECT_EQ(r.columns[0], (std::vector<double>{0, 1}));
  EXPECT_TRUE(r.warnings.empty());
}

// Issue 9: a row with fewer cells than the header is left out, with a warning naming its line.
TEST(CsvReadBadInput, ARowCutShortIsLeftOutWithAWarningNamingTheLine) {
  const auto r = parseCsv("a,b\n1,2\n3\n4,5\n", {"a", "b"});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.columns[0], (std::vector<double>{1, 4}));
  EXPECT_EQ(r.lines, (std::vector<std::size_t>{2, 4}));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "line 3: 1 field where the header has 2: the row looks cut short and is left out");
  // More cells than the header is still an error (the columns would not line up).
  EXPECT_EQ(parseCsv("a,b\n1,2,3\n", {"a"}).errors.at(0),
            "line 2: 3 fields, expected 2 as in the header");
}

// Issue 9: a file cut in the middle of its last row, with or without all of its cells.
TEST(CsvReadBadInput, AFileEndingWithoutANewlineGetsAWarningNamingTheLastLine) {
  const auto whole = parseCsv("a,b\n1,2\n3,4", {"a", "b"});
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole.columns[1], (std::vector<double>{2, 4}));  // "3,4" may be "3,45": read, said
  ASSERT_EQ(whole.warnings.size(), 1u);
  EXPECT_EQ(whole.warnings[0],
            "line 3: the file ends without a newline after this row: it may be cut short");
  const auto cut = parseCsv("a,b\n1,2\n3", {"a", "b"});
  ASSERT_TRUE(cut.ok());
  EXPECT_EQ(cut.lines, (std::vector<std::size_t>{2}));
  ASSERT_EQ(cut.warnings.size(), 1u);
  EXPECT_EQ(cut.warnings[0],
            "line 3: 1 field where the header has 2 and no newline at the end of the file: the "
            "row looks cut short and is left out");
  // A file that ends with a newline, or with a comment, gets no warning.
  EXPECT_TRUE(parseCsv("a,b\n1,2\r\n", {"a"}).warnings.empty());
  EXPECT_TRUE(parseCsv("a,b\n1,2\n# end", {"a"}).warnings.empty());
  // Rows all cut short: no data, an error (and the warnings say why).
  const auto none = parseCsv("a,b\n1\n2\n", {"a"});
  EXPECT_FALSE(none.ok());
  EXPECT_EQ(none.warnings.size(), 2u);
}

TEST(CsvReadBadInput, WarningsStopAtTwenty) {
  std::string csv = "a,b\n1,2\n";
  for (int i = 0; i < 30; ++i) csv += "7\n";
  const auto r = parseCsv(csv, {"a"});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.warnings.size(), 21u);
  EXPECT_EQ(r.warnings.back(), "... and 10 more");
}

// Issue 9: messages quote a short excerpt with invisible characters shown by their code.
TEST(CsvReadBadInput, MessagesShowInvisibleCharactersByTheirCode) {
  const auto hdr = parseCsv("\xE2\x80\x8Btime_s,shoulder_deg\n0,1\n", {"time_s"});
  ASSERT_FALSE(hdr.ok());
  EXPECT_NE(hdr.errors[0].find("(found: 'U+200Btime_s,shoulder_deg')"), std::string::npos)
      << hdr.errors[0];
  EXPECT_EQ(hdr.errors[0].find("\xE2\x80\x8B"), std::string::npos);
  const auto cell = parseCsv("a,b\n1,\x01\xFF\n", {"a"});
  ASSERT_FALSE(cell.ok());
  EXPECT_EQ(cell.errors[0], "line 2: 'U+0001\\xFF' in column 'b' is not a finite number");
  // A long header is quoted as an excerpt, not in full.
  const auto wide = parseCsv(std::string(5000, 'x') + "\n1\n", {"a"});
  ASSERT_FALSE(wide.ok());
  EXPECT_LT(wide.errors[0].size(), 200u);
}
