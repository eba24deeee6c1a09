// Every view's plot and data leave the studio (issue 10), through the same exporter the context
// menu and File > Export this view call (their slots only add the file dialog): each file is
// read back with its format's reader and each CSV against the core's numbers (1e-9 relative).

#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/population_panel.hpp"
#include "main_window.hpp"
#include "plot_files.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;
using plot_files::closeRel;

namespace {
constexpr int kRunTimeout_ms = 120000;  // one controller preview on a loaded 2-core machine

// Each cell of `csv` column `name` against `want` (NaN = an empty cell).
void compareColumn(const plot_files::Csv& csv, const std::string& name,
                   const std::vector<double>& want) {
  const auto it = std::find(csv.header.begin(), csv.header.end(), name);
  QVERIFY2(it != csv.header.end(), name.c_str());
  const auto& got = csv.columns[static_cast<std::size_t>(it - csv.header.begin())];
  QCOMPARE(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (std::isnan(want[i])) {
      QVERIFY2(std::isnan(got[i]), (name + " row " + std::to_string(i)).c_str());
      continue;
    }
    QVERIFY2(closeRel(got[i], want[i]),
             (name + " row " + std::to_string(i) + ": " + std::to_string(got[i])).c_str());
  }
}

std::vector<double> degrees(const std::vector<double>& rad) {
  std::vector<double> d;
  for (double r : rad) d.push_back(cleanDeg(r));
  return d;
}

widgets::PlotExporter* exporterOf(studio::MainWindow& w, const QString& view) {
  if (!w.selectView(view)) return nullptr;
  return widgets::PlotExporter::find(w.views()->currentWidget());
}
}  // namespace

class TestPlotExport : public QObject {
  Q_OBJECT
 private slots:
  // Every view has an exporter, its widget the two context-menu actions, and File > Export this
  // view the two entries.
  void everyViewHasTheMenus() {
    studio::MainWindow w;
    for (const QString& view : studio::MainWindow::viewNames()) {
      widgets::PlotExporter* e = exporterOf(w, view);
      QVERIFY2(e, qPrintable(view));
      QCOMPARE(e->view()->contextMenuPolicy(), Qt::ActionsContextMenu);
      QVERIFY(e->view()->actions().contains(e->plotAction()));
      QVERIFY(e->view()->actions().contains(e->dataAction()));
      QCOMPARE(e->plotAction()->text(), QString("Export plot as PNG/SVG/PDF…"));
      QCOMPARE(e->dataAction()->text(), QString("Export data as CSV…"));
    }
    auto* menu = w.menuBar()->findChild<QMenu*>("export_view_menu");
    QVERIFY(menu);
    QCOMPARE(menu->actions().size(), 2);
  }

  // The torque view: PNG of the size asked, an SVG holding the 361-point curves, a one-page PDF,
  // and the CSV of `exostudio-cli curve --csv` with the document's numbers.
  void torqueViewExportsEachFormat() {
    QTemporaryDir dir;
    studio::MainWindow w;
    w.resize(1200, 800);
    w.show();
    widgets::PlotExporter* e = exporterOf(w, "torque");
    QVERIFY(e);
    const QSize before = e->view()->size();
    QCOMPARE(e->exportPlotTo(dir.filePath("t.png"), QSize(900, 600)), QString());
    QCOMPARE(plot_files::pngSize(dir.filePath("t.png")), QSize(900, 600));
    QCOMPARE(e->view()->size(), before);  // the view got its size back
    QCOMPARE(e->exportPlotTo(dir.filePath("t.svg")), QString());
    const plot_files::SvgShapes shapes = plot_files::readSvg(dir.filePath("t.svg"));
    QVERIFY(shapes.parsed);  // the load and the assist on the 0.5 deg grid: 361 points each
    QVERIFY2(shapes.longest >= 300 && shapes.longest <= 2000,
             qPrintable(QString::number(shapes.longest)));
    QCOMPARE(e->exportPlotTo(dir.filePath("t.pdf")), QString());
    const int pages = plot_files::pdfPages(dir.filePath("t.pdf"));
    if (pages >= 0) QCOMPARE(pages, 1);  // else pdfinfo (poppler-utils) is not installed
    QVERIFY(e->exportPlotTo(dir.filePath("t.txt")).contains(".png, .svg or .pdf"));

    QCOMPARE(e->exportDataTo(dir.filePath("t.csv")), QString());
    const plot_files::Csv csv = plot_files::readCsv(dir.filePath("t.csv").toStdString());
    QCOMPARE(csv.header, (std::vector<std::string>{"angle_deg", "torque_Nm", "energy_J", "load_Nm",
                                                   "assist_fraction"}));
    const auto& load = w.document()->loadResult();
    const auto& mech = w.document()->mechanismResult();
    compareColumn(csv, "angle_deg", degrees(load.theta_rad));
    compareColumn(csv, "torque_Nm", mech.torque_Nm);
    compareColumn(csv, "energy_J", mech.energy_J);
    compareColumn(csv, "load_Nm", load.torque_Nm);
    std::vector<double> fraction;
    double top = *std::max_element(load.torque_Nm.begin(), load.torque_Nm.end());
    for (std::size_t i = 0; i < load.torque_Nm.size(); ++i)
      fraction.push_back(load.torque_Nm[i] > 0.01 * top ? mech.torque_Nm[i] / load.torque_Nm[i]
                                                        : std::nan(""));
    compareColumn(csv, "assist_fraction", fraction);
  }

