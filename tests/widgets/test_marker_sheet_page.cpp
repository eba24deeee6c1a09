// The marker sheet painted by widgets (issue 10, D-SHEET-QT-1..3): the PNG's markers are
// pixel-exact against their cells; the PDF is one page of the paper chosen, holds the sheet's
// text, and rendered by poppler at 300 dpi has markers of the stated size that the ArUco
// detector reads back with the right ids. The poppler checks skip only when its tools are
// missing (tools/bootstrap.sh installs poppler-utils).

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <set>

#include "exo/common/check.hpp"
#include "exo/imaging/marker_sheet_drawing.hpp"
#include "exo/testing/scratch_dir.hpp"
#include "exo/widgets/marker_sheet_page.hpp"
#include "exo/widgets/page_text.hpp"
#include "exo/widgets/page_writer.hpp"
#include "qt_test_main.hpp"
#include "sheet_detect.hpp"

using namespace exo;
using namespace exo::imaging;

namespace {

constexpr double kDpi = 300.0;
constexpr double kPxPerM = kDpi / 0.0254;
// A marker's side on the 300 dpi raster may be off by one pixel (0.085 mm) from the stated
// size: its two edges each land on a pixel boundary or within one.
constexpr double kSideTolPx = 1.0;

MarkerSheetSpec sheetSpec(PageSize page) {
  MarkerSheetSpec spec;
  spec.page = page;
  spec.ids = {0, 1, 2, 7};
  spec.marker_m = 0.045;  // 531.5 px at 300 dpi: cell edges fall between pixels
  return spec;
}

QString popplerTool(const char* name) {
  return QStandardPaths::findExecutable(QString::fromLatin1(name));
}

// Runs `program` and returns what it printed on stdout; fails the test on a non-zero exit.
QString run(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
    qWarning("%s failed: %s", qPrintable(program), p.readAllStandardError().constData());
    return {};
  }
  return QString::fromUtf8(p.readAllStandardOutput());
}

double darkness(QRgb px) {
  return (255.0 - qGray(px)) / 255.0;
}

// How much black a row (or column) of `img` crosses between two pixel positions (px): the
// length of black along it, to a fraction of a pixel on an antialiased rendering.
double blackAlongRow(const QImage& img, int y, int x_from, int x_to) {
  double sum = 0.0;
  for (int x = x_from; x <= x_to; ++x) sum += darkness(img.pixel(x, y));
  return sum;
}
double blackAlongColumn(const QImage& img, int x, int y_from, int y_to) {
  double sum = 0.0;
  for (int y = y_from; y <= y_to; ++y) sum += darkness(img.pixel(x, y));
  return sum;
}

// Each marker's black square measured across its top border row and down its left border
// column (both all black), 3 mm of white either side included: the stated side, within 1 px.
void checkMarkerSides(const QImage& img, const MarkerSheetDrawing& d) {
  const double side_px = d.markers.front().side_m * kPxPerM;
  const int pad = static_cast<int>(0.003 * kPxPerM);
  double lo = 1e9, hi = 0.0;
  for (const auto& m : d.markers) {
    const double x0 = m.x_m * kPxPerM, y0 = m.y_m * kPxPerM, cell = side_px / m.cells;
    const int mid_row = static_cast<int>(y0 + 0.5 * cell),
              mid_col = static_cast<int>(x0 + 0.5 * cell);
    const double across = blackAlongRow(img, mid_row, static_cast<int>(x0) - pad,
                                        static_cast<int>(x0 + side_px) + pad);
    const double down = blackAlongColumn(img, mid_col, static_cast<int>(y0) - pad,
                                         static_cast<int>(y0 + side_px) + pad);
    QVERIFY2(
        std::abs(across - side_px) <= kSideTolPx,
        qPrintable(QString("id %1: %2 px across, expected %3").arg(m.id).arg(across).arg(side_px)));
    QVERIFY2(
        std::abs(down - side_px) <= kSideTolPx,
        qPrintable(QString("id %1: %2 px down, expected %3").arg(m.id).arg(down).arg(side_px)));
    lo = std::min({lo, across, down});
    hi = std::max({hi, across, down});
  }
  qInfo("marker sides %.2f to %.2f px for the stated %.2f px", lo, hi, side_px);
}

