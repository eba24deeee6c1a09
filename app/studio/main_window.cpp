#include "main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "exo/common/units.hpp"
#include "exo/common/version.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/wearer_panel.hpp"
#include "studio_document.hpp"

namespace exo::studio {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Exo Studio"));
  doc_ = new StudioDocument(this);
  panel_ = new widgets::WearerPanel;
  panel_->setValues(doc_->wearer(), doc_->loadCase());
  plot_ = new widgets::CurvePlot;
  summary_ = new QLabel;
  summary_->setObjectName("summary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setMinimumWidth(230);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* central = new QWidget;
  auto* layout = new QHBoxLayout(central);
  layout->addWidget(plot_, 1);
  layout->addWidget(summary_);
  setCentralWidget(central);

  auto* dock = new QDockWidget(tr("Wearer and task"));
  dock->setObjectName("wearer_dock");
  dock->setWidget(panel_);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  auto* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::quit);
  auto* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Exo Studio"), this, [this] {
    QMessageBox::about(this, tr("About Exo Studio"),
                       tr("<b>Exo Studio %1</b><p>Design studio for shoulder exoskeletons that "
                          "support the arm in overhead work.</p>")
                           .arg(QString::fromUtf8(kVersion)));
  });

  connect(panel_, &widgets::WearerPanel::changed, this,
          [this] { doc_->setWearerAndLoad(panel_->wearerSpec(), panel_->loadCase()); });
  connect(doc_, &StudioDocument::changed, this, &MainWindow::showResult);
  showResult();
  resize(1200, 720);
}

void MainWindow::showResult() {
  const LoadResult& r = doc_->loadResult();
  if (!r.error.isEmpty()) {
    panel_->setMessage(r.error, true);
    statusBar()->showMessage(tr("Input rejected: the plot shows the last valid wearer"));
    return;
  }
  panel_->setMessage(QString::fromStdString(r.warnings.empty() ? "" : r.warnings.front()), false);
  plot_->setCurve("load", tr("Arm load τ_load(θ)"), r.theta_deg, r.torque_Nm,
                  QPen(QColor(0x1f, 0x77, 0xb4), 2.5));
  std::vector<double> half(r.torque_Nm.size());
  for (std::size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * r.torque_Nm[i];
  QPen half_pen(QColor(0x1f, 0x77, 0xb4), 1.5, Qt::DashLine);
  plot_->setCurve("load_half", tr("50 % of the load"), r.theta_deg, half, half_pen);
  plot_->setMarker("load_peak", tr("Peak load"), radToDeg(r.peak.angle_rad), r.peak.torque_Nm,
                   QColor(0x1f, 0x77, 0xb4));
  plot_->setMarker("target", tr("Device target (50 % at 90°)"), 90.0, r.target_torque_Nm,
                   QColor(0xd6, 0x27, 0x28));
  const auto& s = r.wearer.segments;
  summary_->setText(
      tr("<h3>Arm load</h3>"
         "<table cellspacing='4'>"
         "<tr><td>Peak load</td><td align='right'><b>%1 N·m</b></td></tr>"
         "<tr><td>at θ</td><td align='right'>%2°</td></tr>"
         "<tr><td>Device target</td><td align='right'><b>%3 N·m</b></td></tr>"
         "<tr><td>Arm inertia</td><td align='right'>%4 kg·m²</td></tr>"
         "</table><h3>Segments</h3><table cellspacing='4'>"
         "<tr><th></th><th>mass</th><th>length</th></tr>"
         "<tr><td>Upper arm</td><td>%5 kg</td><td>%6 m</td></tr>"
         "<tr><td>Forearm</td><td>%7 kg</td><td>%8 m</td></tr>"
         "<tr><td>Hand</td><td>%9 kg</td><td>%10 m</td></tr></table>"
         "<p style='color:#555'>Target: 50 % of τ_load(90°),<br>straight arm, no tool (seed 002).</p>")
          .arg(r.peak.torque_Nm, 0, 'f', 2)
          .arg(radToDeg(r.peak.angle_rad), 0, 'f', 1)
          .arg(r.target_torque_Nm, 0, 'f', 2)
          .arg(r.inertia_kgm2, 0, 'f', 3)
          .arg(s[0].mass_kg, 0, 'f', 2)
          .arg(s[0].length_m, 0, 'f', 3)
          .arg(s[1].mass_kg, 0, 'f', 2)
          .arg(s[1].length_m, 0, 'f', 3)
          .arg(s[2].mass_kg, 0, 'f', 2)
          .arg(s[2].length_m, 0, 'f', 3));
  statusBar()->showMessage(tr("Wearer %1 m, %2 kg").arg(r.wearer.spec.height_m, 0, 'f', 2).arg(r.wearer.spec.mass_kg, 0, 'f', 1));
}

}  // namespace exo::studio
