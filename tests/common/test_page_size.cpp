// Paper sizes: the exact ISO and US sizes, and "--page" values refused with what is accepted.

#include <gtest/gtest.h>

#include <string>

#include "exo/common/check.hpp"
#include "exo/common/page_size.hpp"

using namespace exo;

TEST(PageSize, ExactSizesInPoints) {
  // PDF points (1/72 in), as pdfinfo prints them: A4 595.276 x 841.89, Letter 612 x 792.
  const auto pt = [](double m) { return m / 0.0254 * 72.0; };
  EXPECT_NEAR(pt(pageDimensions(PageSize::A4).width_m), 595.2756, 1e-4);
  EXPECT_NEAR(pt(pageDimensions(PageSize::A4).height_m), 841.8898, 1e-4);
  EXPECT_NEAR(pt(pageDimensions(PageSize::Letter).width_m), 612.0, 1e-9);
  EXPECT_NEAR(pt(pageDimensions(PageSize::Letter).height_m), 792.0, 1e-9);
}

TEST(PageSize, ParsedFromTheCommandLineSpelling) {
  EXPECT_EQ(parsePageSize("a4"), PageSize::A4);
  EXPECT_EQ(parsePageSize("Letter"), PageSize::Letter);
  for (PageSize s : {PageSize::A4, PageSize::Letter}) EXPECT_EQ(parsePageSize(toString(s)), s);
  EXPECT_EQ(toLabel(PageSize::Letter), "Letter");
  try {
    parsePageSize("a5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "page");
    EXPECT_NE(std::string(e.what()).find("\"a5\" is not accepted: expected \"a4\" or \"letter\""),
              std::string::npos)
        << e.what();
  }
}
