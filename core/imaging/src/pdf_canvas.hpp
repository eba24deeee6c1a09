#pragma once
// Internal: a minimal one-page PDF 1.4 writer (vector drawing, base-14 Helvetica fonts, no
// compression), enough for the marker sheet. The page size is exact: 1 pt = 0.0254/72 m.

#include <string>

#include "sheet_canvas.hpp"

namespace exo::imaging {

class PdfCanvas final : public SheetCanvas {
 public:
  PdfCanvas(double width_m, double height_m) : width_m_(width_m), height_m_(height_m) {}
  void fillRect(double x_m, double y_m, double w_m, double h_m, double grey) override;
  void line(double x0_m, double y0_m, double x1_m, double y1_m, double width_m, double grey,
            bool dashed) override;
  void triangle(double xa, double ya, double xb, double yb, double xc, double yc,
                double grey) override;
  void text(double x_m, double y_m, const std::string& s, double size_pt, bool bold) override;
  /// The complete document: header, objects, cross-reference table, trailer.
  std::string finish(const std::string& title) const;

 private:
  std::string x(double m) const;  // page metres -> PDF x (pt)
  std::string y(double m) const;  // page metres from the top -> PDF y (pt, from the bottom)
  double width_m_, height_m_;
  std::string content_;
};

}  // namespace exo::imaging
