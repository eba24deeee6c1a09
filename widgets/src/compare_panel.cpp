#include "exo/widgets/compare_panel.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/config_file.hpp"
#include "exo/project/device_project.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/message_line.hpp"
#include "exo/widgets/plot_degrees.hpp"
#include "exo/widgets/plot_export.hpp"

namespace exo::widgets {

namespace {
const QColor kBlue(0x1f, 0x77, 0xb4);
const QColor kOrange(0xff, 0x7f, 0x0e);

// One column of the metrics table: what each side's results say.
QStringList metricColumn(const project::Results& r) {
  const project::LoadResult& load = r.load();
  const project::MechanismResult& m = r.mechanism();
  auto nm = [](double v) { return QString("%1 N·m").arg(v, 0, 'f', 2); };
  auto deg = [](double rad) { return QString("%1°").arg(radToDeg(rad), 0, 'f', 1); };
  QStringList c;
  const bool l_ok = load.error.empty();
  c << (l_ok ? nm(load.peak.torque_Nm) + " at " + deg(load.peak.angle_rad) : "—")
    << (l_ok ? nm(load.target_torque_Nm) : "—");
  if (!m.error.empty() || m.torque_Nm.empty()) {
    c << QString::fromStdString(m.error.empty() ? "no generator" : m.error) << "—"
      << "—"
      << "—";
    return c;
  }
  c << nm(m.metrics.peak.torque_Nm) << deg(m.metrics.peak.angle_rad)
    << (m.assist_at_pata ? QString("%1 %").arg(100.0 * *m.assist_at_pata, 0, 'f', 0) : "—")
    << QString("%1 J").arg(m.metrics.max_energy_J, 0, 'f', 2);
  return c;
}

QString shown(const nlohmann::json& v, const config::FieldChange& c, bool old_side) {
  // The change's own text is "old → new (+d)"; each side shows its half.
  const std::string& t = c.text;
  const auto arrow = t.find(" → ");
  if (arrow == std::string::npos) return QString::fromStdString(v.dump());
  if (old_side) return QString::fromStdString(t.substr(0, arrow));
  std::string right = t.substr(arrow + std::string(" → ").size());
  if (auto paren = right.find(" ("); paren != std::string::npos) right = right.substr(0, paren);
  return QString::fromStdString(right);
}
}  // namespace

ComparePanel::ComparePanel(const std::vector<torque::Preset>* presets, QWidget* parent)
    : QWidget(parent), presets_(presets) {
  preset_box_ = new QComboBox;
  preset_box_->setObjectName("compare_preset");
  preset_box_->addItem(tr("Choose a preset…"), QString());
  for (const torque::Preset& p : *presets_)
    preset_box_->addItem(QString::fromStdString(p.title), QString::fromStdString(p.name));
  auto* open_project = new QPushButton(tr("Open project or device file…"));
  open_project->setObjectName("compare_open");
  message_ = new QLabel;
  message_->setObjectName("compare_message");
  message_->setWordWrap(true);
  message_->hide();
  heading_ = new QLabel(tr("Choose what to compare this project with."));
  heading_->setObjectName("compare_heading");
  heading_->setWordWrap(true);

  plot_ = new CurvePlot;
  plot_->setObjectName("compare_plot");
  plot_->setMinimumSize(420, 280);
  // Its data: both sides on the one 0.5 deg grid, as far as each has a curve.
  new PlotExporter(plot_, [this]() -> std::optional<CsvTable> {
    if (!mine_results_ || !mine_results_->load().error.empty()) return std::nullopt;
    CsvTable t;
    t.header.push_back("theta_deg");
    t.columns.push_back(toDegrees(mine_results_->load().theta_rad));
    const std::size_t n = t.columns[0].size();
    auto add = [&](const std::string& name, const std::vector<double>& v) {
      if (v.size() != n) return;
      t.header.push_back(name);
      t.columns.push_back(v);
    };
    add("load_Nm", mine_results_->load().torque_Nm);
    add("assist_Nm", mine_results_->mechanism().torque_Nm);
    if (other_ && other_results_) {
      add("other_load_Nm", other_results_->load().torque_Nm);
      add("other_assist_Nm", other_results_->mechanism().torque_Nm);
    }
    return t;
  });
  metrics_ = new QTableWidget(6, 2);
  metrics_->setObjectName("compare_metrics");
  metrics_->setVerticalHeaderLabels({tr("Peak load"), tr("Device target"), tr("Peak assist"),
                                     tr("PATA"), tr("Assist at PATA"), tr("Max spring energy")});
  metrics_->setHorizontalHeaderLabels({tr("This project"), tr("Other")});
  metrics_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  metrics_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  metrics_->setMinimumHeight(200);
  diff_ = new QTableWidget(0, 4);
  diff_->setObjectName("compare_diff");
  diff_->setHorizontalHeaderLabels({tr("Field"), tr("This project"), tr("Other"), QString()});
  diff_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  diff_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  diff_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  diff_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::ResizeToContents);
  diff_->verticalHeader()->hide();
  diff_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  diff_->setMinimumHeight(160);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Compare with")));
  top->addWidget(preset_box_, 1);
  top->addWidget(open_project);
  auto* right = new QVBoxLayout;
  right->addWidget(metrics_);
  right->addWidget(
      new QLabel(tr("<b>Differences</b> (take the other side's value into this "
                    "project with its button; Edit ▸ Undo takes it back)")));
  right->addWidget(diff_, 1);
  auto* middle = new QHBoxLayout;
  middle->addWidget(plot_, 3);
  middle->addLayout(right, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(heading_);
  layout->addWidget(message_);
  layout->addLayout(middle, 1);

  connect(preset_box_, &QComboBox::activated, this, [this](int i) {
    const QString name = preset_box_->itemData(i).toString();
    if (!name.isEmpty()) compareWithPreset(name.toStdString());
  });
  connect(open_project, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Compare with"), QString(),
        tr("Projects and device files (*.exoproj *.json *.exoconf);;All files (*)"));
    if (!path.isEmpty()) openOther(path);
  });
}

