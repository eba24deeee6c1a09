// The main window's menu bar: File, Edit, View (view_menu.hpp) and Help.

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTabWidget>
#include <QUndoStack>

#include "device_export.hpp"
#include "exo/common/version.hpp"
#include "exo/widgets/plot_export.hpp"
#include "fit_page.hpp"
#include "main_window.hpp"
#include "recent_files.hpp"
#include "studio_document.hpp"
#include "view_menu.hpp"

namespace exo::studio {

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New"), QKeySequence::New, this, [this] {
    if (confirmDiscard()) doc_->reset();
  });
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
    if (!confirmDiscard()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                      tr("Exo Studio projects (*.exoproj)"));
    if (!path.isEmpty()) openFile(path);
  });
  auto* recent = file->addMenu(tr("Open &Recent"));
  recent->setObjectName("recent_menu");
  connect(recent, &QMenu::aboutToShow, this, [this, recent] {
    recent->clear();
    const QStringList paths = RecentFiles::list();
    for (int i = 0; i < paths.size(); ++i) {
      QAction* a = recent->addAction(tr("&%1 %2").arg(i + 1).arg(QFileInfo(paths[i]).fileName()),
                                     this, [this, path = paths[i]] { openRecent(path); });
      a->setData(paths[i]);
      a->setToolTip(paths[i]);
      a->setStatusTip(paths[i]);
    }
    if (paths.isEmpty()) recent->addAction(tr("No recent projects"))->setEnabled(false);
    recent->addSeparator();
    recent->addAction(tr("Clear the list"), this, [] { RecentFiles::clear(); })
        ->setEnabled(!paths.isEmpty());
  });
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { save(); });
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] { saveAs(); });
  file->addSeparator();
  file->addAction(tr("&Export device configuration…"), QKeySequence(tr("Ctrl+E")), this,
                  [this] { exporter_->exportInteractively(); });
  file->addAction(tr("&Print fitting report…"), QKeySequence::Print, this, [this] {
    selectView("fit");  // the report is the fitting page's: the user sees what is printed
    fit_page_->printInteractively();
  });
  auto* view_export = file->addMenu(tr("Export this &view"));  // each view's plot and its data
  view_export->setObjectName("export_view_menu");
  view_export->addAction(tr("Plot as PNG/SVG/PDF…"), QKeySequence(tr("Ctrl+Shift+E")), this,
                         [this] {
                           if (auto* e = widgets::PlotExporter::find(tabs_->currentWidget()))
                             e->exportPlotInteractively();
                         });
  view_export->addAction(tr("Data as CSV…"), QKeySequence(tr("Ctrl+Shift+D")), this, [this] {
    if (auto* e = widgets::PlotExporter::find(tabs_->currentWidget())) e->exportDataInteractively();
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts(QKeySequence::Undo);  // every binding: Ctrl+Shift+Z and Ctrl+Y both redo
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  auto* help = menuBar()->addMenu(tr("&Help"));
  addViewMenu(*this, *tabs_, [this] {  // rich text carries its tones: written again
    showResult();
    fit_page_->showProject();
  });
  help->addAction(tr("&About Exo Studio"), this, [this] {
    QMessageBox::about(this, tr("About Exo Studio"),
                       tr("<b>Exo Studio %1</b><p>Design studio for shoulder exoskeletons that "
                          "support the arm in overhead work.</p>")
                           .arg(QString::fromUtf8(kVersion)));
  });
}

}  // namespace exo::studio
