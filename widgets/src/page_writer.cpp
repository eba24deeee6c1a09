#include "exo/widgets/page_writer.hpp"

#include <QBuffer>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <cctype>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"

namespace exo::widgets {
namespace {
constexpr double kMmPerInch = 25.4;

// Scales the painter from device pixels at `dpi` to millimetres.
void toMillimetres(QPainter& p, double dpi) {
  const double s = dpi / kMmPerInch;
  p.scale(s, s);
}
}  // namespace

QSizeF pageSizeMm(PageSize size) {
  return size == PageSize::A4 ? QSizeF(210.0, 297.0) : QSizeF(215.9, 279.4);
}

void setPageFont(QPainter& painter, double points, bool bold) {
  // A font's point size is turned into device pixels at the device's logical dpi, and the
  // painter then scales pixels to millimetres: undo the second step.
  QFont font = painter.font();
  font.setPointSizeF(points * kMmPerInch / painter.device()->logicalDpiY());
  font.setBold(bold);
  painter.setFont(font);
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
               int png_dpi) {
  const std::string format = pageFormatOf(path);
  if (format.empty())
    throw InputError("path", "'" + path + "': the file name must end in .pdf, .svg or .png");
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (format == "pdf") {
    QPdfWriter pdf(&buffer);
    pdf.setPageSize(QPageSize(page_mm, QPageSize::Millimeter));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(1200);
    pdf.setCreator("Exo Studio");
    QPainter p(&pdf);
    toMillimetres(p, pdf.resolution());
    draw(p);
  } else if (format == "svg") {
    // 90 user units per inch is what QSvgGenerator assumes for its physical size.
    const double dpi = 90.0;
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setResolution(static_cast<int>(dpi));
    const QSize px(static_cast<int>(page_mm.width() * dpi / kMmPerInch + 0.5),
                   static_cast<int>(page_mm.height() * dpi / kMmPerInch + 0.5));
    svg.setSize(px);
    svg.setViewBox(QRect(QPoint(0, 0), px));
    svg.setTitle("Exo Studio");
    QPainter p(&svg);
    toMillimetres(p, dpi);
    draw(p);
  } else {
    const QSize px(static_cast<int>(page_mm.width() * png_dpi / kMmPerInch + 0.5),
                   static_cast<int>(page_mm.height() * png_dpi / kMmPerInch + 0.5));
    QImage image(px, QImage::Format_RGB32);
    image.setDotsPerMeterX(static_cast<int>(png_dpi / kMmPerInch * 1000.0 + 0.5));
    image.setDotsPerMeterY(image.dotsPerMeterX());
    image.fill(Qt::white);
    {
      QPainter p(&image);
      p.setRenderHint(QPainter::Antialiasing);
      toMillimetres(p, png_dpi);
      draw(p);
    }
    image.save(&buffer, "PNG");
  }
  buffer.close();
  writeFileAtomic(path,
                  std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

}  // namespace exo::widgets
