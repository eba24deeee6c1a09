#include "exo/widgets/bench_fit_panel.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <memory>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/project/edits.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/message_line.hpp"
#include "exo/widgets/plot_degrees.hpp"
#include "exo/widgets/plot_export.hpp"

namespace exo::widgets {

namespace {
const QColor kOrange(0xff, 0x7f, 0x0e);
const QColor kGreen(0x2c, 0xa0, 0x2c);
const QColor kGrey(0x55, 0x55, 0x55);

/// The generator's curve on 0-180 deg in 0.5 deg steps, empty when the set is invalid.
torque::Curve curveOf(const torque::Mechanism& mech, const torque::ParamValues& v) {
  return mech.calcCurve(v, makeAngleGrid(degToRad(0.5), kPi));
}

/// "k 12.0 → 13.4 N/mm" for each fitted key, in display units.
QString fittedText(const torque::Mechanism& mech, const torque::ParamValues& before,
                   const torque::FitResult& fit) {
  QString rows;
  for (const std::string& key : fit.keys) {
    const std::size_t i = mech.indexOf(key);
    const ParamMeta& m = mech.params()[i];
    rows += QString(
                "<tr><td>%1</td><td align='right'>%2</td><td>→</td><td align='right'><b>%3</b>"
                "</td><td>%4</td></tr>")
                .arg(QString::fromStdString(m.label).toHtmlEscaped())
                .arg(m.unit.toDisplay(before[i]), 0, 'f', m.decimals + 1)
                .arg(m.unit.toDisplay(fit.params[i]), 0, 'f', m.decimals + 1)
                .arg(QString::fromStdString(m.unit.symbol).toHtmlEscaped());
  }
  return "<table cellspacing='3'>" + rows + "</table>";
}
}  // namespace

BenchFitPanel::BenchFitPanel(QWidget* parent) : QWidget(parent) {
  auto* open = new QPushButton(tr("Open bench CSV…"));
  open->setObjectName("bench_open");
  file_label_ =
      new QLabel(tr("A bench CSV has the columns angle_deg,torque_Nm (a header "
                    "line, then one measured point per line)."));
  file_label_->setObjectName("bench_file");
  file_label_->setWordWrap(true);
  file_label_->setMaximumWidth(300);
  keys_ = new QListWidget;
  keys_->setObjectName("bench_keys");
  keys_->setToolTip(tr("The parameters the fit may change; the others keep their values"));
  keys_->setFixedWidth(300);
  fit_button_ = new QPushButton(tr("Fit the ticked parameters"));
  fit_button_->setObjectName("bench_fit");
  take_button_ = new QPushButton(tr("Take the fitted values"));
  take_button_->setObjectName("bench_take");
  take_button_->setEnabled(false);
  task_ = new LongTask;
  task_->setObjectName("bench_task");
  message_ = new QLabel;
  message_->setObjectName("bench_message");
  message_->setWordWrap(true);
  message_->hide();
  result_ = new QLabel;
  result_->setObjectName("bench_result");
  result_->setTextFormat(Qt::RichText);
  result_->setWordWrap(true);
  result_->setMaximumWidth(300);
  plot_ = new CurvePlot;
  plot_->setObjectName("bench_plot");
  plot_->setAxes(tr("Bench measurement and the model"), tr("Shoulder flexion θ (deg)"), 0.0, 180.0,
                 tr("Torque (N·m)"));
  // Its data: the measured points with the model now, the fit and the residual at each.
  new PlotExporter(plot_, [this]() -> std::optional<CsvTable> {
    if (!data_ || !mech_) return std::nullopt;
    CsvTable t{{"angle_deg", "measured_Nm"}, {toDegrees(data_->theta_rad), data_->torque_Nm}};
    auto add = [&](const std::string& name, const torque::ParamValues& v) {
      const torque::Curve c = mech_->calcCurve(v, data_->theta_rad);
      if (!c.valid()) return;
      std::vector<double> r(c.torque_Nm.size());
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = c.torque_Nm[i] - data_->torque_Nm[i];
      t.header.insert(t.header.end(), {name + "_Nm", name + "_residual_Nm"});
      t.columns.push_back(c.torque_Nm);
      t.columns.push_back(r);
    };
    add("model", values_);
    if (fit_) add("fitted", fit_->params);
    return t;
  });
  residuals_ = new CurvePlot;
  residuals_->setObjectName("bench_residuals");
  residuals_->setAxes(tr("Residuals: model − measured"), tr("Shoulder flexion θ (deg)"), 0.0, 180.0,
                      tr("Residual (N·m)"));
  residuals_->setMinimumSize(420, 200);

  auto* left = new QVBoxLayout;
  left->addWidget(open);
  left->addWidget(file_label_);
  left->addWidget(new QLabel(tr("Parameters to fit")));
  left->addWidget(keys_, 1);
  left->addWidget(fit_button_);
  left->addWidget(take_button_);
  left->addWidget(result_);
  auto* right = new QVBoxLayout;
  right->addWidget(task_);
  right->addWidget(message_);
  right->addWidget(plot_, 3);
  right->addWidget(residuals_, 2);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left);
  layout->addLayout(right, 1);

  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open bench CSV"), QString(),
                                                      tr("CSV (*.csv);;All files (*)"));
    if (!path.isEmpty()) openData(path);
  });
  connect(fit_button_, &QPushButton::clicked, this, &BenchFitPanel::startFit);
  connect(take_button_, &QPushButton::clicked, this, &BenchFitPanel::takeFit);
}

