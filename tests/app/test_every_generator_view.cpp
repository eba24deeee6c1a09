// Issue 21: the studio on a fourth torque generator that exists only for the tests
// (tests/support/exo/testing/test_generator: one folder, one registration) and a preset of it
// among the user's presets. Every view shows it or says what does not apply; the project with
// it saves and opens again; the device file is refused with the reason.

#include <QComboBox>
#include <QTemporaryDir>
#include <QTest>
#include <fstream>

#include "device_export.hpp"
#include "exo/testing/test_generator/test_generator.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/mechanism_view.hpp"
#include "exo/widgets/population_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

class TestEveryGeneratorView : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(data_.isValid());
    qputenv("EXOSTUDIO_USER_DATA", data_.path().toLocal8Bit());
    QDir(data_.path()).mkpath("presets");
    std::ofstream(data_.filePath("presets/test_torsion_spring.json").toStdString())
        << exo::testing::testGeneratorPreset();
    exo::testing::registerTestGenerator();
  }

  void everyViewTakesTheFourthGenerator() {
    studio::MainWindow w;
    w.resize(1366, 768);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* box = w.mechanismPanel()->findChild<QComboBox*>("preset");
    const int i = box->findData(QString("test_torsion_spring"));
    QVERIFY2(i >= 0, "the user's preset of the fourth generator is offered");
    box->setCurrentIndex(i);
    QCOMPARE(QString::fromStdString(w.document()->project().mechanism->id),
             QString(exo::testing::kTestGeneratorId));
    QCOMPARE(QString::fromStdString(w.document()->mechanismResult().error), QString());
    for (const QString& view : studio::MainWindow::viewNames()) {
      QVERIFY(w.selectView(view));
      QTest::qWait(1);
    }
    w.selectView("torque");
    QVERIFY(w.plot()->curveIds().contains("assist"));
    QVERIFY(w.mechanismView()->drawing().invalid_reason.find("no drawing") != std::string::npos);
    QVERIFY(w.populationPanel()->result());
    QVERIFY(!w.controllerPanel()->applies());
    // The device file: refused, with the reason, nothing written.
    QTemporaryDir out;
    const studio::DeviceExportResult r =
        w.deviceExporter()->exportTo(out.filePath("d.json"), out.filePath("keys"));
    QVERIFY(!r.written);
    QVERIFY2(r.reasons.join(" ").contains("test_torsion"), qPrintable(r.reasons.join(" ")));
    QVERIFY(!QFile::exists(out.filePath("d.json")));
    // Saved and opened again: the same generator and values.
    QString error;
    QVERIFY2(w.document()->save(out.filePath("p.exoproj"), &error), qPrintable(error));
    const auto before = w.document()->project();
    studio::MainWindow again;
    QVERIFY2(again.openFile(out.filePath("p.exoproj")), qPrintable(again.lastError()));
    QVERIFY(again.document()->project() == before);
  }

 private:
  QTemporaryDir data_;
};

EXO_QTEST_MAIN(TestEveryGeneratorView)
#include "test_every_generator_view.moc"
