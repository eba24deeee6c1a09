#include "main_window.hpp"

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QChart>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLegend>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScatterSeries>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "autosave.hpp"
#include "coalesced_call.hpp"
#include "device_export.hpp"
#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/common/version.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/arm_view_panel.hpp"
#include "exo/widgets/bench_fit_panel.hpp"
#include "exo/widgets/compare_panel.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/file_problem.hpp"
#include "exo/widgets/measure_panel.hpp"
#include "exo/widgets/mechanism_panel.hpp"
#include "exo/widgets/mechanism_view.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/population_panel.hpp"
#include "exo/widgets/rom_panel.hpp"
#include "exo/widgets/theme.hpp"
#include "exo/widgets/torque_plot.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "fit_page.hpp"
#include "recent_files.hpp"
#include "recovery_prompt.hpp"
#include "studio_document.hpp"
#include "studio_settings.hpp"
#include "undo_keys.hpp"
#include "user_presets.hpp"
#include "view_menu.hpp"
#include "views.hpp"

namespace exo::studio {

namespace {
// A view or dock in a frameless scroll area, so the window's minimum size stays small. A dock
// keeps its panel's full width and scrolls only vertically.
QScrollArea* scrolled(QWidget* w, bool dock = false) {
  auto* area = new QScrollArea;
  area->setWidget(w);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  if (dock) {
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    area->setMinimumWidth(w->minimumSizeHint().width() +
                          area->verticalScrollBar()->sizeHint().width());
  }
  return area;
}

constexpr int kGhosts = 4;  ///< earlier shapes the torque plot keeps of a curve

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Exo Studio"));
  doc_ = new StudioDocument(this);
  buildViews();
  buildDocks();
  exporter_ = new DeviceExporter(this, doc_, statusBar());
  buildMenus();
  connectDocument();
  linkViews();
  showResult();
  summary_update_->forget();
  updateTitle();
  showDocksFor(tabs_->currentIndex());
  // The preferred size, within the screen (a 1366 x 768 laptop shows the whole window; the
  // views and docks scroll when there is less room than they would like).
  const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1360, 800);
  resize(std::min(1360, avail.width()), std::min(800, avail.height()));
  autosave_ = new Autosaver(doc_, this);
  user_presets_ = new UserPresets(this, doc_, mech_panel_, statusBar());
  new DocumentUndoKeys(this);  // Ctrl+Z in a focused field undoes the document (D-SAFE-6)
}

void MainWindow::buildViews() {
  tabs_ = new QTabWidget;
  tabs_->setObjectName("views");
  for (const View& v : viewTable()) {  // tab i is view viewTable()[i] (views.hpp)
    QWidget* page = (this->*v.page)();
    page->setProperty("view", QString::fromLatin1(v.name));
    const int i = tabs_->addTab(page, tr(v.title));
    if (*v.tooltip) tabs_->setTabToolTip(i, tr(v.tooltip));
  }
  setCentralWidget(tabs_);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) {
    settings::view.set(viewNames().value(i));
    showDocksFor(i);
    fit_page_->setActive(i >= 0 && tabs_->widget(i)->isAncestorOf(fit_page_->panel()));
  });
}

void MainWindow::showDocksFor(int index) {
  // The fitting, compare and bench pages have their own fields: the docks give them room.
  const bool hide = index >= 0 && index < static_cast<int>(viewTable().size()) &&
                    viewTable()[static_cast<std::size_t>(index)].hides_docks;
  for (QDockWidget* d : findChildren<QDockWidget*>()) d->setVisible(!hide);
}

QWidget* MainWindow::makeFitPage() {
  fit_page_ = new FitPage(this, doc_);
  return scrolled(fit_page_->panel());
}