// The 100 mm scale bar, measured along its lower half (below the ticks).
void checkScaleBar(const QImage& img, const MarkerSheetDrawing& d) {
  const SheetLine* bar = nullptr;
  for (const auto& l : d.lines)
    if (!bar || l.x1_m - l.x0_m > bar->x1_m - bar->x0_m) bar = &l;
  const int y = static_cast<int>((bar->y0_m + 0.25 * bar->width_m) * kPxPerM);
  const double got = blackAlongRow(img, y, static_cast<int>(bar->x0_m * kPxPerM) - 20,
                                   static_cast<int>(bar->x1_m * kPxPerM) + 20);
  qInfo("scale bar %.2f px for 100 mm = %.2f px", got, 0.100 * kPxPerM);
  QVERIFY2(std::abs(got - 0.100 * kPxPerM) <= kSideTolPx,
           qPrintable(QString("scale bar %1 px, expected %2").arg(got).arg(0.100 * kPxPerM)));
}

// The detector finds every marker of the sheet, with its id, at the stated side. Its sub-pixel
// corners sit up to about 1 px inside the edge (589.5 px for a 590.6 px marker), so it gets
// 1.5 px; the size itself is pinned by checkMarkerSides.
void checkDetected(const std::string& png, const MarkerSheetSpec& spec) {
  constexpr double kDetectorTolPx = 1.5;
  const auto found = exo::testing::findSheetMarkers(png, spec.dictionary);
  std::set<int> ids;
  double lo = 1e9, hi = 0.0;
  for (const auto& f : found) {
    ids.insert(f.id);
    lo = std::min(lo, f.side_px);
    hi = std::max(hi, f.side_px);
    QVERIFY2(std::abs(f.side_px - spec.marker_m * kPxPerM) <= kDetectorTolPx,
             qPrintable(QString("id %1 detected with side %2 px").arg(f.id).arg(f.side_px)));
  }
  qInfo("%d markers detected, sides %.2f to %.2f px", static_cast<int>(found.size()), lo, hi);
  QCOMPARE(found.size(), spec.ids.size());
  QCOMPARE(ids, std::set<int>(spec.ids.begin(), spec.ids.end()));
}

// The text in the PDF is the size the drawing asks for: a word's box (pdftotext -bbox, in pt)
// is the font's ascent plus descent, one multiple of the size for every size of one font (1.164
// for DejaVu Sans), and a word is as wide as pageTextWidthMm says. Qt's rounding of the font
// to whole millimetres made 10 and 9 pt text the same height.
void checkTextSizes(const QString& bbox) {
  const QRegularExpression word(
      "<word xMin=\"([0-9.]+)\" yMin=\"([0-9.]+)\" xMax=\"([0-9.]+)\" "
      "yMax=\"([0-9.]+)\">([^<]*)</word>");
  struct Probe {
    const char* word;
    double size_pt;
    bool bold;
  };
  double first_ratio = 0.0;
  for (const Probe& p :
       {Probe{"Exo", 14, true}, Probe{"Marker", 10, false}, Probe{"Stick", 9, false},
        Probe{"trunk", 8, true}, Probe{"hips", 7, false}}) {
    QRegularExpressionMatch m;
    for (auto it = word.globalMatch(bbox); it.hasNext();) {
      m = it.next();
      if (m.captured(5) == p.word) break;
    }
    QVERIFY2(m.hasMatch() && m.captured(5) == p.word, p.word);
    const double height_pt = m.captured(4).toDouble() - m.captured(2).toDouble();
    const double width_mm = (m.captured(3).toDouble() - m.captured(1).toDouble()) / 72.0 * 25.4;
    const double ratio = height_pt / p.size_pt;
    if (first_ratio == 0.0) first_ratio = ratio;
    QVERIFY2(ratio > 1.0 && ratio < 1.3 && std::abs(ratio / first_ratio - 1.0) < 0.01,
             qPrintable(
                 QString("'%1' of %2 pt is %3 pt high").arg(p.word).arg(p.size_pt).arg(height_pt)));
    const double expected_mm = widgets::pageTextWidthMm(p.word, p.size_pt, p.bold);
    QVERIFY2(
        std::abs(width_mm - expected_mm) < 0.01 * expected_mm,
        qPrintable(
            QString("'%1' %2 mm wide, expected %3").arg(p.word).arg(width_mm).arg(expected_mm)));
  }
}

}  // namespace

