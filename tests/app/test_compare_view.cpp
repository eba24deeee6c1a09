// Issue 11, "compare": this project beside another project file, a preset and a device file;
// the differences by meaning, and one click to take a value across (one undo step).

#include <QComboBox>
#include <QLineSeries>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>

#include "device_export.hpp"
#include "exo/common/atomic_file.hpp"
#include "exo/common/units.hpp"
#include "exo/project/project_file.hpp"
#include "exo/widgets/compare_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "main_window.hpp"
#include "qt_test_main.hpp"
#include "studio_document.hpp"

using namespace exo;

namespace {
int rowOf(const widgets::ComparePanel& panel, const std::string& path) {
  for (std::size_t i = 0; i < panel.changes().size(); ++i)
    if (panel.changes()[i].change.path == path) return static_cast<int>(i);
  return -1;
}
}  // namespace

class TestCompareView : public QObject {
  Q_OBJECT
 private slots:
  void twoProjectFilesShowTheirDiffAndAValueIsTakenAcross() {
    QTemporaryDir dir;
    const QString a = dir.filePath("a.exoproj"), b = dir.filePath("b.exoproj");
    studio::MainWindow w;
    QVERIFY(w.selectView("compare"));
    w.resize(1366, 768);
    w.show();
    QString error;
    QVERIFY2(w.document()->save(a, &error), qPrintable(error));
    project::Project other = w.document()->project();
    other.wearer.height_m = 1.62;
    other.mechanism->params["beta"] = degToRad(5.0);
    writeFileAtomic(b.toStdString(), project::formatProject(other));

    widgets::ComparePanel* panel = w.comparePanel();
    QVERIFY2(panel->openOther(b), qPrintable(panel->message()));
    QCOMPARE(panel->otherName(), QString("b.exoproj"));
    QCOMPARE(panel->changes().size(), std::size_t{2});
    const int height = rowOf(*panel, "wearer.height_m");
    QVERIFY(height >= 0);
    QVERIFY(rowOf(*panel, "mechanism.params.beta") >= 0);
    // What the table shows: the label and each side's value in its display unit.
    QTableWidget* diff = panel->diffTable();
    QCOMPARE(diff->rowCount(), 2);
    QCOMPARE(diff->item(height, 0)->text(), QString("Stature (H)"));
    QVERIFY2(diff->item(height, 1)->text().contains("1.75"),
             qPrintable(diff->item(height, 1)->text()));
    QVERIFY2(diff->item(height, 2)->text().contains("1.62"),
             qPrintable(diff->item(height, 2)->text()));
    // Both sides' curves overlaid; the other's metrics in the second column.
    QVERIFY(panel->plot()->curve("load_other"));
    QVERIFY(panel->plot()->curve("assist_other"));
    QVERIFY(panel->plot()->curve("load")->points() != panel->plot()->curve("load_other")->points());
    QCOMPARE(panel->metricsTable()->horizontalHeaderItem(1)->text(), QString("b.exoproj"));
    QVERIFY(panel->metricsTable()->item(0, 1)->text().contains("N·m"));

    // One click: the stature comes across as one undo step, and the diff loses that row.
    const int steps = w.document()->undoStack()->count();
    auto* take = qobject_cast<QPushButton*>(diff->cellWidget(height, 3));
    QVERIFY(take);
    QTest::mouseClick(take, Qt::LeftButton);
    QCOMPARE(w.document()->wearer().height_m, 1.62);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    QVERIFY2(w.document()->undoStack()->undoText().contains("Stature"),
             qPrintable(w.document()->undoStack()->undoText()));
    QCOMPARE(panel->changes().size(), std::size_t{1});
    QCOMPARE(rowOf(*panel, "wearer.height_m"), -1);
    QCOMPARE(w.document()->mechanismValues()[6], 0.0);  // beta (params order) was not taken
    // Undo puts it back, and the row returns.
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->wearer().height_m, 1.75);
    QCOMPARE(panel->changes().size(), std::size_t{2});
  }

  void aPresetAndADeviceFileCompareToo() {
    QTemporaryDir dir;
    studio::MainWindow w;
    w.selectView("compare");
    widgets::ComparePanel* panel = w.comparePanel();
    // A preset on this wearer: another mechanism is one change, the whole generator.
    QVERIFY(panel->compareWithPreset("spring_cam"));
    QCOMPARE(panel->changes().size(), std::size_t{1});
    QCOMPARE(panel->changes()[0].change.path, std::string("mechanism"));
    // The studio's own export of the motorised device for another wearer.
    studio::MainWindow maker;
    auto* box = maker.mechanismPanel()->findChild<QComboBox*>("preset");
    box->setCurrentIndex(box->findData("motorised_hit_sase"));
    maker.wearerPanel()->findChild<widgets::ParamEditor*>("height_m")->setValue(1.62);
    const QString device = dir.filePath("device.json");
    const auto res = maker.deviceExporter()->exportTo(device, dir.filePath("keys"));
    QVERIFY2(res.written, qPrintable(res.message()));
    QVERIFY2(panel->openOther(device), qPrintable(panel->message()));
    QCOMPARE(panel->otherName(), QString("device file device.json"));
    QVERIFY(rowOf(*panel, "wearer.height_m") >= 0);
    QVERIFY(rowOf(*panel, "mechanism") >= 0);  // the device's generator kind
    panel->takeChange(rowOf(*panel, "mechanism"));
    QCOMPARE(w.document()->project().mechanism->preset, std::string("motorised_hit_sase"));
    // A file that is neither: named, with both readers' reasons, and nothing changes.
    const QString junk = dir.filePath("junk.exoproj");
    writeFileAtomic(junk.toStdString(), "not json");
    QVERIFY(!panel->openOther(junk));
    QVERIFY2(panel->message().contains("junk.exoproj"), qPrintable(panel->message()));
    QCOMPARE(panel->otherName(), QString("device file device.json"));
  }
};

EXO_QTEST_MAIN(TestCompareView)
#include "test_compare_view.moc"
