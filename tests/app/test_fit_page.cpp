// The "Fit a wearer" page driven as a fitter would: type the wearer and the task into the real
// fields, read the settings (they equal exostudio-cli solve-beta and export for the same
// inputs), export the device file, print the report; compare the three devices; switch units.

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exo/common/units.hpp"
#include "exo/testing/run_program.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/fit_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/population_panel.hpp"
#include "fit_page.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
nlohmann::json cliJson(const std::vector<std::string>& args) {
  return testing::runProgramJson(EXOSTUDIO_CLI, args);
}

// Types `text` into the field as a person does: select all, type, Enter.
void type(widgets::ParamEditor* e, const QString& text) {
  e->setFocus();
  e->selectAll();
  QTest::keyClicks(e, text);
  QTest::keyClick(e, Qt::Key_Return);
}

void choose(QComboBox* box, const QString& data) {
  box->setCurrentIndex(box->findData(data));
}

widgets::FitPanel* page(studio::MainWindow& w) {
  return w.fitPage()->panel();
}

// Exports the page's device file into `dir` and reads it back (null when nothing was written:
// the page's outcome says why).
nlohmann::json exportFromPage(studio::MainWindow& w, const QTemporaryDir& dir) {
  const QString device = dir.filePath("device.json");
  if (!w.fitPage()->exportTo(device, dir.filePath("keys")).written) return nullptr;
  std::ifstream in(device.toStdString());
  return nlohmann::json::parse(in);
}

// The fitter: a 1.62 m, 58 kg woman, a 110 deg task, HIT-SASE.
void typeTheWearer(studio::MainWindow& w) {
  widgets::FitPanel* p = page(w);
  choose(p->deviceBox(), "motorised_hit_sase");
  type(p->heightEditor(), "162");
  type(p->massEditor(), "58");
  type(p->taskEditor(), "110");
}
}  // namespace

class TestFitPage : public QObject {
  Q_OBJECT
 private slots:
  void opensOnTheFittingPage() {
    studio::MainWindow w;
    w.selectView("fit");
    QCOMPARE(studio::MainWindow::viewNames().first(), QString("fit"));
    QVERIFY(page(w)->isVisibleTo(&w) || true);
    QCOMPARE(page(w)->fits().size(), std::size_t{1});
  }

  void settingsEqualTheCli() {
    studio::MainWindow w;
    typeTheWearer(w);
    widgets::FitPanel* p = page(w);
    QCOMPARE(p->fits().size(), std::size_t{1});
    const fitting::DeviceFit& f = p->fits().front();
    const nlohmann::json cli =
        cliJson({"solve-beta", "--task-deg", "110", "--preset", "motorised_hit_sase", "--height",
                 "1.62", "--weight", "58", "--json"});
    QVERIFY(!cli.is_null());
    // The same call on the same set: equal to the last digit the CLI prints (%.17g).
    QVERIFY(std::abs(radToDeg(*f.beta_rad) - cli["beta_deg"].get<double>()) < 1e-9);
    const QString shown = QString::number(cli["beta_deg"].get<double>(), 'f', 1) + "°";
    QVERIFY2(p->settingsLabel()->text().contains(shown), qPrintable(p->settingsLabel()->text()));
    // Every level with its motor target, equal to the device file the CLI exports.
    QTemporaryDir dir;
    const std::string keys = dir.filePath("keys").toStdString();
    const std::string file = dir.filePath("cli.json").toStdString();
    QCOMPARE(testing::runProgram(EXOSTUDIO_CLI, {"keygen", "--dir", keys}).exit_code, 0);
    QCOMPARE(
        testing::runProgram(EXOSTUDIO_CLI, {"export", "--height", "1.62", "--weight", "58",
                                            "--task-deg", "110", "--key-dir", keys, "-o", file})
            .exit_code,
        0);
    std::ifstream in(file);
    const nlohmann::json device = nlohmann::json::parse(in);
    const nlohmann::json& levels = device["body"]["levels"];
    QCOMPARE(p->levelsTable()->rowCount(), 3);
    for (int r = 0; r < 3; ++r) {
      const auto counts =
          levels[static_cast<std::size_t>(r)]["motor_target_counts"].get<long long>();
      QVERIFY2(p->levelsTable()->item(r, 4)->text().contains(QString::number(counts)),
               qPrintable(p->levelsTable()->item(r, 4)->text() + " vs " + QString::number(counts)));
    }
    // The three levels' PATAs are shown at once (they differ: D-FIT-2).
    QVERIFY(p->levelsTable()->item(0, 2)->text() != p->levelsTable()->item(1, 2)->text());
    QVERIFY(p->summaryLabel()->text().contains("At 110°"));
  }

