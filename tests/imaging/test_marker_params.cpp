// The marker-size metadata is the sheet's own range: the layout's size check uses its ends, just
// outside them is the size error, and its default is the sheet's default.

#include <gtest/gtest.h>

#include <string>

#include "exo/common/check.hpp"
#include "exo/imaging/marker_params.hpp"
#include "exo/imaging/marker_sheet.hpp"

using namespace exo;
using namespace exo::imaging;

TEST(MarkerParams, SizeRangeIsTheSheetsRange) {
  const ParamMeta& m = markerSizeParam();
  EXPECT_EQ(m.key, "marker_m");
  EXPECT_EQ(m.unit.symbol, "mm");
  EXPECT_DOUBLE_EQ(m.default_value, MarkerSheetSpec{}.marker_m);
  auto fieldOf = [](const MarkerSheetSpec& spec) {
    try {
      calcMarkerSheetLayout(spec);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("ok");
  };
  MarkerSheetSpec spec;
  spec.ids = {0};
  spec.marker_m = m.min_value;
  EXPECT_EQ(fieldOf(spec), "ok");
  EXPECT_NO_THROW(checkParam(m, m.min_value));
  // The largest size passes the size check; for 4x4 markers (one 1/6 cut margin each side) it
  // then fails the page fit (field "ids"): across the page m (1 + 2/6) + 8 mm gap <= 180 mm
  // + 8 mm, i.e. up to 135 mm.
  spec.marker_m = m.max_value;
  EXPECT_EQ(fieldOf(spec), "ids");
  EXPECT_NO_THROW(checkParam(m, m.max_value));
  spec.marker_m = 0.134;
  EXPECT_EQ(fieldOf(spec), "ok");
  spec.marker_m = 0.136;
  EXPECT_EQ(fieldOf(spec), "ids");
  // 0.1 mm outside either end: the size error, from both.
  for (double bad : {m.min_value - 1e-4, m.max_value + 1e-4}) {
    spec.marker_m = bad;
    EXPECT_EQ(fieldOf(spec), "size_mm") << bad;
    EXPECT_THROW(checkParam(m, bad), InputError) << bad;
  }
}