// The torque page: the plot and, beside it, the mechanism drawn at an angle (the plot keeps
// most of the width); the numbers below both (docs/decisions.md D-MECHVIEW-5).
QWidget* MainWindow::makeTorquePage() {
  plot_ = new widgets::CurvePlot;
  plot_->setObjectName("torque_plot");
  plot_->setInteractive(true);  // readout, zoom and pan (D-LIVE-2, D-LIVE-3)
  plot_->setReadout(widgets::torqueReadout(*plot_));
  plot_->setGhosts("assist", kGhosts);       // the last shapes, fading (D-LIVE-1)
  plot_->setGhosts("load", kGhosts, false);  // one legend entry for the ghosts is enough
  // Up to a dozen entries (the motorised levels): a column beside the plot keeps every name
  // whole, where a row under it elided them all.
  plot_->chart()->legend()->setAlignment(Qt::AlignRight);
  new widgets::PlotExporter(plot_, [this] {
    return widgets::torqueViewTable(doc_->loadResult(), doc_->mechanismResult());
  });
  summary_ = new QLabel;
  summary_update_ = new CoalescedCall(
      100, [this] { summary_->setText(summaryHtml()); }, this);
  summary_->setObjectName("summary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Its width follows the view (resizeEvent folds three columns into two), never the reverse.
  summary_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  mech_view_ = new widgets::MechanismView;
  mech_view_->setAngle(doc_->loadCase().task_angle_rad);  // starts at the task's angle
  auto* torque_split = new QSplitter(Qt::Horizontal);
  torque_split->setObjectName("torque_splitter");
  torque_split->setChildrenCollapsible(false);
  plot_->setMinimumWidth(320);  // the chart's own minimum would leave the drawing no room
  torque_split->addWidget(plot_);
  torque_split->addWidget(mech_view_);
  torque_split->setStretchFactor(0, 3);
  torque_split->setStretchFactor(1, 2);
  torque_split->setSizes({680, 320});
  auto* torque_page = new QWidget;
  auto* layout = new QVBoxLayout(torque_page);
  layout->addWidget(torque_split, 1);
  layout->addWidget(summary_);
  return torque_page;
}

QWidget* MainWindow::makeRomPage() {
  rom_panel_ = new widgets::RomPanel;
  return scrolled(rom_panel_);
}

QWidget* MainWindow::makeMeasurePage() {
  measure_panel_ = new widgets::MeasurePanel;  // its ROM design follows the project: showResult()
  return scrolled(measure_panel_);
}

QWidget* MainWindow::makePopulationPage() {
  population_panel_ = new widgets::PopulationPanel;
  return scrolled(population_panel_);
}

QWidget* MainWindow::makeControllerPage() {
  controller_panel_ = new widgets::ControllerPanel;
  return scrolled(controller_panel_);
}

QWidget* MainWindow::makeComparePage() {
  compare_panel_ = new widgets::ComparePanel(&doc_->presets());
  return scrolled(compare_panel_);
}

QWidget* MainWindow::makeBenchPage() {
  bench_panel_ = new widgets::BenchFitPanel;
  return scrolled(bench_panel_);
}

QWidget* MainWindow::makeArmViewPage() {
  arm_panel_ = new widgets::ArmViewPanel;  // the wearer and the device in pose (issue 12)
  widgets::FoundSceneMeshes found = widgets::loadSceneMeshes(defaultAssetSearchPath());
  arm_panel_->setMeshes(std::move(found.meshes), QString::fromStdString(found.error));
  return arm_panel_;
}

void MainWindow::buildDocks() {
  panel_ = new widgets::WearerPanel;
  panel_->setValues(doc_->wearer(), doc_->loadCase());
  mech_panel_ = new widgets::MechanismPanel(doc_->presets());
  mech_panel_->setDerived(
      {"tau_low"},
      tr("Follows the wearer: 50 % of the load at 90° of the arm and the device's parts"));
  mech_panel_->setTaskAngle(doc_->loadCase().task_angle_rad);

  auto* mech_dock = new QDockWidget(tr("Torque generator"));
  mech_dock->setObjectName("mechanism_dock");
  mech_dock->setWidget(scrolled(mech_panel_, true));
  mech_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, mech_dock);

  auto* dock = new QDockWidget(tr("Wearer and task"));
  dock->setObjectName("wearer_dock");
  dock->setWidget(scrolled(panel_, true));
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
}