class TestMarkerSheetPage : public QObject {
  Q_OBJECT

 private slots:
  void pngMarkersArePixelExactAgainstTheirCells() {
    const MarkerSheetSpec spec = sheetSpec(PageSize::A4);
    const std::string png = exo::testing::scratchDir("sheet_png") + "/sheet.png";
    widgets::writeMarkerSheet(png, spec);
    QImage img(QString::fromStdString(png));
    QCOMPARE(img.size(), QSize(2480, 3508));  // A4 at 300 dpi
    QCOMPARE(img.dotsPerMeterX(), 11811);     // so a viewer prints it at size
    const MarkerSheetDrawing d = calcMarkerSheetDrawing(spec);
    for (const auto& m : d.markers) {
      // Every pixel of the square and of a 3 px ring round it is pure black or pure white,
      // and the colour of the cell its centre falls in (pixels within half a pixel of a cell
      // edge may go either way).
      const double x0 = m.x_m * kPxPerM, y0 = m.y_m * kPxPerM, cell = m.side_m * kPxPerM / m.cells;
      int wrong = 0, grey = 0, checked = 0;
      for (int y = static_cast<int>(y0) - 3; y <= static_cast<int>(y0 + m.side_m * kPxPerM) + 3;
           ++y)
        for (int x = static_cast<int>(x0) - 3; x <= static_cast<int>(x0 + m.side_m * kPxPerM) + 3;
             ++x) {
          const int g = qGray(img.pixel(x, y));
          if (g != 0 && g != 255) ++grey;
          const double u = (x + 0.5 - x0) / cell, v = (y + 0.5 - y0) / cell;
          const auto nearEdge = [cell](double t) {
            return std::abs(t - std::round(t)) * cell <= 0.5 + 1e-6;
          };
          if (nearEdge(u) || nearEdge(v)) continue;
          const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
          const bool inside = c >= 0 && c < m.cells && r >= 0 && r < m.cells;
          const bool black = inside && m.isBlack(r, c);
          ++checked;
          if ((g == 0) != black) ++wrong;
        }
      QVERIFY(checked > 250000);
      QVERIFY2(grey == 0, qPrintable(QString("id %1: %2 grey pixels").arg(m.id).arg(grey)));
      QVERIFY2(wrong == 0, qPrintable(QString("id %1: %2 wrong pixels").arg(m.id).arg(wrong)));
    }
    checkMarkerSides(img, d);
    checkScaleBar(img, d);
    checkDetected(png, spec);
  }

  void everyTextLineEndsInsideTheMargin() {
    for (PageSize page : {PageSize::A4, PageSize::Letter}) {
      const MarkerSheetDrawing d = calcMarkerSheetDrawing(sheetSpec(page));
      for (const auto& t : d.texts) {
        const double end_m =
            t.x_m +
            widgets::pageTextWidthMm(QString::fromStdString(t.text), t.size_pt, t.bold) / 1000.0;
        QVERIFY2(end_m <= d.page_width_m - d.margin_m,
                 qPrintable(QString("'%1' ends at %2 mm").arg(t.text.c_str()).arg(end_m * 1000)));
      }
    }
  }

  void pageTextIsTheSizeAskedFor() {
    // Qt rounds a font to whole units of the painter's: in millimetres 7 pt came out 5.7 pt.
    // Text of 7 and of 14 pt runs in the ratio 2 (design widths, no hinting).
    const QString s = "Marker size 50 mm";
    const double ratio = widgets::pageTextWidthMm(s, 14.0) / widgets::pageTextWidthMm(s, 7.0);
    QVERIFY2(std::abs(ratio - 2.0) < 1e-3, qPrintable(QString::number(ratio)));
    // DejaVu Sans (or whichever sans the system has): "M" is about 0.86 em wide; an em at 10 pt
    // is 3.53 mm.
    const double em_mm = 10.0 / 72.0 * 25.4;
    const double m_mm = widgets::pageTextWidthMm("M", 10.0);
    QVERIFY2(m_mm > 0.6 * em_mm && m_mm < 1.0 * em_mm, qPrintable(QString::number(m_mm)));
  }