ComparePanel::~ComparePanel() = default;

void ComparePanel::setProject(const project::Project& project) {
  if (mine_results_ && project == mine_) return;
  mine_ = project;
  if (!mine_results_)
    mine_results_ =
        std::make_unique<project::Results>(presets_, project::ResultsOptions{false, false});
  mine_results_->update(mine_);
  refresh();
}

void ComparePanel::setOther(const project::Project& project, const QString& name,
                            const QString& detail) {
  other_ = project;
  other_name_ = name;
  other_detail_ = detail;
  if (!other_results_)
    other_results_ =
        std::make_unique<project::Results>(presets_, project::ResultsOptions{false, false});
  other_results_->update(*other_);
  showMessage({}, false);
  refresh();
}

bool ComparePanel::compareWithPreset(const std::string& name) {
  const auto it = std::find_if(presets_->begin(), presets_->end(),
                               [&](const torque::Preset& p) { return p.name == name; });
  if (it == presets_->end()) {
    showMessage(tr("No preset named %1 is installed.").arg(QString::fromStdString(name)), true);
    return false;
  }
  project::Project p = mine_;  // the same wearer and task, the preset's generator as shipped
  p.mechanism = project::ProjectMechanism{it->mechanism, it->name, {}};
  const int i = preset_box_->findData(QString::fromStdString(name));
  if (i >= 0) preset_box_->setCurrentIndex(i);
  setOther(p, tr("preset %1").arg(QString::fromStdString(it->name)),
           QString::fromStdString(it->title));
  return true;
}

bool ComparePanel::openOther(const QString& path) {
  const std::string file = path.toStdString();
  const QString name = QFileInfo(path).fileName();
  std::string project_error;
  try {  // a project first: the salvaging reader names what it replaced
    project::ProjectRead r = project::readProjectSalvaged(file, presets_);
    setOther(r.project, name);
    if (!r.problems.empty())
      showMessage(tr("%1 was read with %2 value(s) replaced: %3")
                      .arg(name)
                      .arg(r.problems.size())
                      .arg(QString::fromStdString(r.problems.front().message)),
                  false);
    return true;
  } catch (const std::exception& e) {
    project_error = e.what();
  }
  config::ReadOptions opt;
  opt.validate = false;
  const config::ReadResult device = config::readConfigFile(file, opt);
  if (device.config) {
    setOther(project::projectFromDevice(*device.config, mine_), tr("device file %1").arg(name));
    return true;
  }
  showMessage(
      tr("%1 is neither a project nor a device file. As a project: %2 As a device file: "
         "%3")
          .arg(name, QString::fromStdString(project_error),
               QString::fromStdString(device.messages.empty() ? config::toString(device.status)
                                                              : device.messages.front())),
      true);
  return false;
}