// The panels' edits go to the document; the document's changes come back to the views.
void MainWindow::connectDocument() {
  connect(panel_, &widgets::WearerPanel::edited, this, [this](const QString& label) {
    config::Project next = doc_->project();
    next.wearer = panel_->wearerSpec();
    next.task = panel_->loadCase();  // the shown fields over the project's task: nothing else lost
    doc_->edit(next, label);
  });
  connect(mech_panel_, &widgets::MechanismPanel::dragStarted, doc_, &StudioDocument::beginGesture);
  connect(mech_panel_, &widgets::MechanismPanel::dragFinished, doc_, &StudioDocument::endGesture);
  connect(mech_panel_, &widgets::MechanismPanel::changed, this, [this](const QString& what) {
    if (mech_panel_->presets().empty()) return;
    doc_->edit(doc_->withMechanism(mech_panel_->preset(), mech_panel_->values()), what);
  });
  connect(rom_panel_, &widgets::RomPanel::edited, this, [this](int index) {
    config::Project next = doc_->project();
    next.rom_design = rom_panel_->design();
    doc_->edit(next,
               tr("Change %1").arg(QString::fromStdString(rom::romDesignParams()[index].label)));
  });
  connect(doc_, &StudioDocument::changed, this, &MainWindow::showResult);
  connect(doc_, &StudioDocument::changed, compare_panel_,
          [this] { compare_panel_->setProject(doc_->project()); });
  connect(compare_panel_, &widgets::ComparePanel::takeRequested, doc_, &StudioDocument::edit);
  compare_panel_->setProject(doc_->project());
  auto benchInputs = [this] {
    if (const torque::Preset* p = doc_->currentPreset())
      bench_panel_->setMechanism(*p, doc_->mechanismValues());
  };
  connect(doc_, &StudioDocument::changed, bench_panel_, benchInputs);
  connect(bench_panel_, &widgets::BenchFitPanel::takeRequested, this,
          [this](const torque::ParamValues& values, const QString& what) {
            if (const torque::Preset* p = doc_->currentPreset())
              doc_->edit(doc_->withMechanism(*p, values), what);
          });
  benchInputs();
  connect(doc_, &StudioDocument::changed, fit_page_, &FitPage::showProject);
  connect(doc_, &StudioDocument::fileChanged, this, &MainWindow::updateTitle);
  auto controllerInputs = [this] {
    const torque::Preset* p = doc_->currentPreset();
    controller_panel_->setInputs(doc_->wearer(), doc_->loadCase(),
                                 config::assistTargetOf(doc_->project()),
                                 p ? p->mechanism : std::string(), doc_->mechanismValues());
  };
  connect(doc_, &StudioDocument::changed, controller_panel_, controllerInputs);
  connect(controller_panel_, &widgets::ControllerPanel::edited, this, [this](const QString& label) {
    config::Project next = doc_->project();
    next.controller = control::toMap(controller_panel_->settings());
    doc_->edit(next, tr("Change %1").arg(label));
  });
  controllerInputs();
}

// View state one view hands to another: the torque plot's cursor, the mechanism drawing's
// angle, a measurement and a click on the ROM map.
void MainWindow::linkViews() {
  // The drawing follows the plot's readout, and the scrubber moves the readout (D-LIVE-2).
  connect(plot_, &widgets::CurvePlot::cursorMoved, mech_view_, [this](double x_deg) {
    if (!std::isnan(x_deg)) mech_view_->setAngle(degToRad(x_deg));
  });
  // The 3D view's pose follows the torque view's cursor (the arm in the sagittal plane).
  connect(plot_, &widgets::CurvePlot::cursorMoved, this, [this](double x_deg) {
    if (!std::isnan(x_deg))
      arm_panel_->setPose({0.0, degToRad(x_deg)}, tr("the torque view's cursor"));
  });
  connect(mech_view_, &widgets::MechanismView::angleChanged, plot_,
          [this](double theta_rad) { plot_->setCursorX(radToDeg(theta_rad)); });
  connect(measure_panel_, &widgets::MeasurePanel::measured, this, [this] {
    fit_page_->panel()->setMeasuredTaskAngle(measure_panel_->taskAngle());
    if (const auto angle = measure_panel_->taskAngle())  // the 3D view shows the measured pose
      arm_panel_->setPose({0.0, *angle}, tr("the measured angle"));
  });
  // A click on the ROM view's map picks the 3D view's pose (theta_h, theta_s), marked there.
  connect(rom_panel_->plot(), &widgets::CurvePlot::pointClicked, this, [this](double h, double s) {
    arm_panel_->setPose({degToRad(h), degToRad(s)},
                        tr("the pose picked on the range-of-motion map"));
    rom_panel_->plot()->setMarker("pose_3d", tr("Pose in the 3D view"), h, s, QColor(200, 90, 0),
                                  QScatterSeries::MarkerShapeRectangle);
  });
}

void MainWindow::restoreLayout() {
  restoreGeometry(settings::geometry.get());
  restoreState(settings::windowState.get());
  // The current view decides the docks whatever they were when the window was left.
  showDocksFor(tabs_->currentIndex());
}

bool MainWindow::offerRecovery() {
  return studio::offerRecovery(this, *autosave_, *doc_, statusBar());
}

QStringList MainWindow::viewNames() {
  QStringList names;
  for (const View& v : viewTable()) names << QString::fromLatin1(v.name);
  return names;
}

