// One rule in one place: the studio and exostudio-cli give the same answers for the same
// inputs (the motorised low level follows the wearer in both, the two export the same device
// file), and the studio's document keeps what its panels do not show. Each test drives the
// real window and the real CLI binary.

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "device_export.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/units.hpp"
#include "exo/project/project_file.hpp"
#include "exo/testing/run_program.hpp"
#include "exo/torque/motorised.hpp"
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

nlohmann::json cliJson(const std::vector<std::string>& args) {
  return testing::runProgramJson(EXOSTUDIO_CLI, args);
}

void choosePreset(studio::MainWindow& w, const QString& name) {
  auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
  box->setCurrentIndex(box->findData(name));
}

void setField(studio::MainWindow& w, const char* key, double display_value) {
  w.wearerPanel()->findChild<widgets::ParamEditor*>(key)->setValue(display_value);
}

// The issue's case through the real widgets: the motorised device, a 1.62 m, 58 kg wearer, a
// 110 deg task, "Set beta for the task". Returns the project's beta (rad).
double fitTheIssuesWearer(studio::MainWindow& w) {
  choosePreset(w, "motorised_hit_sase");
  setField(w, "height_m", 1.62);
  setField(w, "mass_kg", 58.0);
  setField(w, "task_angle_rad", 110.0);
  w.mechanismPanel()->solveBetaButton()->click();
  return w.document()->mechanismValues()[torque::motorised_param::kBeta];
}

std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

