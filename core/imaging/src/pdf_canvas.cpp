// A minimal PDF writer. The structure follows ISO 32000-1 section 7: a header, numbered
// indirect objects (catalog, page tree, one page, its content stream, two standard fonts, an
// information dictionary), a cross-reference table whose entries are exactly 20 bytes and
// give each object's byte offset, and a trailer pointing at the catalog. Coordinates are
// points (1/72 in) from the bottom-left corner; numbers are written with '.' whatever the
// locale (exo::formatFixed).

#include "pdf_canvas.hpp"

#include <cstdio>
#include <vector>

#include "exo/common/format.hpp"

namespace exo::imaging {
namespace {
constexpr double kPtPerM = 72.0 / 0.0254;
std::string num(double v) {
  return formatFixed(v, 3);
}
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '(' || c == ')' || c == '\\') out += '\\';
    out += (c >= 32 && c < 127) ? c : '?';
  }
  return out;
}
}  // namespace

std::string PdfCanvas::x(double m) const {
  return num(m * kPtPerM);
}
std::string PdfCanvas::y(double m) const {
  return num((height_m_ - m) * kPtPerM);
}

void PdfCanvas::fillRect(double x_m, double y_m, double w_m, double h_m, double grey) {
  content_ += num(grey) + " g " + x(x_m) + " " + y(y_m + h_m) + " " + num(w_m * kPtPerM) + " " +
              num(h_m * kPtPerM) + " re f\n";
}

void PdfCanvas::line(double x0_m, double y0_m, double x1_m, double y1_m, double width_m,
                     double grey, bool dashed) {
  content_ += num(grey) + " G " + num(width_m * kPtPerM) + " w " +
              (dashed ? "[3 3] 0 d " : "[] 0 d ") + x(x0_m) + " " + y(y0_m) + " m " + x(x1_m) +
              " " + y(y1_m) + " l S\n";
}

void PdfCanvas::triangle(double xa, double ya, double xb, double yb, double xc, double yc,
                         double grey) {
  content_ += num(grey) + " g " + x(xa) + " " + y(ya) + " m " + x(xb) + " " + y(yb) + " l " +
              x(xc) + " " + y(yc) + " l h f\n";
}

void PdfCanvas::text(double x_m, double y_m, const std::string& s, double size_pt, bool bold) {
  content_ += "0 g BT /" + std::string(bold ? "F2 " : "F1 ") + num(size_pt) + " Tf " + x(x_m) +
              " " + y(y_m) + " Td (" + escape(s) + ") Tj ET\n";
}

std::string PdfCanvas::finish(const std::string& title) const {
  const std::string w = num(width_m_ * kPtPerM), h = num(height_m_ * kPtPerM);
  const std::vector<std::string> objects = {
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + w + " " + h +
          "] /Resources << /Font << /F1 5 0 R /F2 6 0 R >> >> /Contents 4 0 R >>",
      "<< /Length " + std::to_string(content_.size()) + " >>\nstream\n" + content_ + "endstream",
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>",
      "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica-Bold /Encoding /WinAnsiEncoding >>",
      "<< /Title (" + escape(title) + ") /Producer (Exo Studio) >>"};
  std::string doc = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";  // binary comment: marks the file as binary
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(doc.size());
    doc += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = doc.size();
  doc += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t off : offsets) {
    char entry[32];
    std::snprintf(entry, sizeof entry, "%010zu 00000 n \n", off);
    doc += entry;
  }
  doc += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
         " /Root 1 0 R /Info 7 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return doc;
}

}  // namespace exo::imaging