QString MainWindow::lastView() {
  const QString v = settings::view.get();
  return viewNames().contains(v) ? v : QString();
}

bool MainWindow::selectView(const QString& name) {
  for (int i = 0; i < tabs_->count(); ++i)
    if (tabs_->widget(i)->property("view").toString() == name) {
      tabs_->setCurrentIndex(i);
      return true;
    }
  return false;
}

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

bool MainWindow::openRecent(const QString& path) {
  if (!QFileInfo::exists(path)) {  // gone since: off the list, said inline (D-SAFE-5)
    RecentFiles::remove(path);
    statusBar()->showMessage(
        tr("%1 is no longer there; it was taken off the recent projects").arg(path));
    return false;
  }
  return confirmDiscard() && openFile(path);
}

bool MainWindow::openFile(const QString& path) {
  QString error;
  if (doc_->open(path, &error)) {
    lastError_.clear();
    RecentFiles::add(path);
    const QStringList& problems = doc_->openProblems();
    if (problems.isEmpty() && !doc_->openMigrations().isEmpty()) {
      // An older layout: said in the status bar, not in a box; saving writes today's (D-SAFE-4).
      statusBar()->showMessage(
          tr("Opened %1, written by an older Exo Studio and updated: %2. Save to keep it in "
             "the current format.")
              .arg(QFileInfo(path).fileName(), doc_->openMigrations().join("; ")));
      return true;
    }
    if (problems.isEmpty()) {
      statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
      return true;
    }
    // Opened, but not all of it: say which values were not taken, before the user saves.
    const QString name = QFileInfo(path).fileName();
    const QString summary =
        problems.size() == 1
            ? tr("Opened %1, but one value in it could not be used and was replaced; the "
                 "project is marked as changed.")
                  .arg(name)
            : tr("Opened %1, but %2 values in it could not be used and were replaced; the "
                 "project is marked as changed.")
                  .arg(name, QString::number(problems.size()));
    statusBar()->showMessage(summary);
    if (isVisible())  // the summary as the text, every value not taken in the details
      widgets::showFileProblem(this, tr("Some values were not taken from the project"),
                               summary + "\n" + problems.join("\n"));
    return true;
  }
  statusBar()->showMessage(tr("Could not open %1").arg(path));
  if (isVisible())  // summary as the text, the parser's own text folded away (D-BAD-UI-5)
    widgets::showFileProblem(this, tr("Could not open the project"), error);
  lastError_ = error;
  return false;
}

bool MainWindow::save() {
  if (doc_->filePath().isEmpty()) return saveAs();
  QString error;
  if (doc_->save(doc_->filePath(), &error)) {
    RecentFiles::add(doc_->filePath());
    statusBar()->showMessage(tr("Saved %1").arg(doc_->filePath()), 5000);
    return true;
  }
  QMessageBox::warning(this, tr("Could not save the project"), error);
  return false;
}

bool MainWindow::saveAs() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save project"), doc_->filePath(),
                                              tr("Exo Studio projects (*.exoproj)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".exoproj")) path += ".exoproj";
  QString error;
  if (doc_->save(path, &error)) {
    RecentFiles::add(path);
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
  }
  QMessageBox::warning(this, tr("Could not save the project"), error);
  return false;
}

bool MainWindow::confirmDiscard() {
  if (!doc_->isModified()) return true;
  const QString name =
      doc_->filePath().isEmpty() ? tr("Untitled") : QFileInfo(doc_->filePath()).fileName();
  QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                  tr("%1 has changes that are not saved. Save them first?").arg(name),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsaved_changes");
  box.setInformativeText(tr("Discard loses them; Cancel goes back to the project."));
  box.setDefaultButton(QMessageBox::Save);
  box.setEscapeButton(QMessageBox::Cancel);
  const int answer = box.exec();
  if (answer == QMessageBox::Save) return save();  // false when Save As was cancelled
  return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) {
    event->ignore();
    return;
  }
  autosave_->removeOwn();  // a clean exit leaves nothing to recover
  settings::geometry.set(saveGeometry());
  settings::windowState.set(saveState());
  event->accept();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // Three summary columns need about 720 px; below that they fold into two.
  const bool narrow = tabs_->width() < 760;
  if (narrow == summary_narrow_) return;
  summary_narrow_ = narrow;
  summary_->setText(summaryHtml());
}