  void pdfIsOnePageOfThePaperChosen_data() {
    QTest::addColumn<int>("page");
    QTest::addColumn<double>("width_pt");
    QTest::addColumn<double>("height_pt");
    QTest::newRow("A4") << static_cast<int>(PageSize::A4) << 595.276 << 841.89;
    QTest::newRow("Letter") << static_cast<int>(PageSize::Letter) << 612.0 << 792.0;
  }
  void pdfIsOnePageOfThePaperChosen() {
    QFETCH(int, page);
    QFETCH(double, width_pt);
    QFETCH(double, height_pt);
    const QString pdfinfo = popplerTool("pdfinfo"), pdftotext = popplerTool("pdftotext"),
                  pdftoppm = popplerTool("pdftoppm");
    if (pdfinfo.isEmpty() || pdftotext.isEmpty() || pdftoppm.isEmpty())
      QSKIP("poppler-utils (pdfinfo, pdftotext, pdftoppm) not installed");
    const MarkerSheetSpec spec = sheetSpec(static_cast<PageSize>(page));
    const std::string dir = exo::testing::scratchDir("sheet_pdf");
    const std::string pdf = dir + "/sheet.pdf";
    widgets::writeMarkerSheet(pdf, spec);

    const QString info = run(pdfinfo, {QString::fromStdString(pdf)});
    QVERIFY2(info.contains(QRegularExpression("Pages:\\s+1\\n")), qPrintable(info));
    const auto size = QRegularExpression("Page size:\\s+([0-9.]+) x ([0-9.]+) pts").match(info);
    QVERIFY2(size.hasMatch(), qPrintable(info));
    QVERIFY2(std::abs(size.captured(1).toDouble() - width_pt) < 0.01, qPrintable(info));
    QVERIFY2(std::abs(size.captured(2).toDouble() - height_pt) < 0.01, qPrintable(info));
    QVERIFY2(info.contains(QRegularExpression("Title:\\s+Exo Studio ArUco markers, DICT_4X4_50, "
                                              "45 mm")),
             qPrintable(info));

    const QString text = run(pdftotext, {"-layout", QString::fromStdString(pdf), "-"});
    for (const char* s :
         {"Exo Studio ArUco markers - DICT_4X4_50", "Marker size 45 mm", "id 0 - trunk",
          "id 1 - upper arm", "id 2 - forearm", "id 7", "100 mm: measure this bar"})
      QVERIFY2(text.contains(s), qPrintable(QString(s) + " not in:\n" + text));

    checkTextSizes(run(pdftotext, {"-bbox", QString::fromStdString(pdf), "-"}));

    run(pdftoppm, {"-r", "300", "-png", "-gray", "-singlefile", QString::fromStdString(pdf),
                   QString::fromStdString(dir + "/page")});
    const std::string png = dir + "/page.png";
    const QImage img(QString::fromStdString(png));
    const QSizeF page_px = widgets::pageSizeMm(spec.page) / 25.4 * kDpi;
    QVERIFY(std::abs(img.width() - page_px.width()) <= 1.0);
    QVERIFY(std::abs(img.height() - page_px.height()) <= 1.0);
    const MarkerSheetDrawing d = calcMarkerSheetDrawing(spec);
    checkMarkerSides(img, d);
    checkScaleBar(img, d);
    checkDetected(png, spec);
  }

  void svgHasThePageSize() {
    const std::string svg = exo::testing::scratchDir("sheet_svg") + "/sheet.svg";
    widgets::writeMarkerSheet(svg, sheetSpec(PageSize::Letter));
    QFile f(QString::fromStdString(svg));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.read(400);
    QVERIFY2(head.contains("width=\"215.9mm\" height=\"279.4mm\""), head.constData());
  }

  void otherFilesAndBadSpecsAreInputErrors() {
    const std::string dir = exo::testing::scratchDir("sheet_bad");
    try {
      widgets::writeMarkerSheet(dir + "/sheet.txt", sheetSpec(PageSize::A4));
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.field(), std::string("path"));
      QVERIFY2(std::string(e.what()).find(".pdf, .svg or .png") != std::string::npos, e.what());
    }
    MarkerSheetSpec spec = sheetSpec(PageSize::A4);
    spec.ids = {0, 0};
    QVERIFY_THROWS_EXCEPTION(InputError, widgets::writeMarkerSheet(dir + "/s.pdf", spec));
    QVERIFY(!QFile::exists(QString::fromStdString(dir + "/s.pdf")));
  }
};

EXO_QTEST_MAIN(TestMarkerSheetPage)
#include "test_marker_sheet_page.moc"
