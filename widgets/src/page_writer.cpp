// One page through QPainter to PDF, SVG or PNG (D-SHEET-QT-1, D-SHEET-QT-3). The painter is
// scaled from the device's units to millimetres once, here, so every drawing is in paper
// millimetres whatever it is written to.

#include "exo/widgets/page_writer.hpp"

#include <QBuffer>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"

namespace exo::widgets {
namespace {
constexpr double kMmPerInch = 25.4;
constexpr int kPdfDpi = 1200;  // the PDF's device units; coordinates are written as decimals
constexpr int kSvgDpi = 254;   // 10 user units per mm: any page size to 0.1 mm is whole units

// Scales the painter from device pixels at `dpi` to millimetres.
void toMillimetres(QPainter& p, double dpi) {
  const double s = dpi / kMmPerInch;
  p.scale(s, s);
}

QByteArray pdfBox(double w_pt, double h_pt) {
  return "/MediaBox [0 0 " + QByteArray::number(w_pt, 'f', 6) + " " +
         QByteArray::number(h_pt, 'f', 6) + "]";
}

// Qt 6.4 writes the media box in whole points (QPageLayout::fullRectPoints() is a QRect):
// A4 comes out as 595 x 842 pt instead of 595.276 x 841.89. The drawing's scale is exact
// either way; the box is put right in place, with numbers of the same length so that every
// byte offset of the cross-reference table stays valid. Left alone when Qt wrote something
// else (a later Qt that writes the exact box).
void setExactMediaBox(QByteArray& pdf, QSizeF page_mm) {
  const double w_pt = page_mm.width() / kMmPerInch * 72.0;
  const double h_pt = page_mm.height() / kMmPerInch * 72.0;
  const QByteArray rounded = pdfBox(std::round(w_pt), std::round(h_pt));
  const QByteArray exact = pdfBox(w_pt, h_pt);
  const auto at = pdf.indexOf(rounded);
  if (at < 0 || exact.size() != rounded.size() || pdf.indexOf(rounded, at + 1) >= 0) return;
  pdf.replace(at, rounded.size(), exact);
}

QSize pixels(QSizeF page_mm, double dpi) {
  return {static_cast<int>(std::lround(page_mm.width() * dpi / kMmPerInch)),
          static_cast<int>(std::lround(page_mm.height() * dpi / kMmPerInch))};
}

void drawPdf(QBuffer& buffer, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
             const QString& title) {
  QPdfWriter pdf(&buffer);
  pdf.setPageSize(QPageSize(page_mm, QPageSize::Millimeter));
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  pdf.setResolution(kPdfDpi);
  pdf.setCreator("Exo Studio");
  pdf.setTitle(title);
  QPainter p(&pdf);
  toMillimetres(p, kPdfDpi);
  draw(p);
}

void drawSvg(QBuffer& buffer, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
             const QString& title) {
  // The physical size QSvgGenerator writes is size / resolution: exact at 254 dpi.
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setResolution(kSvgDpi);
  const QSize px = pixels(page_mm, kSvgDpi);
  svg.setSize(px);
  svg.setViewBox(QRect(QPoint(0, 0), px));
  svg.setTitle(title);
  svg.setDescription("Exo Studio");
  QPainter p(&svg);
  toMillimetres(p, kSvgDpi);
  draw(p);
}

void drawPng(QBuffer& buffer, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
             int png_dpi, const QString& title) {
  QImage image(pixels(page_mm, png_dpi), QImage::Format_RGB32);
  image.setDotsPerMeterX(static_cast<int>(std::lround(png_dpi / kMmPerInch * 1000.0)));
  image.setDotsPerMeterY(image.dotsPerMeterX());
  image.setText("Title", title);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    toMillimetres(p, png_dpi);
    draw(p);
  }
  image.save(&buffer, "PNG");
}
}  // namespace

QSizeF pageSizeMm(PageSize size) {
  const PageDimensions d = pageDimensions(size);
  return {d.width_m * 1000.0, d.height_m * 1000.0};
}

std::string pageFormatOf(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == "pdf" || ext == "svg" || ext == "png" ? ext : "";
}

void writePage(const std::string& path, QSizeF page_mm, const std::function<void(QPainter&)>& draw,
               int png_dpi, const std::string& title) {
  const std::string format = pageFormatOf(path);
  if (format.empty())
    throw InputError("path", "Output file (path) \"" + path +
                                 "\" is not accepted: expected a name ending in .pdf, .svg or "
                                 ".png");
  const QString qtitle = QString::fromStdString(title);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (format == "pdf") {
    drawPdf(buffer, page_mm, draw, qtitle);
  } else if (format == "svg") {
    drawSvg(buffer, page_mm, draw, qtitle);
  } else {
    drawPng(buffer, page_mm, draw, png_dpi, qtitle);
  }
  buffer.close();
  if (format == "pdf") setExactMediaBox(bytes, page_mm);
  writeFileAtomic(path,
                  std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace exo::widgets