void MainWindow::updateTitle() {
  const QString name =
      doc_->filePath().isEmpty() ? tr("Untitled") : QFileInfo(doc_->filePath()).fileName();
  setWindowTitle(tr("%1[*] — Exo Studio").arg(name));
  setWindowModified(doc_->isModified());
}

void MainWindow::showResult() {
  panel_->setValues(doc_->wearer(), doc_->loadCase());  // after undo/redo/open; silent
  mech_panel_->setTaskAngle(doc_->loadCase().task_angle_rad);
  if (rom_panel_->design() != doc_->project().rom_design)
    rom_panel_->setDesign(doc_->project().rom_design);
  if (doc_->versions().rom_design !=
      shown_rom_version_) {  // the map is redrawn only when it changed
    shown_rom_version_ = doc_->versions().rom_design;
    const RomResult& rom = doc_->romResult();
    rom_panel_->setRomResult(rom.map, rom.ranges, rom.safety, rom.error);
  }
  measure_panel_->setDesign(doc_->project().rom_design);
  try {  // checked when the project was read; the panel follows undo, redo and open
    const control::ControllerSettings want =
        control::controllerSettingsFrom(doc_->project().controller);
    if (control::toMap(controller_panel_->settings()) != control::toMap(want))
      controller_panel_->setSettings(want);
  } catch (const InputError&) {
  }
  updateTitle();
  const LoadResult& r = doc_->loadResult();
  if (!r.error.empty()) {
    panel_->setMessage(QString::fromStdString(r.error), true);
    statusBar()->showMessage(tr("Input rejected: the plot shows the last valid wearer"));
    return;
  }
  panel_->setMessage(QString::fromStdString(r.warnings.empty() ? "" : r.warnings.front().text),
                     false);
  if (doc_->recomputeCounts().load != shown_load_count_) {  // unchanged by a device edit
    shown_load_count_ = doc_->recomputeCounts().load;       // (D-BENCH-5)
    widgets::showLoad(*plot_, r, doc_->loadCase().task_angle_rad);
  }
  showMechanism();
  showArmScene();
  summary_update_->request();  // at once, or after a burst of edits (D-BENCH-5)
  statusBar()->showMessage(tr("Wearer %1 m, %2 kg")
                               .arg(r.wearer.spec.height_m, 0, 'f', 2)
                               .arg(r.wearer.spec.mass_kg, 0, 'f', 1));
}

void MainWindow::showMechanism() {
  const MechanismResult& m = doc_->mechanismResult();
  // Ghosts compare shapes of one device: another preset (or project) starts afresh.
  const torque::Preset* shown = doc_->currentPreset();
  const QString device = shown ? QString::fromStdString(shown->name) : QString();
  const bool new_device = device != ghosts_of_;
  ghosts_of_ = device;
  auto draw = [&] {
    widgets::showAssist(*plot_, m);
    if (new_device) plot_->clearGhosts();  // after drawing: no ghost of the other device
  };
  if (const torque::Preset* preset = doc_->currentPreset())
    mech_panel_->select(preset->name, doc_->mechanismValues());
  mech_panel_->setMessage(QString::fromStdString(m.error));
  if (const torque::Preset* preset = doc_->currentPreset(); preset && m.error.empty())
    mech_view_->setMechanism(*preset, doc_->mechanismValues());
  else
    mech_view_->clearMechanism(m.error.empty() ? tr("No torque generator chosen")
                                               : QString::fromStdString(m.error));
  if (!m.error.empty() || m.torque_Nm.empty()) {
    draw();
    rom_panel_->setTorqueLimits({}, {}, false);
    population_panel_->setInputs(doc_->wearer(), doc_->loadCase(), {}, {}, {});
    mech_panel_->setSensitivities({});
    return;
  }
  mech_panel_->setSensitivities(
      m.sensitivities);  // computed by the document when the values changed
  const torque::Preset* preset = doc_->currentPreset();
  // People read the preset's title; its name is for the command line (issue 11).
  population_panel_->setInputs(doc_->wearer(), doc_->loadCase(),
                               preset ? QString::fromStdString(preset->title) : QString(),
                               preset ? preset->mechanism : std::string(), doc_->mechanismValues());
  rom_panel_->setTorqueLimits(
      preset ? QString::fromStdString(preset->title) : tr("the torque generator"),
      doc_->torqueLimits(), true);
  draw();
}

