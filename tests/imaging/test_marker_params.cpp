// The marker-size metadata is the sheet's own range: its ends are accepted by the layout, just
// outside them is an InputError, and its default is the sheet's default.

#include <gtest/gtest.h>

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
  MarkerSheetSpec spec;
  spec.ids = {0};  // one marker, so that even the largest fits the page
  for (double ok : {m.min_value, m.max_value, m.default_value}) {
    spec.marker_m = ok;
    EXPECT_NO_THROW(calcMarkerSheetLayout(spec)) << ok;
    EXPECT_NO_THROW(checkParam(m, ok)) << ok;
  }
  // 0.1 mm outside either end: rejected by both.
  for (double bad : {m.min_value - 1e-4, m.max_value + 1e-4}) {
    spec.marker_m = bad;
    EXPECT_THROW(calcMarkerSheetLayout(spec), InputError) << bad;
    EXPECT_THROW(checkParam(m, bad), InputError) << bad;
  }
}
