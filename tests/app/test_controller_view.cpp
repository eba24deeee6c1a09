// The controller view and File > Export device configuration, driven through the real window
// and widgets: the plots carry core/control's preview of the default scenario, an unstable gain
// set shows the core's reason and no series, a passive project says how to select the motorised
// generator, and the export writes a file that core/config's reader (and the device program)
// verifies, or refuses an unsafe project with every reason and no file.
//
// HOME and XDG_DATA_HOME point at a temporary directory (and test-mode standard paths are on,
// qt_test_main.hpp), so the studio's key pair is never created in the real home.

#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineSeries>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "device_export.hpp"
#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/units.hpp"
#include "exo/common/version.hpp"
#include "exo/config/build_config.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/key_files.hpp"
#include "exo/config/validate.hpp"
#include "exo/control/position_loop.hpp"
#include "exo/project/device_export.hpp"
#include "exo/project/device_project.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {

// One preview of the 420 s default scenario takes about a second here; allow for a loaded
// 2-core machine and the sanitizer build.
constexpr int kRunTimeout_ms = 120000;

const torque::Preset* findPreset(const studio::StudioDocument& doc, const std::string& name) {
  for (const auto& p : doc.presets())
    if (p.name == name) return &p;
  return nullptr;
}

// Switches the window's project to a preset (as the mechanism panel's combo box does).
void choosePreset(studio::MainWindow& w, const std::string& name) {
  const torque::Preset* p = findPreset(*w.document(), name);
  QVERIFY2(p, name.c_str());
  w.document()->edit(w.document()->withMechanism(*p, p->params), "preset");
}

bool waitForRun(widgets::ControllerPanel* c) {
  return QTest::qWaitFor([c] { return !c->busy(); }, kRunTimeout_ms);
}

// The y value of `s` at the first point with x >= t.
double yAt(const QLineSeries* s, double t) {
  for (const QPointF& p : s->points())
    if (p.x() >= t) return p.y();
  return s->points().back().y();
}

}  // namespace