void MainWindow::showArmScene() {
  widgets::SceneInputs in;
  const LoadResult& r = doc_->loadResult();
  in.stature_m = r.wearer.spec.height_m;
  for (std::size_t i = 0; i < 3; ++i) in.segment_length_m[i] = r.wearer.segments[i].length_m;
  in.elbow_flexion_rad = doc_->loadCase().elbow_flexion_rad;
  in.design = doc_->project().rom_design;
  const torque::Preset* preset = doc_->currentPreset();
  in.mechanism =
      preset && doc_->mechanismResult().error.empty() ? preset->mechanism : std::string();
  arm_panel_->setInputs(in, preset ? QString::fromStdString(preset->title) : QString());
}

QString MainWindow::summaryHtml() const {
  const LoadResult& r = doc_->loadResult();
  const MechanismResult& m = doc_->mechanismResult();
  const auto& s = r.wearer.segments;
  auto row = [](const QString& name, const QString& value) {
    return QString("<tr><td>%1</td><td align='right'><b>%2</b></td></tr>").arg(name, value);
  };
  QString load =
      "<table cellspacing='3'>" +
      row(tr("Peak load"), tr("%1 N·m at %2°")
                               .arg(r.peak.torque_Nm, 0, 'f', 2)
                               .arg(radToDeg(r.peak.angle_rad), 0, 'f', 1)) +
      row(tr("Device target (50 % at 90°)"), tr("%1 N·m").arg(r.target_torque_Nm, 0, 'f', 2)) +
      row(tr("Arm inertia"), tr("%1 kg·m²").arg(r.inertia_kgm2, 0, 'f', 3)) + "</table>";
  QString segments = "<table cellspacing='3'><tr><th></th><th>mass</th><th>length</th></tr>";
  const char* names[] = {"Upper arm", "Forearm", "Hand"};
  for (int i = 0; i < 3; ++i)
    segments += QString("<tr><td>%1</td><td>%2 kg</td><td>%3 m</td></tr>")
                    .arg(tr(names[i]))
                    .arg(s[static_cast<std::size_t>(i)].mass_kg, 0, 'f', 2)
                    .arg(s[static_cast<std::size_t>(i)].length_m, 0, 'f', 3);
  segments += "</table>";
  QString assist;
  if (!m.error.empty()) {
    assist = "<p style='color:" + widgets::toneCss(widgets::Tone::kError) + "'>" +
             QString::fromStdString(m.error).toHtmlEscaped() + "</p>";
  } else if (!m.torque_Nm.empty()) {
    const auto& mt = m.metrics;
    QString zeros, negative;
    for (const auto& z : mt.zones) {
      if (!torque::isNoAssistZone(z)) continue;
      QString& text = z.kind == "negative" ? negative : zeros;
      text += (text.isEmpty() ? "" : ", ") +
              tr("%1–%2°").arg(radToDeg(z.from_rad), 0, 'f', 0).arg(radToDeg(z.to_rad), 0, 'f', 0);
    }
    assist =
        "<table cellspacing='3'>" +
        row(tr("Peak assist"), tr("%1 N·m").arg(mt.peak.torque_Nm, 0, 'f', 2)) +
        row(tr("PATA"), tr("%1°").arg(radToDeg(mt.peak.angle_rad), 0, 'f', 1)) +
        (mt.critical_rad
             ? row(tr("Critical angle θc"), tr("%1°").arg(radToDeg(*mt.critical_rad), 0, 'f', 1))
             : QString()) +
        (m.assist_at_pata ? row(tr("Assist at PATA"),
                                tr("%1 % of the load").arg(100.0 * *m.assist_at_pata, 0, 'f', 0))
                          : QString()) +
        row(tr("Zero torque"), zeros.isEmpty() ? tr("none") : zeros) +
        (negative.isEmpty() ? QString() : row(tr("Pulls the arm down"), negative)) +
        row(tr("Max spring energy"), tr("%1 J").arg(mt.max_energy_J, 0, 'f', 2)) + "</table>";
  }
  if (summary_narrow_)  // a small screen: the segments under the load, two columns
    return "<table width='100%'><tr><td valign='top' width='50%'><h3>Arm load</h3>" + load +
           "<h3>Segments</h3>" + segments + "</td><td valign='top' width='50%'><h3>Assist</h3>" +
           assist + "</td></tr></table>";
  return "<table width='100%'><tr>"
         "<td valign='top' width='34%'><h3>Arm load</h3>" +
         load +
         "</td>"
         "<td valign='top' width='33%'><h3>Segments</h3>" +
         segments +
         "</td>"
         "<td valign='top' width='33%'><h3>Assist</h3>" +
         assist + "</td></tr></table>";
}

}  // namespace exo::studio
