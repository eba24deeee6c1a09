// The printable marker sheet (D-IMAGING-4).
//
// Layout on A4 (210 x 297 mm), 15 mm margins: a header (dictionary, marker size, how to stick
// the markers), then the markers in rows, each with an arrow on its left that points the way
// the marker's printed y axis goes on the body (distally, D-IMAGING-1), its id and segment
// under it and a dashed cut line one cell outside the black square (the white margin the
// detector needs), then a 100 mm scale bar to check that the print was not scaled.
// The same drawing goes to a PDF (vector) or to a 300 dpi PNG.

#include "exo/imaging/marker_sheet.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "cv_imaging.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/imaging/marker_params.hpp"
#include "pdf_canvas.hpp"

namespace exo::imaging {
namespace {

constexpr double kMargin = 0.015, kHeader = 0.040, kFooter = 0.025;
constexpr double kArrowSpace = 0.009;  // left of each marker
constexpr double kLabelSpace = 0.012;  // under each marker
constexpr double kGap = 0.008;
constexpr double kPngDpi = 300.0;

// White margin kept around the black square (cut line): at least one cell, the detector's
// quiet zone, and room for the arrow.
double cutMargin(double marker_m, int cells) {
  return std::max(marker_m / cells, kArrowSpace);
}

std::string roleText(int id, const MarkerSetup& setup) {
  static const char* toward[] = {"toward the hips", "toward the elbow", "toward the wrist"};
  for (int i = 0; i < kMarkedSegmentCount; ++i)
    if (setup.ids[static_cast<std::size_t>(i)] == id) return std::string("arrow ") + toward[i];
  return "arrow toward the distal end";
}

void drawSheet(SheetCanvas& c, const MarkerSheetSpec& spec, const MarkerSheetLayout& layout) {
  const double s = layout.marker_m;
  const DictionaryInfo& dict = findMarkerDictionary(spec.dictionary);
  c.text(kMargin, kMargin + 0.005, "Exo Studio ArUco markers - " + dict.name, 14, true);
  c.text(kMargin, kMargin + 0.012,
         "Marker size " + formatNumber(s * 1000.0, 4) +
             " mm (edge of the black square). Print at 100 % / actual size, no fit to page.",
         10, false);
  c.text(kMargin, kMargin + 0.018,
         "Stick each marker flat on the side of its segment that faces the camera, arrow along "
         "the segment",
         9, false);
  c.text(kMargin, kMargin + 0.0225,
         "pointing away from the shoulder (trunk: toward the hips). Cut on the dashed line: keep "
         "the white margin.",
         9, false);
  for (const auto& m : layout.markers) {
    const cv::Mat cells = getMarkerCells(spec.dictionary, m.id);
    const int n = cells.rows;
    const double cell = s / n;
    for (int r = 0; r < n; ++r) {  // black runs of each row as one rectangle
      int col = 0;
      while (col < n) {
        if (cells.at<uchar>(r, col) >= 128) {
          ++col;
          continue;
        }
        int end = col;
        while (end < n && cells.at<uchar>(r, end) < 128) ++end;
        c.fillRect(m.x_m + col * cell, m.y_m + r * cell, (end - col) * cell, cell, 0.0);
        col = end;
      }
    }
    const double mc = cutMargin(s, n);
    const double x0 = m.x_m - mc, y0 = m.y_m - mc, x1 = m.x_m + s + mc, y1 = m.y_m + s + mc;
    c.line(x0, y0, x1, y0, 0.0002, 0.6, true);
    c.line(x1, y0, x1, y1, 0.0002, 0.6, true);
    c.line(x1, y1, x0, y1, 0.0002, 0.6, true);
    c.line(x0, y1, x0, y0, 0.0002, 0.6, true);
    const double ax = m.x_m - 0.5 * mc;  // arrow along the printed y axis, inside the margin
    c.line(ax, m.y_m + 0.1 * s, ax, m.y_m + 0.9 * s - 0.004, 0.0006, 0.0, false);
    c.triangle(ax - 0.0018, m.y_m + 0.9 * s - 0.004, ax + 0.0018, m.y_m + 0.9 * s - 0.004, ax,
               m.y_m + 0.9 * s, 0.0);
    c.text(m.x_m, m.y_m + s + mc + 0.004, m.label, 8, true);
    c.text(m.x_m, m.y_m + s + mc + 0.008, roleText(m.id, spec.setup), 7, false);
  }
  const double by = layout.page_height_m - kMargin - 0.006;  // 100 mm scale bar
  c.line(kMargin, by, kMargin + 0.100, by, 0.0004, 0.0, false);
  for (int i = 0; i <= 10; ++i) {
    const double tx = kMargin + 0.010 * i;
    c.line(tx, by, tx, by - (i % 5 == 0 ? 0.004 : 0.002), 0.0003, 0.0, false);
  }
  c.text(kMargin + 0.104, by, "100 mm: measure this bar to check the print scale", 8, false);
}

// Raster canvas: page metres -> pixels at kPngDpi.
class RasterCanvas final : public SheetCanvas {
 public:
  RasterCanvas(double w_m, double h_m) : img_(px(h_m), px(w_m), CV_8U, cv::Scalar(255)) {}
  static int px(double m) { return static_cast<int>(std::lround(m / 0.0254 * kPngDpi)); }
  static double fpx(double m) { return m / 0.0254 * kPngDpi; }
  void fillRect(double x, double y, double w, double h, double grey) override {
    const int x0 = px(x), y0 = px(y), x1 = px(x + w), y1 = px(y + h);  // edges rounded once
    img_(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(grey * 255.0);
  }
  void line(double x0, double y0, double x1, double y1, double w, double grey,
            bool dashed) override {
    const int t = std::max(1, px(w));
    const double len = std::hypot(fpx(x1) - fpx(x0), fpx(y1) - fpx(y0));
    const int pieces = dashed ? std::max(1, static_cast<int>(len / 25.0)) : 1;
    for (int i = 0; i < pieces; i += dashed ? 2 : 1) {
      const double a = static_cast<double>(i) / pieces, b = static_cast<double>(i + 1) / pieces;
      cv::line(img_, {px(x0 + a * (x1 - x0)), px(y0 + a * (y1 - y0))},
               {px(x0 + b * (x1 - x0)), px(y0 + b * (y1 - y0))}, grey * 255.0, t, cv::LINE_AA);
    }
  }
  void triangle(double xa, double ya, double xb, double yb, double xc, double yc,
                double grey) override {
    const std::vector<cv::Point> p = {{px(xa), px(ya)}, {px(xb), px(yb)}, {px(xc), px(yc)}};
    cv::fillConvexPoly(img_, p, grey * 255.0, cv::LINE_AA);
  }
  void text(double x, double y, const std::string& s, double size_pt, bool bold) override {
    const double cap_px = 0.7 * size_pt / 72.0 * kPngDpi;  // cap height of the font size
    const double scale = cap_px / 22.0;                    // Hershey simplex: 22 px at scale 1
    cv::putText(img_, s, {px(x), px(y)}, cv::FONT_HERSHEY_SIMPLEX, scale, 0.0,
                std::max(1, static_cast<int>(std::lround(scale * (bold ? 2.5 : 1.5)))),
                cv::LINE_AA);
  }
  const cv::Mat& image() const { return img_; }

 private:
  cv::Mat img_;
};

std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0xFFFFFFFFu) {
  for (std::size_t i = 0; i < n; ++i) {  // PNG's CRC-32 (ISO 3309), bitwise
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}

void putU32(std::string& s, std::uint32_t v) {
  for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>((v >> sh) & 0xFFu);
}

// PNG bytes with a pHYs chunk (pixels per metre) after IHDR, so a viewer prints at 300 dpi.
std::string encodePngWithDpi(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("PNG encoding of the sheet failed");
  const std::size_t ihdr_end = 8 + 4 + 4 + 13 + 4;  // signature + IHDR chunk
  std::string chunk;
  putU32(chunk, 9);
  std::string body = "pHYs";
  const auto ppm = static_cast<std::uint32_t>(std::lround(kPngDpi / 0.0254));
  putU32(body, ppm);
  putU32(body, ppm);
  body += '\x01';  // unit: metre
  chunk += body;
  putU32(chunk,
         crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()) ^ 0xFFFFFFFFu);
  std::string out(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(ihdr_end));
  out += chunk;
  out.append(buf.begin() + static_cast<std::ptrdiff_t>(ihdr_end), buf.end());
  return out;
}

}  // namespace

MarkerSheetLayout calcMarkerSheetLayout(const MarkerSheetSpec& spec) {
  const DictionaryInfo& dict = findMarkerDictionary(spec.dictionary);
  const ParamMeta& size = markerSizeParam();  // one source of truth for the range
  requireInRange("Marker size", "size_mm", spec.marker_m * 1000.0,
                 size.unit.toDisplay(size.min_value), size.unit.toDisplay(size.max_value), "mm");
  if (spec.ids.empty()) throw InputError("ids", "Marker ids (ids) are empty: give at least one id");
  for (std::size_t i = 0; i < spec.ids.size(); ++i) {
    requireInRange("Marker id", "ids", spec.ids[i], 0, dict.size - 1, "");
    if (std::find(spec.ids.begin(), spec.ids.begin() + static_cast<std::ptrdiff_t>(i),
                  spec.ids[i]) != spec.ids.begin() + static_cast<std::ptrdiff_t>(i))
      throw InputError("ids",
                       "Marker ids (ids): id " + std::to_string(spec.ids[i]) + " is listed twice");
  }
  MarkerSheetLayout L;
  L.marker_m = spec.marker_m;
  const double mc = cutMargin(spec.marker_m, dict.bits + 2);
  const double cell_w = spec.marker_m + 2 * mc + kGap;
  const double cell_h = spec.marker_m + 2 * mc + kLabelSpace + kGap;
  const double usable_w = L.page_width_m - 2 * kMargin,
               usable_h = L.page_height_m - 2 * kMargin - kHeader - kFooter;
  const int cols = static_cast<int>(std::floor((usable_w + kGap) / cell_w));
  const int rows = static_cast<int>(std::floor((usable_h + kGap) / cell_h));
  const auto fit = static_cast<std::size_t>(std::max(0, cols) * std::max(0, rows));
  if (spec.ids.size() > fit)
    throw InputError("ids", std::to_string(spec.ids.size()) + " markers of " +
                                formatNumber(spec.marker_m * 1000.0) +
                                " mm do not fit one A4 page: " + std::to_string(fit) +
                                " do; give fewer ids or a smaller --size-mm");
  for (std::size_t i = 0; i < spec.ids.size(); ++i) {
    const auto col = static_cast<double>(static_cast<int>(i) % cols);
    const auto row = static_cast<double>(static_cast<int>(i) / cols);
    MarkerPlacement p;
    p.id = spec.ids[i];
    p.x_m = kMargin + col * cell_w + mc;
    p.y_m = kMargin + kHeader + row * cell_h + mc;
    p.label = "id " + std::to_string(p.id);
    for (int k = 0; k < kMarkedSegmentCount; ++k)
      if (spec.setup.ids[static_cast<std::size_t>(k)] == p.id)
        p.label += " - " + toLabel(static_cast<MarkedSegment>(k));
    L.markers.push_back(p);
  }
  return L;
}

std::string formatMarkerSheetPdf(const MarkerSheetSpec& spec) {
  const MarkerSheetLayout layout = calcMarkerSheetLayout(spec);
  PdfCanvas pdf(layout.page_width_m, layout.page_height_m);
  drawSheet(pdf, spec, layout);
  return pdf.finish("Exo Studio ArUco markers, " + formatNumber(spec.marker_m * 1000.0) + " mm");
}

void writeMarkerSheet(const std::string& path, const MarkerSheetSpec& spec) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".pdf") {
    writeFileAtomic(path, formatMarkerSheetPdf(spec));
  } else if (ext == ".png") {
    const MarkerSheetLayout layout = calcMarkerSheetLayout(spec);
    RasterCanvas canvas(layout.page_width_m, layout.page_height_m);
    drawSheet(canvas, spec, layout);
    writeFileAtomic(path, encodePngWithDpi(canvas.image()));
  } else {
    throw InputError("output", "Output file (output) \"" + path +
                                   "\" is not accepted: expected a name ending in .pdf or .png");
  }
}

}  // namespace exo::imaging