  void romAndPopulationViewsExportTheirTables() {
    QTemporaryDir dir;
    studio::MainWindow w;
    widgets::PlotExporter* rom = exporterOf(w, "rom");
    QVERIFY(rom);
    QCOMPARE(rom->exportPlotTo(dir.filePath("r.png"), QSize(640, 480)), QString());
    QCOMPARE(plot_files::pngSize(dir.filePath("r.png")), QSize(640, 480));
    QCOMPARE(rom->exportPlotTo(dir.filePath("r.svg")), QString());
    QVERIFY(plot_files::readSvg(dir.filePath("r.svg")).total >= 181);  // the 1 deg envelope
    QCOMPARE(rom->exportDataTo(dir.filePath("r.csv")), QString());
    const plot_files::Csv rc = plot_files::readCsv(dir.filePath("r.csv").toStdString());
    QCOMPARE(rc.header, (std::vector<std::string>{"theta_h_deg", "theta_s_max_deg"}));
    const rom::RomMap& map = w.document()->romResult().map;
    std::vector<double> s;
    for (std::size_t i = 0; i < map.h_rad.size(); ++i)
      if (map.envelope_valid[i])
        s.push_back(std::round(radToDeg(map.envelope_s_rad[i]) * 1e6) / 1e6);
    compareColumn(rc, "theta_s_max_deg", s);

    widgets::PlotExporter* pop = exporterOf(w, "fits");
    QVERIFY(pop);
    QCOMPARE(pop->exportPlotTo(dir.filePath("p.svg")), QString());
    QVERIFY(plot_files::readSvg(dir.filePath("p.svg")).rects >= 2 * 11 * 16);  // every cell
    QCOMPARE(pop->exportPlotTo(dir.filePath("p.pdf")), QString());
    const int pages = plot_files::pdfPages(dir.filePath("p.pdf"));
    if (pages >= 0) QCOMPARE(pages, 1);
    QCOMPARE(pop->exportPlotTo(dir.filePath("p.png"), QSize(1000, 800)), QString());
    QCOMPARE(plot_files::pngSize(dir.filePath("p.png")), QSize(1000, 800));
    QCOMPARE(pop->exportDataTo(dir.filePath("p.csv")), QString());
    const plot_files::Csv pc = plot_files::readCsv(dir.filePath("p.csv").toStdString());
    QCOMPARE(pc.header, (std::vector<std::string>{"height_m", "mass_kg", "female", "load_Nm",
                                                  "assist_fraction", "inside"}));
    const torque::PopulationResult* r = w.populationPanel()->result();
    QVERIFY(r);
    std::vector<double> frac;
    for (const auto& c : r->cells) frac.push_back(c.fraction);
    compareColumn(pc, "assist_fraction", frac);
  }

  void controllerAndMeasureViews() {
    QTemporaryDir dir;
    studio::MainWindow w;
    const torque::Preset* motorised = nullptr;
    for (const auto& p : w.document()->presets())
      if (p.name == "motorised_hit_sase") motorised = &p;
    QVERIFY(motorised);
    w.document()->edit(w.document()->withMechanism(*motorised, motorised->params), "preset");
    widgets::ControllerPanel* c = w.controllerPanel();
    QVERIFY(QTest::qWaitFor([c] { return !c->busy() && c->outcome(); }, kRunTimeout_ms));
    widgets::PlotExporter* e = exporterOf(w, "controller");
    QVERIFY(e);
    QCOMPARE(e->exportPlotTo(dir.filePath("c.png"), QSize(1400, 900)), QString());
    QCOMPARE(plot_files::pngSize(dir.filePath("c.png")), QSize(1400, 900));
    QCOMPARE(e->exportPlotTo(dir.filePath("c.svg")), QString());
    QVERIFY(plot_files::readSvg(dir.filePath("c.svg")).total >= 1000);
    QCOMPARE(e->exportDataTo(dir.filePath("c.csv")), QString());
    const plot_files::Csv cc = plot_files::readCsv(dir.filePath("c.csv").toStdString());
    QCOMPARE(cc.header.front(), std::string("time_s"));
    QCOMPARE(cc.header.size(), std::size_t(23));  // preview --csv's columns
    compareColumn(cc, "assist_torque_Nm", c->outcome()->result->series.assist_torque_Nm);

    // The measure view before any video: an (empty) plot, and no data to export.
    widgets::PlotExporter* m = exporterOf(w, "measure");
    QVERIFY(m);
    QCOMPARE(m->exportPlotTo(dir.filePath("m.png"), QSize(800, 500)), QString());
    QCOMPARE(plot_files::pngSize(dir.filePath("m.png")), QSize(800, 500));
    QVERIFY(m->exportDataTo(dir.filePath("m.csv")).contains("no data"));
    QVERIFY(!QFile::exists(dir.filePath("m.csv")));
  }
};

EXO_QTEST_MAIN(TestPlotExport)
#include "test_plot_export.moc"