class TestOneRule : public QObject {
  Q_OBJECT
 private slots:
  void theMotorisedCurveForAWearerIsTheSameInTheCliAndTheStudio() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    setField(w, "height_m", 1.90);
    setField(w, "mass_kg", 100.0);
    const studio::MechanismResult& m = w.document()->mechanismResult();
    QVERIFY2(m.error.empty(), m.error.c_str());
    const nlohmann::json j = cliJson({"curve", "--preset", "motorised_hit_sase", "--height", "1.90",
                                      "--weight", "100", "--step-deg", "0.5", "--json"});
    QVERIFY(!j.is_null());
    const auto cli = j["curve"]["torque_Nm"].get<std::vector<double>>();
    QCOMPARE(cli.size(), m.torque_Nm.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < cli.size(); ++i)
      worst = std::max(worst, std::abs(cli[i] - m.torque_Nm[i]));
    // The same calls on the same values; JSON carries doubles exactly (17 digits).
    QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
    // tau_low is this wearer's in both, not the preset's 1.70 m / 70 kg one.
    const double tau_low = w.document()->mechanismValues()[torque::motorised_param::kTauLow];
    QVERIFY(std::abs(tau_low - calcAssistTarget(makeWearer({1.90, 100.0}))) < 1e-12);
    for (const auto& p : j["params"])
      if (p["key"] == "tau_low") QVERIFY(std::abs(p["value_si"].get<double>() - tau_low) < 1e-12);
    // The population of that setting too (the fitted wearer's tau_low).
    const nlohmann::json pop = cliJson({"population", "--preset", "motorised_hit_sase", "--height",
                                        "1.90", "--weight", "100", "--task-deg", "110", "--json"});
    QVERIFY(!pop.is_null());
    const torque::MotorisedMechanism mech;
    const torque::Curve at = mech.calcCurve(w.document()->mechanismValues(), {degToRad(110.0)});
    QVERIFY(std::abs(pop["assist_torque_Nm"].get<double>() - at.torque_Nm[0]) < 1e-12);
  }

  void solvingBetaForATaskGivesTheSameBetaInTheCliAndTheStudio() {
    studio::MainWindow w;
    const double studio_beta = radToDeg(fitTheIssuesWearer(w));
    const nlohmann::json j = cliJson({"solve-beta", "--preset", "motorised_hit_sase", "--task-deg",
                                      "110", "--height", "1.62", "--weight", "58", "--json"});
    QVERIFY(!j.is_null());
    QVERIFY2(
        std::abs(j["beta_deg"].get<double>() - studio_beta) < 1e-9,
        qPrintable(QString("cli %1, studio %2").arg(j["beta_deg"].get<double>()).arg(studio_beta)));
    QVERIFY2(std::abs(studio_beta - 6.39) < 0.01,
             qPrintable(QString::number(studio_beta)));  // the issue's figure
    // Without the wearer the CLI keeps the preset's reference wearer (and its 9.85 deg).
    const nlohmann::json ref =
        cliJson({"solve-beta", "--preset", "motorised_hit_sase", "--task-deg", "110", "--json"});
    QVERIFY(std::abs(ref["beta_deg"].get<double>() - 9.85) < 0.01);
  }

  void theSameInputsExportTheSameDeviceFileFromBothFrontEnds() {
    studio::MainWindow w;
    const double beta = fitTheIssuesWearer(w);
    QTemporaryDir dir;
    const QString keys = dir.filePath("keys"), from_studio = dir.filePath("studio.json"),
                  from_cli = dir.filePath("cli.json");
    const auto res = w.deviceExporter()->exportTo(from_studio, keys);
    QVERIFY2(res.written, qPrintable(res.message()));
    const testing::ProgramRun cli = testing::runProgram(
        EXOSTUDIO_CLI,
        {"export", "--height", "1.62", "--weight", "58", "--task-deg", "110", "--beta-deg",
         exact(radToDeg(beta)), "--key-dir", keys.toStdString(), "-o", from_cli.toStdString()});
    QVERIFY2(cli.exit_code == 0, cli.err.c_str());
    const nlohmann::json d =
        cliJson({"diff", from_studio.toStdString(), from_cli.toStdString(), "--json"});
    QVERIFY2(d["same_meaning"].get<bool>(), d.dump(2).c_str());
    QVERIFY(d["changes"].empty());
    // No creation time in the format: the bytes are the same.
    QCOMPARE(readFile(from_cli.toStdString()), readFile(from_studio.toStdString()));
    // The task angle is recorded in both.
    const nlohmann::json body = nlohmann::json::parse(readFile(from_studio.toStdString()));
    QVERIFY2(body.dump().find("task_angle_rad") != std::string::npos, body.dump().c_str());
    // Exporting again from the CLI keeps the old file as .previous and lists no change.
    const testing::ProgramRun again = testing::runProgram(
        EXOSTUDIO_CLI,
        {"export", "--height", "1.62", "--weight", "58", "--task-deg", "110", "--beta-deg",
         exact(radToDeg(beta)), "--key-dir", keys.toStdString(), "-o", from_cli.toStdString()});
    QVERIFY2(again.exit_code == 0, again.err.c_str());
    QVERIFY(QFile::exists(from_cli + ".previous"));
    QVERIFY2(again.out.find("Nothing changed by meaning") != std::string::npos, again.out.c_str());
  }

  void anUnstableLoopIsRefusedByTheCliExportToo() {
    QTemporaryDir dir;
    const std::string keys = dir.filePath("keys").toStdString();
    QCOMPARE(testing::runProgram(EXOSTUDIO_CLI, {"keygen", "--dir", keys}).exit_code, 0);
    const testing::ProgramRun r = testing::runProgram(
        EXOSTUDIO_CLI, {"export", "--height", "1.75", "--weight", "70", "--task-deg", "110",
                        "--set", "controller.kp_A_per_rad=50", "--key-dir", keys, "-o",
                        dir.filePath("u.json").toStdString()});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.find("unstable") != std::string::npos, r.err.c_str());
    QVERIFY(!QFile::exists(dir.filePath("u.json")));
  }

  void editingTheWearerKeepsTheProjectsNamedDeviceParts() {
    QTemporaryDir dir;
    const QString path = dir.filePath("parts.exoproj");
    project::Project p;
    p.task.device_masses = {{"cuff", 0.08, 0.13}, {"arm link", 0.12, 0.2}};
    project::writeProject(path.toStdString(), p);
    studio::MainWindow w;
    QVERIFY(w.openFile(path));
    setField(w, "height_m", 1.80);
    QCOMPARE(w.document()->undoStack()->undoText(), QString("Change Stature"));
    QString error;
    QVERIFY2(w.document()->save(path, &error), qPrintable(error));
    const project::Project back = project::readProject(path.toStdString());
    QCOMPARE(back.wearer.height_m, 1.80);
    QVERIFY(back.task.device_masses == p.task.device_masses);  // names and the second part kept
  }

  void theTaskAngleIsSavedWithTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("task.exoproj");
    {
      studio::MainWindow w;
      setField(w, "task_angle_rad", 105.0);
      QCOMPARE(w.document()->undoStack()->undoText(), QString("Change Task angle"));
      QString error;
      QVERIFY2(w.document()->save(path, &error), qPrintable(error));
    }
    studio::MainWindow w2;
    QVERIFY(w2.openFile(path));
    QVERIFY(qAbs(w2.document()->loadCase().task_angle_rad - degToRad(105.0)) < 1e-12);
    QCOMPARE(w2.wearerPanel()->findChild<widgets::ParamEditor*>("task_angle_rad")->value(), 105.0);
    QVERIFY(w2.mechanismPanel()->solveBetaButton()->text().contains("105"));
  }

  void aNegativeTorqueIsNotCalledZero() {
    // The pulley at beta = +20 deg pulls the arm down above about 167 deg.
    studio::MainWindow w;
    w.mechanismPanel()->form()->editor("beta")->setValue(20.0);
    const auto& zones = w.document()->mechanismResult().metrics.zones;
    QVERIFY(!zones.empty());
    QCOMPARE(QString::fromStdString(zones.back().kind), QString("negative"));
    QVERIFY(radToDeg(zones.back().from_rad) > 160.0);
    const QString summary = w.summaryLabel()->text();
    QVERIFY2(summary.contains("Pulls the arm down"), qPrintable(summary));
    QVERIFY2(w.romPanel()->summary()->text().contains("Pulls the arm down"),
             qPrintable(w.romPanel()->summary()->text()));
    // The CLI lists the same zone.
    const nlohmann::json j =
        cliJson({"curve", "--preset", "pulley_hit_pose", "--set", "beta=20", "--json"});
    QCOMPARE(QString::fromStdString(j["metrics"]["zones"].back()["kind"].get<std::string>()),
             QString("negative"));
    QVERIFY(std::abs(j["metrics"]["zones"].back()["from_deg"].get<double>() -
                     radToDeg(zones.back().from_rad)) < 1e-9);
  }

  void ctrlZInACommittedFieldUndoesTheEdit() {
    // With a field focused, Ctrl+Z after Enter is the studio's undo (the document goes back and
    // the field shows it); the spin box's own text undo only applies to uncommitted typing.
    studio::MainWindow w;
    w.show();
    QApplication::setActiveWindow(&w);
    QVERIFY(QTest::qWaitForWindowActive(&w));
    auto* stature = w.wearerPanel()->findChild<widgets::ParamEditor*>("height_m");
    stature->setFocus();
    stature->selectAll();
    QTest::keyClicks(stature, "1.80");
    QTest::keyClick(stature, Qt::Key_Return);
    QCOMPARE(w.document()->wearer().height_m, 1.80);
    QTest::keySequence(stature, QKeySequence(QKeySequence::Undo));  // Ctrl+Z
    QCOMPARE(w.document()->wearer().height_m, 1.75);
    QCOMPARE(stature->value(), 1.75);
    QTest::keySequence(stature, QKeySequence(QKeySequence::Redo));  // the platform's redo keys
    QCOMPARE(w.document()->wearer().height_m, 1.80);
  }

  void eachResultIsRecomputedOnlyWhenItsInputsChanged() {
    studio::MainWindow w;
    const auto& counts = w.document()->recomputeCounts();
    const auto before = counts;
    // A ROM design edit recomputes neither the load nor the curve.
    w.romPanel()->form()->editor("dv_m")->setValue(100.0);
    QCOMPARE(counts.load, before.load);
    QCOMPARE(counts.mechanism, before.mechanism);
    // A stature edit with the pulley: the curve's assist fraction is recomputed, but the pulley's
    // values did not change, so its sensitivities are not.
    setField(w, "height_m", 1.80);
    QCOMPARE(counts.load, before.load + 1);
    QCOMPARE(counts.sensitivities, before.sensitivities);
    QVERIFY(w.document()->versions().wearer > 0);
    // A mechanism edit: sensitivities once.
    w.mechanismPanel()->form()->editor("beta")->setValue(5.0);
    QCOMPARE(counts.sensitivities, before.sensitivities + 1);
  }
};

EXO_QTEST_MAIN(TestOneRule)
#include "test_one_rule.moc"
