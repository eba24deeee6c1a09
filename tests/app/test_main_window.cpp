// The studio window on its built-in default wearer, driven through its real widgets.

#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>

#include <nlohmann/json.hpp>
#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/project/project_file.hpp"
#include "exo/rom/design.hpp"

#include <QTabWidget>
#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/rom_panel.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
double maxY(const QLineSeries* s) {
  double m = -1e9;
  for (const QPointF& p : s->points()) m = std::max(m, p.y());
  return m;
}
}  // namespace

class TestStudio : public QObject {
  Q_OBJECT
 private slots:
  void startsOnTheDefaultWearerWithItsLoadCurve() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.show();
    const QLineSeries* load = w.plot()->curve("load");
    QVERIFY(load);
    QCOMPARE(load->count(), 361);  // 0-180 deg in 0.5 deg steps
    // 1.75 m, 70 kg, Winter: tau_load(90) = 10.30 N m.
    QVERIFY(qAbs(maxY(load) - 10.30) < 0.005);
    QVERIFY(w.summary()->text().contains("10.30 N·m"));
    QVERIFY(w.summary()->text().contains("5.15 N·m"));  // device target
    QCOMPARE(w.plot()->marker("target")->at(0).x(), 90.0);
  }

  void editingTheWeightUpdatesPlotAndSummary() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.show();
    QSignalSpy spy(w.document(), &studio::StudioDocument::changed);
    auto* mass = w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg");
    auto* height = w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m");
    height->setValue(1.75);
    mass->setValue(85.0);
    QCOMPARE(spy.count(), 1);
    const double expected = calcLoadTorque(makeWearer({1.75, 85.0}), {}, kPi / 2);
    QVERIFY(qAbs(maxY(w.plot()->curve("load")) - expected) < 1e-6);
    // SPEC table III row 1: tau_d = 6.30 N m for 85 kg, 1.75 m (we give 6.25, within 2 %).
    QVERIFY(w.summary()->text().contains("6.25 N·m"));
  }

  void bendingTheElbowMovesThePeakEarlier() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    auto* elbow = w.wearerPanel()->findChild<widgets::ParamEditor*>("elbow_flexion_rad");
    elbow->setValue(90.0);
    const QScatterSeries* peak = w.plot()->marker("load_peak");
    QVERIFY(peak->at(0).x() < 80.0);
  }

  void aRejectedInputIsShownAndThePlotKeepsTheLastValidCurve() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.show();
    auto* panel = w.wearerPanel();
    panel->findChild<widgets::ParamEditor*>("height_m")->setValue(1.20);
    panel->findChild<QPushButton*>("add_part")->click();  // issue 12: a part of the list
    const double before = maxY(w.plot()->curve("load"));
    // 0.45 m is past the elbow of a 1.20 m wearer (upper arm 0.22 m): rejected by the core.
    panel->findChild<widgets::ParamEditor*>("device_distance_m")->setValue(0.45);
    panel->findChild<widgets::ParamEditor*>("device_mass_kg")->setValue(0.5);
    auto* message = panel->findChild<QLabel*>("message");
    QVERIFY(message->isVisible());
    QVERIFY(message->text().contains("device_distance_m"));
    QCOMPARE(maxY(w.plot()->curve("load")), before);
  }

  void aWearerOutsideTheFitRangeGetsAWarningNotAnError() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.show();
    // The default pulley device states no stature range: no warning about another device.
    w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m")->setValue(1.95);
    auto* message = w.wearerPanel()->findChild<QLabel*>("message");
    QVERIFY2(!message->isVisible(), qPrintable(message->text()));
    QVERIFY(w.document()->loadResult().warnings.empty());
    // The spring-cam is seed 000's device, made for 1.65-1.85 m.
    auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
    box->setCurrentIndex(box->findData(QString("spring_cam")));
    QVERIFY(message->isVisible());
    QVERIFY(message->text().contains("fit range"));
    QVERIFY(message->text().contains("Bowden"));
    QCOMPARE(QString::fromStdString(w.document()->loadResult().warnings.front().code),
             QString("outside_fit_range"));
    QVERIFY(qAbs(maxY(w.plot()->curve("load")) -
                 calcLoadTorque(makeWearer({1.95, 70.0}), {}, kPi / 2)) < 1e-6);
  }

  void undoAndRedoGoBackThroughEditsAndUpdateThePanel() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    auto* mass = w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg");
    mass->setValue(80.0);
    mass->setValue(90.0);  // same field: merges into one undo step
    w.wearerPanel()->findChild<widgets::ParamEditor*>("elbow_flexion_rad")->setValue(45.0);
    QUndoStack* undo = w.document()->undoStack();
    QCOMPARE(undo->count(), 2);
    QCOMPARE(undo->undoText(), QString("Change Elbow flexion"));
    QVERIFY(w.isWindowModified());
    undo->undo();
    undo->undo();
    QCOMPARE(mass->value(), 70.0);  // the panel shows the restored value
    QVERIFY(qAbs(maxY(w.plot()->curve("load")) - 10.30) < 0.005);
    QVERIFY(!w.isWindowModified());
    undo->redo();
    QCOMPARE(mass->value(), 90.0);
  }

  void saveAndOpenRoundTripTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("fitting.exoproj");
    QString error;
    {
      studio::MainWindow w;
      w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
      w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m")->setValue(1.82);
      w.wearerPanel()->findChild<widgets::ParamEditor*>("tool_mass_kg")->setValue(2.5);
      QVERIFY(w.document()->save(path, &error));
      QVERIFY(!w.isWindowModified());
      QVERIFY(w.windowTitle().startsWith("fitting.exoproj"));
    }
    studio::MainWindow w2;
    w2.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    QVERIFY(w2.openFile(path));
    QCOMPARE(w2.wearerPanel()->findChild<widgets::ParamEditor*>("height_m")->value(), 1.82);
    QCOMPARE(w2.wearerPanel()->findChild<widgets::ParamEditor*>("tool_mass_kg")->value(), 2.5);
    QCOMPARE(w2.document()->undoStack()->count(), 0);
  }

  void aFileThatIsNotAProjectIsRefusedAndLosesNothing() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.exoproj");
    exo::writeFileAtomic(path.toStdString(), R"({"format": "exostudio-project", "version": 1,
      "wearer": {"height_m": 1.8, "mass_kg": 7)");  // cut off in the middle
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg")->setValue(77.0);
    QVERIFY(!w.openFile(path));
    QVERIFY(w.lastError().contains(path));
    QVERIFY(w.lastError().contains("the file is cut off at line 2"));
    QCOMPARE(w.document()->wearer().mass_kg, 77.0);  // the edit in progress is kept
    QCOMPARE(w.document()->undoStack()->count(), 1);
  }

  void aProjectWithBadValuesOpensWithThemNamedAndNeverWritesThemBack() {
    // k = 1e9-like values, beta = 100 rad and a stature of 17.5 m opened without a word, the
    // spin boxes showed clamped values, and Save wrote the bad values back.
    QTemporaryDir dir;
    const QString path = dir.filePath("odd.exoproj");
    project::Project p;
    p.mechanism = project::ProjectMechanism{"pulley", "pulley_hit_pose", {{"beta", 0.1}}};
    nlohmann::json j = nlohmann::json::parse(project::formatProject(p));
    j["wearer"]["height_m"] = 17.5;
    j["mechanism"]["params"]["beta"] = 100.0;
    j["mechanism"]["params"]["r1"] = 1e9;
    exo::writeFileAtomic(path.toStdString(), j.dump(2));
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    QVERIFY(w.openFile(path));
    const QStringList problems = w.document()->openProblems();
    QCOMPARE(problems.size(), 3);
    QVERIFY(problems.join("\n").contains("wearer.height_m"));
    QVERIFY(problems.join("\n").contains("mechanism.params.beta"));
    QVERIFY(problems.join("\n").contains("mechanism.params.r1"));
    QVERIFY(w.statusBar()->currentMessage().contains("but 3 values in it could not be used"));
    QVERIFY(w.isWindowModified());  // the project is not what the file says until saved
    QCOMPARE(w.document()->wearer().height_m, 1.75);
    QCOMPARE(w.document()->project().mechanism->params.count("beta"), std::size_t{0});
    QString error;
    QVERIFY(w.document()->save(path, &error));
    QVERIFY(!w.isWindowModified());
    const std::string saved = exo::readFile(path.toStdString());
    QVERIFY(saved.find("17.5") == std::string::npos);
    QVERIFY(saved.find("1000000000") == std::string::npos);
    QVERIFY(project::readProjectSalvaged(path.toStdString()).problems.empty());
  }

  void aProjectWithAnInputErrorIsNotSaved() {
    QTemporaryDir dir;
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    auto* panel = w.wearerPanel();
    panel->findChild<widgets::ParamEditor*>("height_m")->setValue(1.20);
    panel->findChild<QPushButton*>("add_part")->click();  // issue 12: a part of the list
    panel->findChild<widgets::ParamEditor*>("device_distance_m")->setValue(0.45);
    panel->findChild<widgets::ParamEditor*>("device_mass_kg")->setValue(0.5);
    QString error;
    QVERIFY(!w.document()->save(dir.filePath("x.exoproj"), &error));
    QVERIFY(error.contains("device_distance_m"));
    QVERIFY(!QFile::exists(dir.filePath("x.exoproj")));
    w.document()->undoStack()->setClean();  // let the window close without asking
  }

  void theDefaultDeviceIsPlottedAgainstTheLoad() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    QVERIFY(!w.document()->presets().empty());
    const torque::Preset* preset = w.document()->currentPreset();
    QVERIFY(preset);
    const auto mech = torque::makeMechanism(preset->mechanism);
    const torque::Metrics m = torque::calcMetrics(*mech, preset->params);
    const QLineSeries* assist = w.plot()->curve("assist");
    QVERIFY(assist);
    QCOMPARE(assist->count(), 361);
    QVERIFY(qAbs(maxY(assist) - m.peak.torque_Nm) < 0.05);  // 0.5 deg grid vs refined peak
    QVERIFY(w.summary()->text().contains(QString::number(m.peak.torque_Nm, 'f', 2) + " N·m"));
  }

  void editingAMechanismParameterMovesTheCurveAndCanBeUndone() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::MechanismPanel* panel = w.mechanismPanel();
    const torque::Mechanism& mech = panel->mechanism();
    const std::string key = mech.params().front().key;  // the spring stiffness or its kin
    auto* editor = panel->form()->editor(key);
    QVERIFY(editor);
    const double before = maxY(w.plot()->curve("assist"));
    editor->setValueSi(editor->valueSi() * 1.2);
    QVERIFY2(w.plot()->curve("assist"), w.document()->mechanismResult().error.c_str());
    const double after = maxY(w.plot()->curve("assist"));
    QVERIFY(qAbs(after - before) > 1e-3);
    QVERIFY(w.document()->undoStack()->undoText().startsWith("Change "));
    w.document()->undoStack()->undo();
    QCOMPARE(maxY(w.plot()->curve("assist")), before);
    QVERIFY(qAbs(editor->valueSi() - panel->preset().params.front()) < 1e-9);
  }

  void anInvalidGeometryIsReportedAndNeverPlotted() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::MechanismPanel* panel = w.mechanismPanel();
    // Search the metadata for a value inside a parameter's range that breaks the geometry.
    const torque::Mechanism& mech = panel->mechanism();
    bool found = false;
    for (const ParamMeta& m : mech.params()) {
      for (double v : {m.min_value, m.max_value}) {
        torque::ParamValues p = panel->values();
        p[mech.indexOf(m.key)] = v;
        if (mech.findParamsProblem(p).empty()) continue;
        panel->form()->editor(m.key)->setValueSi(v);
        found = true;
        break;
      }
      if (found) break;
    }
    QVERIFY2(found, "no in-range value breaks the geometry");
    QVERIFY(!w.plot()->curve("assist"));
    auto* message = panel->findChild<QLabel*>("mechanism_message");
    QVERIFY(message->isVisibleTo(panel));
    QVERIFY(!message->text().isEmpty());
    QVERIFY(w.summary()->text().contains(message->text().left(20).toHtmlEscaped()));
  }

  void theMechanismIsSavedWithTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("device.exoproj");
    QString error;
    double edited = 0.0;
    std::string key;
    {
      studio::MainWindow w;
      w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
      const auto& metas = w.mechanismPanel()->mechanism().params();
      key = metas.back().key;
      auto* editor = w.mechanismPanel()->form()->editor(key);
      editor->setValue(editor->value() + editor->singleStep());
      edited = editor->valueSi();
      QVERIFY(w.document()->save(path, &error));
    }
    studio::MainWindow w2;
    w2.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    QVERIFY(w2.openFile(path));
    QVERIFY(qAbs(w2.mechanismPanel()->form()->editor(key)->valueSi() - edited) < 1e-12);
  }

  void solvingBetaForATaskPutsThePeakThere() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::MechanismPanel* panel = w.mechanismPanel();
    QVERIFY(panel->preset().mechanism == "pulley");  // the default device
    auto* task =
        w.wearerPanel()->findChild<widgets::ParamEditor*>("task_angle_rad");  // the Task group
    task->setValue(110.0);
    QVERIFY(panel->solveBetaButton()->text().contains("110"));
    panel->solveBetaButton()->click();
    const double pata = radToDeg(w.document()->mechanismResult().metrics.peak.angle_rad);
    QVERIFY2(qAbs(pata - 110.0) < 0.1, qPrintable(QString::number(pata)));
    QVERIFY(w.document()->undoStack()->undoText().contains("110"));
    task->setValue(175.0);  // clamped to 170: beyond what beta reaches
    panel->solveBetaButton()->click();
    auto* message = panel->findChild<QLabel*>("mechanism_message");
    QVERIFY2(message->text().contains("91.6"),
             qPrintable(message->text()));  // names the reachable range
  }

  void theMotorisedLowLevelFollowsTheWearer() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::MechanismPanel* panel = w.mechanismPanel();
    auto* box = panel->findChild<QComboBox*>("preset");
    const int index = box->findData(QString("motorised_hit_sase"));
    QVERIFY(index >= 0);
    box->setCurrentIndex(index);
    auto* tau = panel->form()->editor("tau_low");
    QVERIFY(tau->isReadOnly());
    w.wearerPanel()->findChild<widgets::ParamEditor*>("mass_kg")->setValue(85.0);
    const double expected = calcAssistTarget(makeWearer({1.75, 85.0}));  // table III: 6.30
    QVERIFY(qAbs(tau->valueSi() - expected) < 1e-9);
    // Level 1 peaks at tau_d (seed 002 table III), within the 0.5 deg plot grid.
    QVERIFY(qAbs(w.document()->mechanismResult().metrics.peak.torque_Nm - expected) <
            0.01 * expected);
  }

  void theRangeOfMotionViewShowsTheChosenDesignBesideTheMeasuredRom() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    w.views()->setCurrentIndex(1);
    widgets::RomPanel* rom = w.romPanel();
    const QLineSeries* envelope = rom->plot()->curve("envelope");
    QVERIFY(envelope);
    QVERIFY(envelope->count() > 100);
    // Chosen design (phi 15 deg, d_v 80 mm, d_b 10 mm): 168.91 deg sagittal (core/rom test).
    const double sagittal = radToDeg(rom::calcRomRanges(rom->design(), {}).sagittal_max.angle_rad);
    QVERIFY(rom->summary()->text().contains(QString::number(sagittal, 'f', 1) + "°"));
    QVERIFY(rom->summary()->text().contains("164.5"));  // measured with HIT-POSE
    const QString before = rom->summary()->text();
    rom->form()->editor("phi_rad")->setValue(0.0);  // a smaller pitch shrinks the ROM
    QVERIFY(rom->summary()->text() != before);
    QVERIFY(rom::calcRomRanges(rom->design(), {}).sagittal_max.angle_rad <=
            degToRad(sagittal) + 1e-9);
  }

  void theGeneratorPanelShowsWhatOneStepOfEachEditorDoes() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::MechanismPanel* panel = w.mechanismPanel();
    const QString table = panel->sensitivityTable()->text();
    QVERIFY(panel->sensitivityTable()->isVisibleTo(panel));
    // alpha moves the PATA one degree per degree (eq. 4), beta the other way: the table shows
    // the core's derivatives times one editor step.
    const auto s = torque::calcSensitivities(panel->mechanism(), w.document()->mechanismValues());
    for (const auto& e : s) {
      const ParamMeta* m = findParam(panel->mechanism().params(), e.key);
      QVERIFY(m);
      QVERIFY(e.dpata_rad.has_value());
      const double per_step = radToDeg(*e.dpata_rad * m->step);
      const QString shown = QString::number(std::abs(per_step), 'f', 1);
      QVERIFY2(table.contains(QString::fromStdString(m->symbol)) && table.contains(shown),
               qPrintable(QString::fromStdString(m->key) + " " + shown + " in " + table));
      if (m->key == "alpha") QVERIFY(qAbs(per_step - 1.0) < 0.05);
      if (m->key == "beta") QVERIFY(qAbs(per_step + 0.5) < 0.05);
    }
    // An invalid set (an in-range value that breaks the geometry) has none: the table goes away.
    bool broken = false;
    for (const ParamMeta& m : panel->mechanism().params()) {
      for (double v : {m.min_value, m.max_value}) {
        torque::ParamValues p = panel->values();
        p[panel->mechanism().indexOf(m.key)] = v;
        if (panel->mechanism().findParamsProblem(p).empty()) continue;
        panel->form()->editor(m.key)->setValueSi(v);
        broken = true;
        break;
      }
      if (broken) break;
    }
    QVERIFY(broken);
    QVERIFY(!w.document()->mechanismResult().error.empty());
    QVERIFY(!panel->sensitivityTable()->isVisibleTo(panel));
  }

  void theRomViewShowsWhereTheChosenGeneratorGivesNoTorque() {
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::RomPanel* rom = w.romPanel();
    // The default pulley assists everywhere; the safety line sits at the wearer's elevation for
    // the exoskeleton's 170 deg.
    QVERIFY2(rom->summary()->text().contains("No torque from HIT-POSE pulley/wire generator"),
             qPrintable(rom->summary()->text()));
    QVERIFY(rom->summary()->text().contains("nowhere"));
    const rom::SafetyCheck safety =
        rom::calcSafetyCheck(rom->design(), rom::calcRomRanges(rom->design(), {}));
    const QLineSeries* line = rom->plot()->curve("safety");
    QVERIFY(line);
    QVERIFY(qAbs(line->at(0).y() - radToDeg(safety.wearer_limit_rad)) < 1e-9);
    QVERIFY(rom->summary()->text().contains(
        QString::number(radToDeg(safety.wearer_limit_rad), 'f', 1) + "°</b>"));
    // The spring-cam preset gives no torque from about 141.5 deg of the joint on.
    auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
    box->setCurrentIndex(box->findData(QString("spring_cam")));
    const auto& m = w.document()->mechanismResult();
    QVERIFY2(m.error.empty(), m.error.c_str());
    // The ROM view shows core/torque's zero zone (the summary's) at the wearer's elevation.
    QVERIFY(!m.metrics.zones.empty());
    const torque::Zone& last = m.metrics.zones.back();
    QCOMPARE(QString::fromStdString(last.kind), QString("zero"));
    const rom::ZeroTorqueZone at_wearer =
        rom::calcZoneAtWearer(rom->design(), last.from_rad, last.to_rad);
    const QString expected = QString("%1–%2°")
                                 .arg(radToDeg(at_wearer.wearer_from_rad), 0, 'f', 1)
                                 .arg(radToDeg(at_wearer.wearer_to_rad), 0, 'f', 1);
    QVERIFY2(rom->summary()->text().contains(
                 "No torque from Passive Bowden-cable exoskeleton, spring-cam"),
             qPrintable(rom->summary()->text()));
    QVERIFY2(rom->summary()->text().contains(expected),
             qPrintable(expected + " in " + rom->summary()->text()));
    QVERIFY(last.from_rad > degToRad(130.0));  // the published curve: zero from about 145 deg
  }

  void theRomDesignIsPartOfTheProjectWithUndoAndFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("rom.exoproj");
    QString error;
    {
      studio::MainWindow w;
      w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
      widgets::RomPanel* rom = w.romPanel();
      rom->form()->editor("dv_m")->setValue(100.0);  // mm
      QCOMPARE(w.document()->project().rom_design.dv_m, 0.100);
      QVERIFY(w.document()->isModified());
      QCOMPARE(w.document()->undoStack()->undoText(), QString("Change Vertical distance"));
      const QString edited = rom->summary()->text();
      w.document()->undoStack()->undo();  // the panel follows the document
      QCOMPARE(rom->design().dv_m, rom::RomDesign{}.dv_m);
      QVERIFY(rom->summary()->text() != edited);
      w.document()->undoStack()->redo();
      QCOMPARE(rom->design().dv_m, 0.100);
      QCOMPARE(rom->summary()->text(), edited);
      QVERIFY2(w.document()->save(path, &error), qPrintable(error));
    }
    studio::MainWindow w2;
    w2.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    QVERIFY(w2.openFile(path));
    QCOMPARE(w2.romPanel()->design().dv_m, 0.100);
    QCOMPARE(w2.romPanel()->form()->editor("dv_m")->value(), 100.0);
  }

  void aRomDesignThatCannotBeOpenedAgainIsNotSaved() {
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.exoproj");
    studio::MainWindow w;
    w.selectView("torque");  // the engineer's view (the fitting page hides the docks)
    widgets::RomPanel* rom = w.romPanel();
    // Lowest pitch and d_v, widest clearance: the clearance reaches the horizontal joint.
    rom->form()->editor("dv_m")->setValueSi(0.050);
    rom->form()->editor("phi_rad")->setValueSi(0.0);
    rom->form()->editor("db_m")->setValueSi(0.0);
    rom->form()->editor("arm_clearance_m")->setValueSi(0.060);
    bool invalid = false;
    try {
      rom::checkRomDesign(w.document()->project().rom_design);
    } catch (const InputError&) {
      invalid = true;
    }
    QVERIFY(invalid);  // 60 mm clearance against a joint 50 mm from the shoulder centre
    QVERIFY(rom->summary()->text().contains("arm_clearance_m"));
    QString error;
    QVERIFY(!w.document()->save(path, &error));
    QVERIFY2(error.contains("range-of-motion design"), qPrintable(error));
    QVERIFY(!QFile::exists(path));
  }
};

EXO_QTEST_MAIN(TestStudio)
#include "test_main_window.moc"