class TestControllerView : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(home_.isValid());
    qputenv("HOME", home_.path().toUtf8());
    qputenv("XDG_DATA_HOME", (home_.path() + "/share").toUtf8());
    qputenv("XDG_CONFIG_HOME", (home_.path() + "/config").toUtf8());
  }

  void aPassiveProjectSaysHowToSelectTheMotorisedGenerator() {
    studio::MainWindow w;  // default project: the HIT-POSE pulley
    auto* c = w.controllerPanel();
    QVERIFY(!c->applies());
    QVERIFY(!c->busy());
    QVERIFY(c->message()->text().contains("applies to the motorised generator"));
    QVERIFY(c->message()->text().contains("motorised_hit_sase"));
    QVERIFY(c->message()->text().contains("pulley"));
    QVERIFY(!c->armPlot()->curve("arm"));
    QVERIFY(!c->nutPlot()->curve("actual"));
    QVERIFY(!c->outcome());
  }

  void theMotorisedProjectPlotsTheCorePreview() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    auto* c = w.controllerPanel();
    QVERIFY(c->applies());
    QVERIFY(waitForRun(c));
    QVERIFY(c->outcome());
    QVERIFY2(c->outcome()->error.empty(), c->outcome()->error.c_str());
    const control::PreviewResult& r = *c->outcome()->result;
    const control::PreviewSeries& s = r.series;

    // Every plot carries the core's series, point for point (20 Hz over 420 s).
    QVERIFY(s.time_s.size() > 8000);
    const QLineSeries* arm = c->armPlot()->curve("arm");
    const QLineSeries* actual = c->nutPlot()->curve("actual");
    const QLineSeries* target = c->nutPlot()->curve("target");
    const QLineSeries* assist = c->torquePlot()->curve("assist");
    const QLineSeries* current = c->powerPlot()->curve("current");
    const QLineSeries* power = c->powerPlot()->curve("power");
    for (const QLineSeries* x : {arm, actual, target, assist, current, power}) {
      QVERIFY(x);
      QCOMPARE(static_cast<std::size_t>(x->count()), s.time_s.size());
    }
    const std::size_t mid = s.time_s.size() / 2;
    QCOMPARE(actual->at(static_cast<int>(mid)).y(), s.nut_travel_m[mid] * 1e3);
    QCOMPARE(arm->at(static_cast<int>(mid)).y(), radToDeg(s.arm_rad[mid]));
    QCOMPARE(assist->at(static_cast<int>(mid)).y(), s.assist_torque_Nm[mid]);

    // The PATA is captured while the arm is held at 110 deg (+-1.5 deg tremor, paper script):
    // the window mean lies within the tremor amplitude.
    QVERIFY(r.captured_pata_rad);
    const QLineSeries* pata = c->armPlot()->curve("pata");
    QVERIFY(pata);
    QVERIFY(std::abs(pata->at(0).y() - 110.0) < 1.5);
    QCOMPARE(pata->at(0).x(), *r.capture_time_s);

    // Each level step moves the nut +6 mm: read off the plotted "actual" series at the press and
    // after the transition settled. Tolerance 0.01 mm: the settle band is 10 encoder counts =
    // 10 / (4096 x 333) mm = 7e-6 mm; the rest is the output sampling after settling.
    int steps = 0;
    for (const control::Transition& t : r.transitions) {
      if (t.kind != "switch" || t.to_mode != t.from_mode + 1 || t.from_mode < 1) continue;
      QVERIFY2(t.reached, t.ended.c_str());
      const double step_mm = yAt(actual, t.reached_s + 0.5) - yAt(actual, t.start_s);
      QVERIFY2(std::abs(step_mm - torque::kLevelStep_m * 1e3) < 0.01,
               qPrintable(QString::number(step_mm)));
      ++steps;
    }
    QCOMPARE(steps, 2);  // 1 -> 2 and 2 -> 3

    // Free mode gives zero assist: before the first switch (t < 5 s) and after the last move
    // back to 0 settled, every plotted torque sample is exactly 0 (slack wire).
    const control::Transition& last = r.transitions.back();
    QCOMPARE(last.to_mode, 0);
    QVERIFY(last.reached);
    int free_samples = 0;
    for (const QPointF& p : assist->points())
      if (p.x() < 5.0 || p.x() > last.reached_s) {
        QCOMPARE(p.y(), 0.0);
        ++free_samples;
      }
    QVERIFY(free_samples > 100);
    // ... and at level 3 it is positive.
    QVERIFY(*std::max_element(s.assist_torque_Nm.begin(), s.assist_torque_Nm.end()) >
            r.target_torque_Nm);

    // The summary sets the figures beside seed 002's.
    const QString sum = c->summary()->text();
    const control::PaperComparison& pc = c->outcome()->paper;
    QCOMPARE(pc.level_steps, 2);
    QVERIFY(sum.contains(QString("%1 mm").arg(pc.mean_step_m * 1e3, 0, 'f', 3)));
    QVERIFY(sum.contains("+6 mm"));
    QVERIFY(sum.contains(QString("%1 W").arg(pc.mean_step_power_W, 0, 'f', 2)));
    QVERIFY(sum.contains("1.2 W"));
    QVERIFY(sum.contains("74 ± 37 ms"));
    QVERIFY(sum.contains(QString("%1 h").arg(r.battery_life_h, 0, 'f', 1)));
    QVERIFY(sum.contains("81.6 Wh"));
    QVERIFY(sum.contains("stable"));
  }

  void anUnstableGainShowsTheCoresReasonAndNoSeries() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    auto* c = w.controllerPanel();
    QVERIFY(waitForRun(c));
    QVERIFY(c->nutPlot()->curve("actual"));
    auto* kp = c->loopForm()->editor("kp_A_per_rad");
    QVERIFY(kp);
    kp->setValue(-2.0);  // A/rad; a negative proportional gain pushes away from the target
    QVERIFY(waitForRun(c));
    const control::StabilityReport expected = control::calcLoopStability(c->drive(), c->loop());
    QVERIFY(!expected.stable);
    QVERIFY(c->outcome());
    QVERIFY(!c->outcome()->result);
    const QString msg = c->message()->text();
    QVERIFY(msg.contains("unstable"));
    QVERIFY2(msg.contains(QString::fromStdString(expected.summary).toHtmlEscaped()),
             qPrintable(msg));
    QVERIFY(!c->armPlot()->curve("arm"));
    QVERIFY(!c->nutPlot()->curve("actual"));
    QVERIFY(!c->torquePlot()->curve("assist"));
    QVERIFY(!c->powerPlot()->curve("current"));

    // Exporting with those gains is refused with the same reason.
    QTemporaryDir dir;
    const QString path = dir.filePath("unstable.json");
    const auto res = w.deviceExporter()->exportTo(path, dir.filePath("keys"));
    QVERIFY(!res.written);
    QVERIFY(res.message().contains("unstable"));
    QVERIFY(!QFile::exists(path));

    // Back to a stable gain: the plots return.
    kp->setValue(control::defaultLoopParams().kp_A_per_rad);
    QVERIFY(waitForRun(c));
    QVERIFY(c->nutPlot()->curve("actual"));
  }

  void itRecomputesWhenTheWearerOrTheMechanismChanges() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    auto* c = w.controllerPanel();
    QVERIFY(waitForRun(c));
    const double tau70 = c->outcome()->result->target_torque_Nm;
    QVERIFY(std::abs(tau70 - calcAssistTarget(makeWearer({1.75, 70.0}))) < 1e-12);
    // A heavier wearer: the low level follows 0.5 tau_load(90 deg) of the new wearer.
    project::Project p = w.document()->project();
    p.wearer.mass_kg = 85.0;
    w.document()->edit(p, "mass");
    QVERIFY(c->busy());
    QVERIFY(waitForRun(c));
    const double tau85 = calcAssistTarget(makeWearer({1.75, 85.0}));
    QVERIFY(std::abs(c->outcome()->result->target_torque_Nm - tau85) < 1e-12);
    QVERIFY(std::abs(c->torquePlot()->curve("tau_d")->at(0).y() - tau85) < 1e-12);
    // A mechanism edit reaches the run too: a stiffer spring group needs other nut travels.
    const std::vector<double> before = c->outcome()->result->series.nut_travel_m;
    const torque::Preset* preset = w.document()->currentPreset();
    torque::ParamValues v = w.document()->mechanismValues();
    v[torque::motorised_param::kK] *= 1.2;
    w.document()->edit(w.document()->withMechanism(*preset, v), "K");
    QVERIFY(c->busy());
    QVERIFY(waitForRun(c));
    QVERIFY(c->outcome()->result->series.nut_travel_m != before);
    // The tool of the load case reaches it: the wearer's shoulder effort carries the tool
    // (D-CONTROL-16).
    const double effort_before = c->outcome()->result->effort.unassisted_rms_Nm;
    p = w.document()->project();
    p.task.tool_mass_kg = 0.5;
    w.document()->edit(p, "tool");
    QVERIFY(c->busy());
    QVERIFY(waitForRun(c));
    QVERIFY(c->outcome()->result->effort.unassisted_rms_Nm > effort_before);
    // An unrelated edit (the task angle, which the preview does not use) does not rerun it.
    p = w.document()->project();
    p.task.task_angle_rad = degToRad(115.0);
    w.document()->edit(p, "task");
    QVERIFY(!c->busy());
  }

  // Issue 11: the preview is long work with a progress bar and Cancel (D-TASK-5).
  void thePreviewShowsProgressAndCancelStopsIt() {
    studio::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(w.selectView("controller"));
    choosePreset(w, "motorised_hit_sase");
    auto* c = w.controllerPanel();
    QVERIFY(c->busy());
    QVERIFY(c->task()->isVisible());
    QVERIFY(c->task()->cancelButton()->isEnabled());
    // The bar moves while it runs (the run reports every 1024 control periods).
    QVERIFY(QTest::qWaitFor([c] { return c->task()->fraction() > 0.0 || !c->busy(); }, 60000));
    QVERIFY2(c->busy(), "the run ended before it could be cancelled");
    QTest::mouseClick(c->task()->cancelButton(), Qt::LeftButton);
    QVERIFY(waitForRun(c));
    QVERIFY(!c->outcome());
    QVERIFY(!c->nutPlot()->curve("actual"));
    QVERIFY2(c->message()->text().contains("Cancelled"), qPrintable(c->message()->text()));
    QVERIFY(!c->task()->isVisible());
    // "Run it again": the same settings run to the end.
    emit c->message()->linkActivated("run");
    QVERIFY(c->busy());
    QVERIFY(waitForRun(c));
    QVERIFY(c->outcome() && c->outcome()->result);
    QVERIFY(c->nutPlot()->curve("actual"));
    // An edit during a run cancels it and shows the new settings' run, not the old one's.
    auto* kp = c->loopForm()->editor("kp_A_per_rad");
    const double kp0 = kp->valueSi();
    kp->setValue(kp0 * 0.9);
    QVERIFY(c->busy());
    kp->setValue(kp0 * 0.8);
    QVERIFY(waitForRun(c));
    QVERIFY(c->outcome() && c->outcome()->result);
    QVERIFY(std::abs(c->loop().kp_A_per_rad - kp0) > 0.1 * kp0);
    // The shown run is of the latest gains: its stability report is theirs.
    QCOMPARE(QString::fromStdString(c->outcome()->stability.summary),
             QString::fromStdString(control::calcLoopStability(c->drive(), c->loop()).summary));
  }

  void exportWritesAFileTheReaderAndTheDeviceVerify() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    auto* c = w.controllerPanel();
    QVERIFY(waitForRun(c));
    QTemporaryDir dir;
    const QString path = dir.filePath("device.json");
    const QString keys = dir.filePath("keys");
    const auto res = w.deviceExporter()->exportTo(path, keys);
    QVERIFY2(res.written, qPrintable(res.message()));
    QVERIFY(res.key_created);
    QCOMPARE(res.device_kind, QString("semi_active"));
    // The secret key is private (0600), the public key is where the message says.
    const auto perms =
        std::filesystem::status((keys + "/device-signing.key").toStdString()).permissions();
    QCOMPARE(perms & std::filesystem::perms::all,
             std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    QVERIFY(res.message().contains(res.public_key_path));
    QVERIFY(QFileInfo::exists(res.public_key_path));
    // The status bar names the file and its SHA-256.
    QVERIFY(w.statusBar()->currentMessage().contains("device.json"));
    QVERIFY(w.statusBar()->currentMessage().contains(res.sha256));
    QVERIFY(w.deviceExporter()->lastDialog());
    QVERIFY(!w.deviceExporter()->lastDialog()->isModal());

    // core's reader: signature with the installed public key, checksum, validation.
    const config::PublicKey pub = config::loadPublicKey(res.public_key_path.toStdString());
    config::ReadOptions opt;
    opt.public_key = &pub;
    const config::ReadResult back = config::readConfigFile(path.toStdString(), opt);
    QVERIFY2(back.ok(), back.messages.empty() ? "" : back.messages.front().c_str());
    QVERIFY(back.signature_checked);
    QCOMPARE(QString::fromStdString(back.sha256), res.sha256);
    const config::DeviceConfig& cfg = *back.config;
    QCOMPARE(cfg.levels.size(), std::size_t{3});
    // Levels 6 mm apart, as the controller view's nut plot shows them.
    QVERIFY(std::abs(cfg.levels[1].nut_travel_m - cfg.levels[0].nut_travel_m -
                     torque::kLevelStep_m) < 1e-9);
    // The file carries the gains the view previews (D-STUDIO-CONTROL-2).
    // Reals are stored with 9 significant digits (canonical_json.hpp): relative 1e-8.
    auto same = [](double file, double view) {
      return std::abs(file - view) <= 1e-8 * std::abs(view);
    };
    QVERIFY(same(cfg.controller->kp_A_per_rad, c->loop().kp_A_per_rad));
    QVERIFY(same(cfg.controller->ki_A_per_rad_s, c->loop().ki_A_per_rad_s));
    QVERIFY(same(cfg.controller->kd_A_s_per_rad, c->loop().kd_A_s_per_rad));
    QVERIFY(same(cfg.controller->acceleration_ff_A_s2_per_rad, c->loop().ka_A_s2_per_rad));
    QVERIFY(same(cfg.controller->control_rate_Hz, c->loop().rate_Hz));
    QVERIFY(same(cfg.controller->current_limit_A, c->drive().max_current_A));
    // The rail angle is the project's beta.
    const double beta = w.document()->mechanismValues()[torque::motorised_param::kBeta];
    QVERIFY(std::abs(cfg.pata->beta_rad - beta) < 1e-9);

    // A second export reuses the key pair.
    const auto again = w.deviceExporter()->exportTo(dir.filePath("device2.json"), keys);
    QVERIFY(again.written);
    QVERIFY(!again.key_created);
    QCOMPARE(again.key_id, res.key_id);

#ifdef EXOSTUDIO_DEVICE_CHECK
    // The device side accepts it (exit 0) and refuses it with another key (exit 9).
    QProcess check;
    check.start(EXOSTUDIO_DEVICE_CHECK, {path, "--pubkey", res.public_key_path});
    QVERIFY(check.waitForFinished(30000));
    QCOMPARE(check.exitCode(), 0);
    const config::KeyPaths other = config::keyPathsIn(dir.filePath("other").toStdString());
    config::writeKeyPair(other, config::generateKeyPair(), false);
    check.start(EXOSTUDIO_DEVICE_CHECK,
                {path, "--pubkey", QString::fromStdString(other.public_path)});
    QVERIFY(check.waitForFinished(30000));
    QCOMPARE(check.exitCode(), static_cast<int>(config::ReadStatus::BadSignature));
#endif
  }

  void theDefaultKeyPairIsTheCommandLinesKeyPair() {
    studio::MainWindow w;  // the pulley: its settings sheet
    QTemporaryDir dir;
    const QString path = dir.filePath("sheet.json");
    const auto res = w.deviceExporter()->exportTo(path);
    QVERIFY2(res.written, qPrintable(res.message()));
    QCOMPARE(res.device_kind, QString("passive_pulley"));
    QVERIFY(res.public_key_path.startsWith(home_.path()));
    QVERIFY(res.public_key_path.startsWith(studio::studioKeyDir()));
    // exostudio-cli keygen/export use the same files (core's default key directory).
    QCOMPARE(res.public_key_path.toStdString(), config::keyPathsIn("").public_path);
    const config::PublicKey pub = config::loadPublicKey(res.public_key_path.toStdString());
    config::ReadOptions opt;
    opt.public_key = &pub;
    const config::ReadResult back = config::readConfigFile(path.toStdString(), opt);
    QVERIFY(back.ok());
    QVERIFY(back.config->settings);
    QCOMPARE(*back.config->settings->beta_slot,
             config::betaSlotForBeta(*back.config->settings->beta_rad));
  }

  void theSettingsArePartOfTheProjectWithUndoAndFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("gains.exoproj");
    double edited = 0.0;
    {
      studio::MainWindow w;  // the settings are kept whichever generator is chosen
      auto* kp = w.controllerPanel()->loopForm()->editor("kp_A_per_rad");
      QVERIFY(kp);
      const double before = kp->valueSi();
      kp->setValueSi(before * 1.25);
      edited = kp->valueSi();
      QCOMPARE(w.document()->project().controller.at("kp_A_per_rad"), edited);
      QVERIFY(w.document()->undoStack()->undoText().contains("Proportional gain"));
      w.document()->undoStack()->undo();  // the form follows the document
      QCOMPARE(kp->valueSi(), before);
      QCOMPARE(w.controllerPanel()->loop().kp_A_per_rad, before);
      w.document()->undoStack()->redo();
      QCOMPARE(w.controllerPanel()->loop().kp_A_per_rad, edited);
      QString error;
      QVERIFY2(w.document()->save(path, &error), qPrintable(error));
    }
    studio::MainWindow w2;
    QVERIFY(w2.openFile(path));
    QCOMPARE(w2.controllerPanel()->loop().kp_A_per_rad, edited);
  }

  void overwritingAFileKeepsItAndListsTheChangesByMeaning() {
    studio::MainWindow w;  // the pulley: its settings sheet, quick to export
    QTemporaryDir dir;
    const QString path = dir.filePath("sheet.json"), keys = dir.filePath("keys");
    const auto first = w.deviceExporter()->exportTo(path, keys);
    QVERIFY2(first.written, qPrintable(first.message()));
    QVERIFY(first.previous_path.isEmpty());
    const std::string first_bytes = readFile(path.toStdString());
    // The same project again: the old file is kept, nothing changed by meaning.
    const auto same = w.deviceExporter()->exportTo(path, keys);
    QVERIFY(same.written);
    QCOMPARE(same.previous_path, path + ".previous");
    QCOMPARE(readFile(same.previous_path.toStdString()), first_bytes);
    QVERIFY(same.changes.isEmpty());
    QVERIFY(same.message().contains("Nothing changed by meaning"));
    // Another pretension: the diff names the field, old and new value.
    auto* li = w.mechanismPanel()->form()->editor("li");
    li->setValue(li->value() + 5.0);  // mm
    const auto changed = w.deviceExporter()->exportTo(path, keys);
    QVERIFY2(changed.written, qPrintable(changed.message()));
    QCOMPARE(readFile(changed.previous_path.toStdString()), first_bytes);
    QVERIFY2(!changed.changes.isEmpty(), qPrintable(changed.message()));
    QVERIFY2(changed.changes.join("\n").contains("pretension"),
             qPrintable(changed.changes.join("\n")));
    QVERIFY(w.deviceExporter()->lastDialog()->informativeText().contains(changed.changes.front()));
    // A file that was no configuration: kept all the same, and said so.
    writeFileAtomic(path.toStdString(), "not a device file");
    const auto over_junk = w.deviceExporter()->exportTo(path, keys);
    QVERIFY(over_junk.written);
    QVERIFY(over_junk.replaced_unreadable);
    QCOMPARE(readFile(over_junk.previous_path.toStdString()), std::string("not a device file"));
  }

  void anUnsafeProjectIsRefusedWithEveryReasonAndNoFile() {
    studio::MainWindow w;
    choosePreset(w, "motorised_hit_sase");
    // A small wearer (1.20 m, 30 kg: tau_load(90) = 3.03 N m): the high level adds two 6 mm
    // steps to tau_d = 1.51 N m and gives 3.10 N m, more than the arm's own load, which
    // core/config refuses (limits.max_load_fraction = 100 %: it would push the arm up).
    project::Project p = w.document()->project();
    p.wearer.mass_kg = 30.0;
    p.wearer.height_m = 1.2;
    w.document()->edit(p, "heavy wearer");
    // What core/config refuses for this project, computed the same way as the export.
    const project::ExportRequest e =
        project::exportInputsOf(w.document()->project(), *w.document()->currentPreset());
    const auto built = project::buildDeviceConfig(e.inputs, e.wearer, e.rail, false, kVersion);
    const std::vector<std::string> reasons = config::validateConfig(built.config);
    QVERIFY(!reasons.empty());
    QVERIFY(reasons.front().find("max_load_fraction") != std::string::npos);

    QTemporaryDir dir;
    const QString path = dir.filePath("unsafe.json");
    const auto res = w.deviceExporter()->exportTo(path, dir.filePath("keys"));
    QVERIFY(!res.written);
    QVERIFY(!QFile::exists(path));
    QCOMPARE(static_cast<std::size_t>(res.reasons.size()), reasons.size());
    QMessageBox* box = w.deviceExporter()->lastDialog();
    QVERIFY(box);
    QVERIFY(!box->isModal());
    QVERIFY(box->windowTitle().contains("refused"));
    for (const auto& r : reasons)
      QVERIFY2(box->informativeText().contains(QString::fromStdString(r)), r.c_str());
    QVERIFY(w.statusBar()->currentMessage().contains("refused"));
    QVERIFY(!QFileInfo::exists(dir.filePath("keys")));  // nothing was signed, no key was made
  }

 private:
  QTemporaryDir home_;
};

EXO_QTEST_MAIN(TestControllerView)
#include "test_controller_view.moc"
