// The marker sheet's layout and shapes (core only; the painting and the files are widgets',
// tests/widgets/test_marker_sheet_page.cpp): the markers' cells are OpenCV's markers, upright,
// at the stated size; everything sits inside the margins of the page chosen; bad specs fail.

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "cv_imaging.hpp"
#include "exo/common/check.hpp"
#include "exo/imaging/marker_sheet.hpp"
#include "exo/imaging/marker_sheet_drawing.hpp"

using namespace exo;
using namespace exo::imaging;

namespace {
// The cells alone, 20 px each, in a white quiet zone of two cells: what the detector sees of a
// perfectly printed marker.
cv::Mat renderCells(const SheetMarker& m) {
  constexpr int kPx = 20;
  cv::Mat img((m.cells + 4) * kPx, (m.cells + 4) * kPx, CV_8U, cv::Scalar(255));
  for (int r = 0; r < m.cells; ++r)
    for (int c = 0; c < m.cells; ++c)
      if (m.isBlack(r, c)) img(cv::Rect((c + 2) * kPx, (r + 2) * kPx, kPx, kPx)).setTo(0);
  return img;
}
}  // namespace

TEST(MarkerSheet, CellsAreTheDictionarysMarkersUpright) {
  MarkerSheetSpec spec;
  spec.dictionary = "DICT_5X5_100";
  spec.ids = {0, 1, 2, 42};
  spec.marker_m = 0.03;
  const MarkerSheetDrawing d = calcMarkerSheetDrawing(spec);
  ASSERT_EQ(d.markers.size(), 4u);
  for (std::size_t i = 0; i < d.markers.size(); ++i) {
    const SheetMarker& m = d.markers[i];
    EXPECT_EQ(m.id, spec.ids[i]);
    EXPECT_EQ(m.side_m, 0.03);  // the stated size, not a rounded one
    ASSERT_EQ(m.cells, 7);      // 5 bits + the black border
    ASSERT_EQ(m.black.size(), 49u);
    for (int k = 0; k < m.cells; ++k)  // the border is black all round
      EXPECT_TRUE(m.isBlack(0, k) && m.isBlack(6, k) && m.isBlack(k, 0) && m.isBlack(k, 6));
    // OpenCV's detector reads the cells back as this id, its first corner top-left: the arrow
    // beside the marker (its printed y axis) is the axis measure uses (D-IMAGING-1).
    const auto quads = detectMarkerQuads(renderCells(m), spec.dictionary);
    ASSERT_EQ(quads.size(), 1u) << m.id;
    EXPECT_EQ(quads[0].id, m.id);
    EXPECT_LT(quads[0].corners[0].x, quads[0].corners[1].x);  // top-left, then top-right
    EXPECT_LT(quads[0].corners[0].y, quads[0].corners[3].y);  // ... and bottom-left below
  }
}

TEST(MarkerSheet, EverythingInsideTheMarginsOfThePageChosen) {
  for (PageSize page : {PageSize::A4, PageSize::Letter}) {
    MarkerSheetSpec spec;
    spec.page = page;
    spec.ids = {0, 1, 2, 3, 4, 5};  // six of 30 mm fit either page (nine A4)
    spec.marker_m = 0.03;
    const MarkerSheetDrawing d = calcMarkerSheetDrawing(spec);
    EXPECT_EQ(d.page_width_m, pageDimensions(page).width_m);
    EXPECT_EQ(d.page_height_m, pageDimensions(page).height_m);
    const double lo = d.margin_m, right = d.page_width_m - lo, bottom = d.page_height_m - lo;
    const auto inside = [&](double x, double y) {
      return x >= lo - 1e-12 && x <= right + 1e-12 && y >= lo - 1e-12 && y <= bottom + 1e-12;
    };
    for (const auto& m : d.markers) EXPECT_TRUE(inside(m.x_m + m.side_m, m.y_m + m.side_m));
    for (const auto& l : d.lines)
      EXPECT_TRUE(inside(l.x0_m, l.y0_m) && inside(l.x1_m, l.y1_m)) << toLabel(page);
    for (const auto& t : d.texts) EXPECT_TRUE(inside(t.x_m, t.baseline_m)) << t.text;
  }
}

TEST(MarkerSheet, TextStatesTheSizeTheIdsAndTheScaleBar) {
  MarkerSheetSpec spec;
  spec.ids = {0, 1, 2, 7};
  spec.marker_m = 0.045;
  const MarkerSheetDrawing d = calcMarkerSheetDrawing(spec);
  std::string all;
  for (const auto& t : d.texts) all += t.text + "\n";
  for (const char* s : {"DICT_4X4_50", "Marker size 45 mm", "id 0 - trunk", "id 1 - upper arm",
                        "id 2 - forearm", "id 7\n", "arrow toward the elbow", "100 mm: measure"})
    EXPECT_NE(all.find(s), std::string::npos) << s;
  EXPECT_EQ(d.title, "Exo Studio ArUco markers, DICT_4X4_50, 45 mm");
  // The scale bar is 100 mm long: its longest line.
  double longest = 0.0;
  for (const auto& l : d.lines)
    longest = std::max(longest, std::hypot(l.x1_m - l.x0_m, l.y1_m - l.y0_m));
  EXPECT_DOUBLE_EQ(longest, 0.100);
}

TEST(MarkerSheet, BadSpecsAreInputErrors) {
  MarkerSheetSpec spec;
  spec.marker_m = 0.005;
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
  spec.marker_m = 0.05;
  spec.ids = {0, 1, 2, 3, 4};  // four of 50 mm fit A4
  try {
    calcMarkerSheetLayout(spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not fit one A4 page: 4 do"), std::string::npos)
        << e.what();
  }
  spec.page = PageSize::Letter;
  spec.ids = {0, 1, 2, 3, 4, 5, 6};  // of 30 mm: nine fit A4, six Letter (one row fewer)
  spec.marker_m = 0.03;
  try {
    calcMarkerSheetDrawing(spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not fit one Letter page: 6 do"), std::string::npos)
        << e.what();
  }
  spec.ids = {0, 0};
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
  spec.ids = {50};
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
}
