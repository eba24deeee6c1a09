// The printable marker sheet: a structurally valid PDF at A4 with markers of the stated size,
// and a PNG whose markers are detected back at the stated size.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <regex>

#include "cv_imaging.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/imaging/frame_measurement.hpp"
#include "exo/imaging/marker_sheet.hpp"
#include "exo/testing/scratch_dir.hpp"

using namespace exo;
using namespace exo::imaging;

TEST(MarkerSheet, PdfIsStructurallyValidA4) {
  MarkerSheetSpec spec;
  spec.marker_m = 0.05;
  const std::string pdf = formatMarkerSheetPdf(spec);
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [0 0 595.276 841.890]"), std::string::npos);  // A4 in points
  // startxref points at "xref", and every xref entry at "N 0 obj".
  const auto sx = pdf.rfind("startxref\n");
  ASSERT_NE(sx, std::string::npos);
  const std::size_t xref = std::stoul(pdf.substr(sx + 10));
  ASSERT_EQ(pdf.compare(xref, 5, "xref\n"), 0);
  const std::size_t count = std::stoul(pdf.substr(xref + 7));
  EXPECT_EQ(count, 8u);
  const std::size_t first_entry = pdf.find('\n', xref + 5) + 1 + 20;  // skip the free entry
  for (std::size_t i = 1; i < count; ++i) {
    const std::string entry = pdf.substr(first_entry + 20 * (i - 1), 20);
    ASSERT_EQ(entry.substr(10), " 00000 n \n") << i;
    const std::size_t off = std::stoul(entry.substr(0, 10));
    EXPECT_EQ(pdf.compare(off, std::to_string(i).size() + 6, std::to_string(i) + " 0 obj"), 0) << i;
  }
  // The stream length is exact.
  const std::regex len_re("/Length ([0-9]+) >>\nstream\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(pdf, m, len_re));
  const std::size_t start = static_cast<std::size_t>(m.position(0) + m.length(0));
  EXPECT_EQ(pdf.compare(start + std::stoul(m[1].str()), 9, "endstream"), 0);
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
  EXPECT_NE(pdf.find("Marker size 50 mm"), std::string::npos);
}

TEST(MarkerSheet, PdfMarkerCellsAddUpToTheStatedSize) {
  // The first row of a marker is its black border: one rectangle of the full marker width.
  MarkerSheetSpec spec;
  spec.marker_m = 0.04;
  const std::string pdf = formatMarkerSheetPdf(spec);
  const double width_pt = 0.04 / 0.0254 * 72.0;  // 113.386 pt
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.3f ", width_pt);
  EXPECT_NE(pdf.find(std::string(buf)), std::string::npos) << buf;
}

TEST(MarkerSheet, PngMarkersAreDetectedAtTheStatedSize) {
  const std::filesystem::path dir = exo::testing::scratchDir("imaging_sheet");
  const std::string path = (dir / "sheet.png").string();
  MarkerSheetSpec spec;
  spec.ids = {0, 1, 2, 7};
  spec.marker_m = 0.045;
  writeMarkerSheet(path, spec);
  const std::string bytes = readFile(path);
  EXPECT_EQ(bytes.compare(37, 4, "pHYs"), 0);  // right after IHDR: 300 dpi = 11811 px/m
  const cv::Mat img = cv::imread(path, cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(img.cols, 2480);  // A4 at 300 dpi
  ASSERT_EQ(img.rows, 3508);
  const auto quads = detectMarkerQuads(img, spec.dictionary);
  ASSERT_EQ(quads.size(), 4u);
  for (const auto& q : quads)
    EXPECT_NEAR(calcMarkerSide(q), 0.045 / 0.0254 * 300.0, 1.0) << q.id;  // 1 px = 0.08 mm
  std::filesystem::remove_all(dir);
}

TEST(MarkerSheet, BadSpecsAreInputErrors) {
  MarkerSheetSpec spec;
  spec.marker_m = 0.005;
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
  spec.marker_m = 0.05;
  spec.ids = {0, 1, 2, 3, 4};  // four of 50 mm fit
  try {
    calcMarkerSheetLayout(spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("4 do"), std::string::npos) << e.what();
  }
  spec.ids = {0, 0};
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
  spec.ids = {50};
  EXPECT_THROW(calcMarkerSheetLayout(spec), InputError);
  spec.ids = {0};
  EXPECT_THROW(writeMarkerSheet("/tmp/sheet.svg", spec), InputError);
}