void BenchFitPanel::setMechanism(const torque::Preset& preset, const torque::ParamValues& values) {
  const bool same_mechanism = preset_ && preset_->mechanism == preset.mechanism;
  if (same_mechanism && preset_->name == preset.name && values == values_) return;
  preset_ = preset;
  values_ = values;
  if (!same_mechanism) {
    mech_ = torque::makeMechanism(preset.mechanism);
    keys_->clear();
    for (const ParamMeta& m : mech_->params()) {
      auto* item = new QListWidgetItem(QString::fromStdString(m.label + " (" + m.key + ")"));
      item->setData(Qt::UserRole, QString::fromStdString(m.key));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(m.key == "k" ? Qt::Checked : Qt::Unchecked);  // a spring is a start
      keys_->addItem(item);
    }
  }
  if (fit_ && fit_->params.size() != values_.size()) fit_.reset();
  take_button_->setEnabled(fit_.has_value());
  redraw();
}

bool BenchFitPanel::openData(const QString& path) {
  try {
    data_ = torque::readMeasuredCurve(path.toStdString());
  } catch (const InputError& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  data_name_ = QFileInfo(path).fileName();
  fit_.reset();
  take_button_->setEnabled(false);
  file_label_->setText(tr("%1: %2 points").arg(path).arg(data_->theta_rad.size()));
  showMessage(data_->warnings.empty() ? QString() : QString::fromStdString(data_->warnings.front()),
              false);
  redraw();
  return true;
}

void BenchFitPanel::chooseKeys(const std::vector<std::string>& keys) {
  for (int i = 0; i < keys_->count(); ++i) {
    QListWidgetItem* item = keys_->item(i);
    const std::string key = item->data(Qt::UserRole).toString().toStdString();
    item->setCheckState(std::find(keys.begin(), keys.end(), key) != keys.end() ? Qt::Checked
                                                                               : Qt::Unchecked);
  }
}

std::vector<std::string> BenchFitPanel::chosenKeys() const {
  std::vector<std::string> keys;
  for (int i = 0; i < keys_->count(); ++i)
    if (keys_->item(i)->checkState() == Qt::Checked)
      keys.push_back(keys_->item(i)->data(Qt::UserRole).toString().toStdString());
  return keys;
}

bool BenchFitPanel::startFit() {
  if (!mech_ || !data_) {
    showMessage(tr("Open a bench CSV first."), true);
    return false;
  }
  const std::vector<std::string> keys = chosenKeys();
  if (keys.empty()) {
    showMessage(tr("Tick at least one parameter to fit."), true);
    return false;
  }
  showMessage({}, false);
  auto result = std::make_shared<torque::FitResult>();
  const std::shared_ptr<const torque::Mechanism> mech = torque::makeMechanism(preset_->mechanism);
  const torque::ParamValues start = values_;
  const torque::MeasuredCurve measured = *data_;
  take_button_->setEnabled(false);
  fit_button_->setEnabled(false);
  task_->start(
      tr("Fitting %1 to %2…").arg(QString::number(keys.size()) + tr(" parameter(s)"), data_name_),
      [mech, start, keys, measured, result](const Progress& progress) {
        torque::FitOptions opt;
        opt.lsq.progress = progress;
        *result = torque::fitToMeasured(*mech, start, keys, measured, opt);
      },
      [this, result, start](std::exception_ptr error) {
        fit_button_->setEnabled(true);
        try {
          if (error) std::rethrow_exception(error);
          if (start != values_) {  // the project changed while it ran: the fit is of old values
            showMessage(tr("The generator changed while fitting; fit again."), false);
            return;
          }
          fit_ = *result;
          take_button_->setEnabled(true);
        } catch (const Cancelled&) {
          showMessage(tr("Fit cancelled: the project keeps its values."), false);
        } catch (const std::exception& e) {
          showMessage(QString::fromStdString(e.what()), true);
        }
        redraw();
      });
  return true;
}

void BenchFitPanel::takeFit() {
  if (!fit_ || !mech_) return;
  QStringList keys;
  for (const std::string& k : fit_->keys) keys << QString::fromStdString(k);
  emit edited(tr("Fit %1 to %2").arg(keys.join(", "), data_name_));
}

QString BenchFitPanel::message() const {
  return messageLineText(message_);
}

void BenchFitPanel::showMessage(const QString& text, bool error) {
  showMessageLine(message_, text, error);
}

void BenchFitPanel::redraw() {
  if (!mech_) return;
  const torque::Curve now = curveOf(*mech_, values_);
  if (now.valid())
    plot_->setCurve("model", tr("Model now"), toDegrees(now.theta_rad), now.torque_Nm,
                    QPen(kGrey, 1.6, Qt::DashLine));
  else
    plot_->removeCurve("model");
  if (data_)
    plot_->setPoints("measured", tr("Measured (%1)").arg(data_name_), toDegrees(data_->theta_rad),
                     data_->torque_Nm, kGreen, QScatterSeries::MarkerShapeRectangle);
  const torque::ParamValues& shown = fit_ ? fit_->params : values_;
  const torque::Curve fitted = fit_ ? curveOf(*mech_, fit_->params) : torque::Curve{};
  if (fit_ && fitted.valid())
    plot_->setCurve("fitted", tr("Fitted"), toDegrees(fitted.theta_rad), fitted.torque_Nm,
                    QPen(kOrange, 2.5));
  else
    plot_->removeCurve("fitted");
  // Residuals of what is shown: the fit when there is one, else the model now.
  if (data_) {
    const torque::Curve at = mech_->calcCurve(shown, data_->theta_rad);
    if (at.valid()) {
      std::vector<double> r(at.torque_Nm.size());
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = at.torque_Nm[i] - data_->torque_Nm[i];
      residuals_->setPoints("residual", fit_ ? tr("Fitted − measured") : tr("Model − measured"),
                            toDegrees(data_->theta_rad), r, fit_ ? kOrange : kGrey);
      residuals_->setCurve("zero", tr("Zero"), {0.0, 180.0}, {0.0, 0.0}, QPen(kGrey, 1.0));
    }
    const torque::MeasuredComparison before = [&] {
      try {
        return torque::compareToMeasured(*mech_, values_, *data_);
      } catch (const InputError&) {
        return torque::MeasuredComparison{};
      }
    }();
    QString text = tr("Model now: RMS %1 N·m, worst %2 N·m over %3 points.")
                       .arg(before.rms_Nm, 0, 'f', 3)
                       .arg(before.max_abs_Nm, 0, 'f', 3)
                       .arg(before.points);
    if (fit_)
      text += "<br>" +
              tr("<b>Fitted: RMS %1 N·m</b>, worst %2 N·m (%3 iterations).")
                  .arg(fit_->rms_Nm, 0, 'f', 3)
                  .arg(fit_->max_abs_Nm, 0, 'f', 3)
                  .arg(fit_->iterations) +
              fittedText(*mech_, values_, *fit_);
    result_->setText(text);
  }
}

project::Project BenchFitPanel::applyTo(project::Project project) const {
  if (!fit_ || !preset_) return project;
  return project::withMechanism(std::move(project), *preset_, fit_->params);
}

}  // namespace exo::widgets