void ComparePanel::takeChange(int row) {
  if (!other_ || row < 0 || row >= static_cast<int>(changes_.size())) return;
  const project::ProjectChange& c = changes_[static_cast<std::size_t>(row)];
  try {
    (void)project::takeFromOther(mine_, *other_, c.change.path);  // refused here, not later
    taken_path_ = c.change.path;
    emit edited(tr("Take %1 from %2").arg(QString::fromStdString(c.label), other_name_));
  } catch (const InputError& e) {
    showMessage(QString::fromStdString(e.what()), true);
  }
}

QString ComparePanel::message() const {
  return messageLineText(message_);
}

void ComparePanel::showMessage(const QString& text, bool error) {
  showMessageLine(message_, text, error);
}

void ComparePanel::refresh() {
  if (!mine_results_) return;
  changes_ = other_ ? project::diffProjects(mine_, *other_) : std::vector<project::ProjectChange>{};
  const QString other =
      other_detail_.isEmpty() ? other_name_ : QString("%1 (%2)").arg(other_name_, other_detail_);
  heading_->setText(
      other_ ? tr("This project against %1: %2 difference(s).").arg(other).arg(changes_.size())
             : tr("Choose what to compare this project with."));
  auto draw = [this](const project::Results& r, const QString& suffix, Qt::PenStyle style,
                     const QString& id) {
    const project::LoadResult& load = r.load();
    const project::MechanismResult& m = r.mechanism();
    if (load.error.empty())
      plot_->setCurve("load" + id, tr("Arm load") + suffix, toDegrees(load.theta_rad),
                      load.torque_Nm, QPen(kBlue, 2.2, style));
    else
      plot_->removeCurve("load" + id);
    if (m.error.empty() && !m.torque_Nm.empty())
      plot_->setCurve("assist" + id, tr("Assist") + suffix, toDegrees(m.theta_rad), m.torque_Nm,
                      QPen(kOrange, 2.2, style));
    else
      plot_->removeCurve("assist" + id);
  };
  draw(*mine_results_, tr(" (this)"), Qt::SolidLine, "");
  if (other_ && other_results_) {
    draw(*other_results_, tr(" (other)"), Qt::DashLine, "_other");
  } else {
    plot_->removeCurve("load_other");
    plot_->removeCurve("assist_other");
  }
  fillMetrics();
  fillDiff();
}

void ComparePanel::fillMetrics() {
  const QStringList a = metricColumn(*mine_results_);
  const QStringList b = other_ && other_results_ ? metricColumn(*other_results_) : QStringList();
  metrics_->setHorizontalHeaderItem(1, new QTableWidgetItem(other_ ? other_name_ : tr("Other")));
  for (int r = 0; r < metrics_->rowCount(); ++r) {
    metrics_->setItem(r, 0, new QTableWidgetItem(a.value(r)));
    metrics_->setItem(r, 1, new QTableWidgetItem(b.value(r)));
  }
}

void ComparePanel::fillDiff() {
  diff_->setRowCount(static_cast<int>(changes_.size()));
  for (int r = 0; r < diff_->rowCount(); ++r) {
    const project::ProjectChange& c = changes_[static_cast<std::size_t>(r)];
    diff_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(c.label)));
    diff_->item(r, 0)->setToolTip(QString::fromStdString(c.change.path + ": " + c.change.text));
    diff_->setItem(r, 1, new QTableWidgetItem(shown(c.change.old_value, c.change, true)));
    diff_->setItem(r, 2, new QTableWidgetItem(shown(c.change.new_value, c.change, false)));
    auto* take = new QPushButton(tr("← Take"));
    take->setObjectName(QString::fromStdString("take_" + c.change.path));
    take->setToolTip(
        tr("Set this project's %1 to the other side's value").arg(QString::fromStdString(c.label)));
    connect(take, &QPushButton::clicked, this, [this, r] { takeChange(r); });
    diff_->setCellWidget(r, 3, take);
  }
}

project::Project ComparePanel::applyTo(project::Project project) const {
  if (!other_ || taken_path_.empty()) return project;
  return project::takeFromOther(project, *other_, taken_path_);
}

}  // namespace exo::widgets
