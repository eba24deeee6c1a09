#pragma once
// Internal: the few drawing operations the marker sheet needs, in page metres from the
// top-left corner, with one implementation per output format (PDF vector, PNG raster).

#include <string>

namespace exo::imaging {

class SheetCanvas {
 public:
  virtual ~SheetCanvas() = default;
  /// Filled rectangle, grey 0 = black, 1 = white.
  virtual void fillRect(double x_m, double y_m, double w_m, double h_m, double grey) = 0;
  /// Straight line of width `width_m`; dashed when `dashed`.
  virtual void line(double x0_m, double y0_m, double x1_m, double y1_m, double width_m, double grey,
                    bool dashed) = 0;
  /// Filled triangle.
  virtual void triangle(double xa, double ya, double xb, double yb, double xc, double yc,
                        double grey) = 0;
  /// Text whose baseline starts at (x, y); size in points; ASCII only.
  virtual void text(double x_m, double y_m, const std::string& s, double size_pt, bool bold) = 0;
};

}  // namespace exo::imaging