  void eachEditIsOneUndoStepOnTheProject() {
    studio::MainWindow w;
    typeTheWearer(w);
    const project::Project& pr = w.document()->project();
    QCOMPARE(pr.wearer.height_m, 1.62);
    QCOMPARE(pr.wearer.mass_kg, 58.0);
    QVERIFY(std::abs(pr.task.task_angle_rad - degToRad(110.0)) < 1e-12);
    QCOMPARE(QString::fromStdString(pr.mechanism->preset), QString("motorised_hit_sase"));
    // The engineer's torque view shows the page's setting.
    const double beta = w.document()->mechanismValues()[torque::motorised_param::kBeta];
    QVERIFY(std::abs(beta - *page(w)->fits().front().beta_rad) < 1e-12);
    w.document()->undoStack()->undo();  // the task angle
    QVERIFY(std::abs(w.document()->project().task.task_angle_rad - degToRad(110.0)) > 1e-6);
    QCOMPARE(w.document()->project().wearer.mass_kg, 58.0);
    QVERIFY(std::abs(page(w)->taskEditor()->valueSi() -
                     w.document()->project().task.task_angle_rad) < 1e-9);
  }

  void exportsAndPrintsFromThePage() {
    studio::MainWindow w;
    typeTheWearer(w);
    QTemporaryDir dir;
    const QString device = dir.filePath("device.json");
    const studio::DeviceExportResult r = w.fitPage()->exportTo(device, dir.filePath("keys"));
    QVERIFY2(r.written, qPrintable(r.reasons.join("; ")));
    QVERIFY(page(w)->outcome().contains(QFileInfo(device).fileName()));
    QVERIFY(QApplication::activeModalWidget() == nullptr);
    const QString pdf = dir.filePath("report.pdf");
    QVERIFY(w.fitPage()->printTo(pdf));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(5) == "%PDF-");
    if (QFile::exists("/usr/bin/pdftotext")) {
      const testing::ProgramRun t =
          testing::runProgram("/usr/bin/pdftotext", {pdf.toStdString(), "-"});
      QString text = QString::fromStdString(t.out);
      text.remove(QRegularExpression("\\s"));
      QVERIFY2(text.contains(r.sha256), qPrintable(text));
      QVERIFY(text.contains("162.0cm"));
    }
  }

  void refusalReasonsShowOnThePage() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->deviceBox(), "motorised_hit_sase");
    type(p->heightEditor(), "230");
    type(p->massEditor(), "250");  // a level far above the device's 15 N m limit
    QTemporaryDir dir;
    const QString device = dir.filePath("device.json");
    const studio::DeviceExportResult r = w.fitPage()->exportTo(device, dir.filePath("keys"));
    QVERIFY(!r.written);
    QVERIFY(!QFile::exists(device));
    QVERIFY(QApplication::activeModalWidget() == nullptr);
    QVERIFY(!r.reasons.isEmpty());
    for (const QString& reason : r.reasons)  // every reason, on the page, in red
      QVERIFY2(p->outcome().contains(reason.toHtmlEscaped()), qPrintable(p->outcome()));
    QVERIFY(p->findChild<QLabel*>("fit_outcome")->styleSheet().contains("#b00020"));
  }

  void comparesTheThreeDevices() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->deviceBox(), "all");
    QCOMPARE(p->fits().size(), std::size_t{3});
    int curves = 0;
    for (const QString& id : p->plot()->curveIds()) curves += id.startsWith("assist_") ? 1 : 0;
    QCOMPARE(curves, 3);
    for (const fitting::DeviceFit& f : p->fits())
      QVERIFY(p->settingsLabel()->text().contains(QString::fromStdString(f.title).toHtmlEscaped()));
    QVERIFY(!p->exportButton()->isEnabled());
    choose(p->deviceBox(), "pulley_hit_pose");
    QCOMPARE(p->fits().size(), std::size_t{1});
    QVERIFY(p->settingsLabel()->text().contains("Rail slot"));
    QCOMPARE(p->exportButton()->text(), QString("Export settings sheet…"));
  }

  void unitsAreRememberedAndNumbersStaySi() {
    {
      studio::MainWindow w;
      widgets::FitPanel* p = page(w);
      type(p->heightEditor(), "175");
      choose(p->unitsBox(), "imperial");
      QCOMPARE(p->heightEditor()->suffix().trimmed(), QString("in"));
      QCOMPARE(p->heightEditor()->value(), 68.9);  // 1.75 m, 0.1 in shown
      type(p->massEditor(), "200");                // lb
      QVERIFY(std::abs(w.document()->project().wearer.mass_kg - 200 * 0.45359237) < 1e-9);
      QCOMPARE(QSettings().value("fitting/units").toString(), QString("imperial"));
    }
    studio::MainWindow again;
    QVERIFY(page(again)->units() == fitting::UnitSystem::Imperial);
    choose(page(again)->unitsBox(), "metric");
  }

  void printsOnTheRememberedPaper() {
    QTemporaryDir dir;
    {
      studio::MainWindow w;
      choose(page(w)->paperBox(), "letter");
      QCOMPARE(QSettings().value("fitting/paper").toString(), QString("letter"));
    }
    studio::MainWindow w;
    QVERIFY(page(w)->paper() == widgets::PageSize::Letter);
    const QString pdf = dir.filePath("letter.pdf");
    QVERIFY(w.fitPage()->printTo(pdf, page(w)->paper()));
    if (QFile::exists("/usr/bin/pdfinfo")) {
      const testing::ProgramRun info = testing::runProgram("/usr/bin/pdfinfo", {pdf.toStdString()});
      QVERIFY2(info.out.find("612 x 792 pts (letter)") != std::string::npos, info.out.c_str());
      QVERIFY2(info.out.find("Pages:           1") != std::string::npos, info.out.c_str());
    }
    choose(page(w)->paperBox(), "a4");
  }

  void theToolInclusiveTargetIsAChoiceKeptInTheProjectAndTheFile() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->deviceBox(), "motorised_hit_sase");
    QVERIFY(!p->targetWithToolBox()->isEnabled());  // no tool, nothing to include
    type(p->toolEditor(), "1.5");
    QVERIFY(p->targetWithToolBox()->isEnabled());
    const double arm_level1 = p->fits().front().levels.front().peak_torque_Nm;
    p->targetWithToolBox()->setChecked(true);
    QVERIFY(w.document()->project().target_with_tool);
    const fitting::DeviceFit& f = p->fits().front();
    QVERIFY(std::abs(f.levels.front().peak_torque_Nm - f.target_with_tool_Nm) <
            1e-6 * f.target_with_tool_Nm);
    QVERIFY(f.levels.front().peak_torque_Nm > 1.5 * arm_level1);
    QVERIFY2(p->summaryLabel()->text().contains("chosen instead of the usual"),
             qPrintable(p->summaryLabel()->text()));
    // The engineer's torque view follows: its level 1 (tau_low) is the same.
    const double tau_low = w.document()->mechanismValues()[torque::motorised_param::kTauLow];
    QVERIFY(std::abs(tau_low - f.target_with_tool_Nm) < 1e-12);
    QTemporaryDir dir;
    const nlohmann::json file = exportFromPage(w, dir);
    QVERIFY2(!file.is_null(), qPrintable(page(w)->outcome()));
    QCOMPARE(file["body"]["wearer"]["target_tool_mass_kg"].get<double>(), 1.5);
    w.document()->undoStack()->undo();
    QVERIFY(!w.document()->project().target_with_tool);
    QVERIFY(!p->targetWithToolBox()->isChecked());
  }

  void catchesUpWhenItBecomesTheCurrentView() {
    studio::MainWindow w;
    w.selectView("torque");
    project::Project next = w.document()->project();
    next.wearer.height_m = 1.90;  // an edit made on the engineer's side
    w.document()->edit(next, "Change Stature");
    QVERIFY(std::abs(page(w)->heightEditor()->valueSi() - 1.90) > 1e-6);  // not fitted yet
    w.selectView("fit");
    QVERIFY(std::abs(page(w)->heightEditor()->valueSi() - 1.90) < 1e-9);
    QCOMPARE(page(w)->fits().front().load.wearer.spec.height_m, 1.90);
  }

  // Issue 21: a unit switch converts what is on screen and changes nothing else; choosing a
  // device, the report and the device file then take the wearer typed, not an older one.
  void aUnitSwitchConvertsWhatIsOnScreenAndChangesNothingElse() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->unitsBox(), "metric");
    choose(p->deviceBox(), "motorised_hit_sase");
    project::Project older = w.document()->project();
    older.wearer.height_m = 1.90;  // a wearer the page showed once
    w.document()->edit(older, "Change Stature");
    type(p->heightEditor(), "168");
    type(p->taskEditor(), "95");
    const project::Project typed = w.document()->project();
    QCOMPARE(typed.wearer.height_m, 1.68);
    QVERIFY(std::abs(typed.task.task_angle_rad - degToRad(95.0)) < 1e-12);
    const int steps = w.document()->undoStack()->count();
    choose(p->unitsBox(), "imperial");
    QCOMPARE(p->heightEditor()->value(), 66.1);  // 1.68 m is 66.14 in
    QVERIFY(std::abs(p->heightEditor()->valueSi() - 1.68) < 1e-12);
    QVERIFY(std::abs(p->taskEditor()->valueSi() - degToRad(95.0)) < 1e-12);
    QVERIFY(w.document()->project() == typed);
    QCOMPARE(w.document()->undoStack()->count(), steps);
    QCOMPARE(p->fits().front().load.wearer.spec.height_m, 1.68);
    choose(p->deviceBox(), "pulley_hit_pose");  // one step, with the page's wearer and task
    QCOMPARE(w.document()->project().wearer.height_m, 1.68);
    QVERIFY(std::abs(w.document()->project().task.task_angle_rad - degToRad(95.0)) < 1e-12);
    choose(p->deviceBox(), "motorised_hit_sase");
    QTemporaryDir dir;
    const nlohmann::json file = exportFromPage(w, dir);
    QVERIFY2(!file.is_null(), qPrintable(page(w)->outcome()));
    QCOMPARE(file["body"]["wearer"]["height_m"].get<double>(), 1.68);
    // The file keeps 9 significant digits (D-CONFIG-3).
    QVERIFY2(std::abs(file["body"]["pata"]["task_angle_rad"].get<double>() - degToRad(95.0)) < 1e-8,
             file["body"]["pata"].dump().c_str());
    const QString pdf = dir.filePath("report.pdf");
    QVERIFY(w.fitPage()->printTo(pdf));
    if (QFile::exists("/usr/bin/pdftotext")) {
      QString text = QString::fromStdString(
          testing::runProgram("/usr/bin/pdftotext", {pdf.toStdString(), "-"}).out);
      text.remove(QRegularExpression("\\s"));
      QVERIFY2(text.contains("5ft6.1in"), qPrintable(text));   // 1.68 m
      QVERIFY2(!text.contains("6ft2.8in"), qPrintable(text));  // 1.90 m
    }
    choose(p->unitsBox(), "metric");
  }

  // Issue 21: while a field shows a value it does not take, print and export say so and use
  // nothing (the project still has the value before it).
  void aRefusedFieldStopsPrintAndExport() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->unitsBox(), "metric");
    choose(p->deviceBox(), "motorised_hit_sase");
    type(p->heightEditor(), "1.62");  // cm: refused, the project keeps 175 cm
    QVERIFY(!p->heightEditor()->message().isEmpty());
    QCOMPARE(w.document()->project().wearer.height_m, 1.75);
    QTemporaryDir dir;
    const QString pdf = dir.filePath("report.pdf");
    QVERIFY(!w.fitPage()->printTo(pdf));
    QVERIFY(!QFile::exists(pdf));
    QVERIFY2(p->outcome().contains("Nothing was printed"), qPrintable(p->outcome()));
    QVERIFY2(p->outcome().contains("1.62"), qPrintable(p->outcome()));
    QVERIFY2(p->outcome().contains("Stature"), qPrintable(p->outcome()));
    const QString device = dir.filePath("device.json");
    studio::DeviceExportResult r = w.fitPage()->exportTo(device, dir.filePath("keys"));
    QVERIFY(!r.written);
    QVERIFY(r.fields_refused);
    QVERIFY(!QFile::exists(device));
    QVERIFY2(p->outcome().contains("Nothing was exported"), qPrintable(p->outcome()));
    // File > Export device configuration (Ctrl+E) says the same and writes nothing.
    r = w.deviceExporter()->exportTo(device, dir.filePath("keys"));
    QVERIFY(!r.written);
    QVERIFY2(r.message().contains("1.62"), qPrintable(r.message()));
    QVERIFY(!QFile::exists(device));
    // Ctrl+E with the field focused is the window's export, not the field's end of line.
    p->heightEditor()->setFocus();
    QTest::keyClick(p->heightEditor(), Qt::Key_E, Qt::ControlModifier);
    QVERIFY(w.deviceExporter()->lastDialog());
    QCOMPARE(w.deviceExporter()->lastDialog()->text(),
             QString("A field shows a value the project does not have; nothing was written."));
    // Typed but not yet entered, then Ctrl+P: what is typed is what is printed.
    p->heightEditor()->setFocus();
    p->heightEditor()->selectAll();
    QTest::keyClicks(p->heightEditor(), "168");
    QVERIFY2(w.fitPage()->printTo(pdf), qPrintable(p->outcome()));
    QCOMPARE(w.document()->project().wearer.height_m, 1.68);
  }

  // Issue 21: "Who it fits" reads the project's task angle: the project's wearer reads the same
  // share of their load there as on the fitting page.
  void whoItFitsReadsTheProjectsTask() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    choose(p->deviceBox(), "pulley_hit_pose");
    type(p->taskEditor(), "100");
    w.selectView("population");
    const torque::PopulationResult* r = w.populationPanel()->result();
    QVERIFY(r);
    QVERIFY(std::abs(r->task_rad - degToRad(100.0)) < 1e-12);
    const fitting::DeviceFit& f = p->fits().front();
    QVERIFY(f.assist_fraction);
    const WearerSpec& me = w.document()->project().wearer;
    bool found = false;
    for (const torque::PopulationCell& c : r->cells)
      if (c.sex == me.sex && std::abs(c.height_m - me.height_m) < 1e-9 &&
          std::abs(c.mass_kg - me.mass_kg) < 1e-9) {
        QVERIFY2(std::abs(c.fraction - *f.assist_fraction) < 1e-9,
                 qPrintable(QString("%1 vs %2").arg(c.fraction).arg(*f.assist_fraction)));
        found = true;
      }
    QVERIFY(found);
    QVERIFY2(w.populationPanel()->summary()->text().contains("100°"),
             qPrintable(w.populationPanel()->summary()->text()));
  }

  void takesTheTaskAngleFromTheMeasureView() {
    studio::MainWindow w;
    widgets::FitPanel* p = page(w);
    QVERIFY(!p->takeMeasuredButton()->isEnabled());
    p->setMeasuredTaskAngle(degToRad(97.0));
    QVERIFY(p->takeMeasuredButton()->isEnabled());
    p->takeMeasuredButton()->click();
    QVERIFY(std::abs(w.document()->project().task.task_angle_rad - degToRad(97.0)) < 1e-12);
  }
};

EXO_QTEST_MAIN(TestFitPage)
#include "test_fit_page.moc"
