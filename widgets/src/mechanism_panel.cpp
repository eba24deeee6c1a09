#include "exo/widgets/mechanism_panel.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/project/edits.hpp"
#include "exo/torque/pulley_beta.hpp"
#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {

MechanismPanel::MechanismPanel(std::vector<torque::Preset> presets, QWidget* parent)
    : QWidget(parent), presets_(std::move(presets)) {
  preset_box_ = new QComboBox;
  preset_box_->setObjectName("preset");
  // Titles are long: the dock keeps its width, the list shows them whole.
  preset_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  preset_box_->setMinimumContentsLength(22);
  fillPresetBox();
  preset_menu_ = new QMenu(this);
  preset_menu_->setObjectName("preset_menu");
  preset_actions_ = new QToolButton;
  preset_actions_->setObjectName("preset_actions");
  preset_actions_->setText(tr("Presets"));
  preset_actions_->setToolTip(
      tr("Save the current device as your own preset, rename or delete "
         "your presets"));
  preset_actions_->setMenu(preset_menu_);
  preset_actions_->setPopupMode(QToolButton::InstantPopup);
  description_ = new QLabel;
  description_->setObjectName("preset_description");
  description_->setWordWrap(true);
  setTone(description_, Tone::kMuted);
  reset_ = new QPushButton(tr("Reset to preset"));
  reset_->setObjectName("reset_preset");
  message_ = new QLabel;
  message_->setObjectName("mechanism_message");
  message_->setWordWrap(true);
  setTone(message_, Tone::kError);
  message_->hide();

  // Inverse design for the rope generators: beta that puts the PATA at the task's angle (the
  // task angle is the project's, edited in the Task group of the wearer panel).
  solve_beta_ = new QPushButton;
  solve_beta_->setObjectName("solve_beta");
  solve_beta_->setToolTip(
      tr("Solve for the pulley angle β whose peak assistive torque angle is the "
         "task angle (set in the Task group)"));
  task_row_ = new QWidget;
  auto* task_layout = new QHBoxLayout(task_row_);
  task_layout->setContentsMargins(0, 0, 0, 0);
  task_layout->addWidget(solve_beta_);
  task_layout->addStretch(1);
  setTaskAngle(task_angle_rad_);

  auto* box = new QGroupBox(tr("Torque generator"));
  auto* layout = new QVBoxLayout(box);
  auto* top = new QFormLayout;
  auto* preset_row = new QHBoxLayout;
  preset_row->addWidget(preset_box_, 1);
  preset_row->addWidget(preset_actions_);
  top->addRow(tr("Preset"), preset_row);
  layout->addLayout(top);
  layout->addWidget(description_);
  form_holder_ = new QVBoxLayout;
  layout->addLayout(form_holder_);
  layout->addWidget(task_row_);
  layout->addWidget(reset_);
  layout->addWidget(message_);
  sensitivity_ = new QLabel;
  sensitivity_->setObjectName("sensitivities");
  sensitivity_->setTextFormat(Qt::RichText);
  sensitivity_box_ = new QGroupBox(tr("What one step of each editor does"));
  auto* sl = new QVBoxLayout(sensitivity_box_);
  sl->addWidget(sensitivity_);
  sensitivity_box_->hide();
  auto* outer = new QVBoxLayout(this);
  outer->addWidget(box);
  outer->addWidget(sensitivity_box_);
  outer->addStretch(1);

  if (!presets_.empty()) {
    mechanism_ = torque::makeMechanism(presets_.front().mechanism);
    rebuildForm(presets_.front().params);
  }
  connect(preset_box_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0) return;
    current_ = static_cast<std::size_t>(index);
    mechanism_ = torque::makeMechanism(preset().mechanism);
    rebuildForm(preset().params);
    emit edited(tr("Choose preset %1").arg(QString::fromStdString(preset().title)));
  });
  connect(solve_beta_, &QPushButton::clicked, this, [this] {
    try {
      const torque::BetaSolution sol =
          torque::solveBetaForPata(*mechanism_, values(), task_angle_rad_);
      ParamEditor* beta = form_->editor("beta");
      const QSignalBlocker block(form_);
      beta->setValueSi(sol.beta_rad);
      setMessage({});
      emit edited(tr("Set β for a %1° task").arg(radToDeg(task_angle_rad_), 0, 'f', 0));
    } catch (const std::exception& e) {
      setMessage(QString::fromStdString(e.what()));
    }
  });
  connect(reset_, &QPushButton::clicked, this, [this] {
    if (values() == preset().params) return;
    form_->setValues(preset().params);
    emit edited(tr("Reset to preset"));
  });
}

void MechanismPanel::fillPresetBox() {
  const QSignalBlocker block(preset_box_);
  preset_box_->clear();
  for (const auto& p : presets_) {
    // The title for people, the name for the command line (issue 11).
    preset_box_->addItem(QString::fromStdString(p.title.empty() ? p.name : p.title),
                         QString::fromStdString(p.name));
    preset_box_->setItemData(
        preset_box_->count() - 1,
        tr("%1\nOn the command line: --preset %2")
            .arg(QString::fromStdString(p.title), QString::fromStdString(p.name)),
        Qt::ToolTipRole);
  }
}

void MechanismPanel::setPresets(std::vector<torque::Preset> presets) {
  const std::string name = presets_.empty() ? std::string() : preset().name;
  const torque::ParamValues keep = values();
  presets_ = std::move(presets);
  fillPresetBox();
  current_ = 0;
  if (presets_.empty()) return;
  if (!select(name, keep)) {
    mechanism_ = torque::makeMechanism(presets_.front().mechanism);
    {
      const QSignalBlocker block(preset_box_);
      preset_box_->setCurrentIndex(0);
    }
    rebuildForm(presets_.front().params);
  }
}

const torque::Preset& MechanismPanel::preset() const {
  return presets_.at(current_);
}

torque::ParamValues MechanismPanel::values() const {
  return form_ ? form_->values() : torque::ParamValues{};
}

bool MechanismPanel::select(const std::string& name, const torque::ParamValues& values) {
  for (std::size_t i = 0; i < presets_.size(); ++i) {
    if (presets_[i].name != name) continue;
    auto mech = torque::makeMechanism(presets_[i].mechanism);
    if (!values.empty() && values.size() != mech->params().size()) return false;
    {
      const QSignalBlocker block(preset_box_);
      preset_box_->setCurrentIndex(static_cast<int>(i));
    }
    const bool same_mechanism = current_ == i && form_;
    current_ = i;
    mechanism_ = std::move(mech);
    const torque::ParamValues& v = values.empty() ? presets_[i].params : values;
    if (same_mechanism)
      form_->setValues(v);
    else
      rebuildForm(v);
    return true;
  }
  return false;
}

void MechanismPanel::setTaskAngle(double task_rad) {
  task_angle_rad_ = task_rad;
  solve_beta_->setText(tr("Set β for the %1° task").arg(radToDeg(task_rad), 0, 'f', 0));
}

void MechanismPanel::setDerived(const std::vector<std::string>& keys, const QString& why) {
  derived_ = keys;
  derived_why_ = why;
  if (form_) rebuildForm(values());
}

void MechanismPanel::setSensitivities(const std::vector<torque::Sensitivity>& sensitivities) {
  if (sensitivities.empty() || !mechanism_) {
    sensitivity_box_->hide();
    sensitivity_->clear();
    return;
  }
  // The change per step, signed; a dash when no valid neighbour set gave a derivative.
  auto signed_text = [](bool known, double v, int decimals) {
    if (!known) return QString("—");
    const double shown = std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;  // no "-0.00"
    return (shown > 0.0   ? "+"
            : shown < 0.0 ? "−"
                          : "") +
           QString::number(std::abs(shown), 'f', decimals);
  };
  QString rows =
      tr("<tr><th align='left'>+1 step</th><th align='right'>peak (N·m)</th>"
         "<th align='right'>PATA (°)</th></tr>");
  for (const torque::Sensitivity& s : sensitivities) {
    const ParamMeta* m = findParam(mechanism_->params(), s.key);
    if (!m) continue;
    const double step = m->step;  // SI: one click of the editor
    rows += QString("<tr><td>%1 %2 %3</td><td align='right'>%4</td><td align='right'>%5</td></tr>")
                .arg(QString::fromStdString(m->symbol).toHtmlEscaped())
                .arg(QString::number(m->unit.toDisplay(step), 'g', 3))
                .arg(QString::fromStdString(m->unit.symbol).toHtmlEscaped())
                .arg(signed_text(s.dpeak_Nm.has_value(), s.dpeak_Nm.value_or(0.0) * step, 2),
                     signed_text(s.dpata_rad.has_value(),
                                 radToDeg(s.dpata_rad.value_or(0.0) * step), 1));
  }
  sensitivity_->setText("<table cellspacing='4'>" + rows + "</table>");
  sensitivity_box_->show();
}

void MechanismPanel::setMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

void MechanismPanel::rebuildForm(const torque::ParamValues& values) {
  delete form_;
  form_ = new ParamForm(mechanism_->params(), nullptr, ParamForm::Sliders::Under);
  form_->setObjectName("mechanism_form");
  form_->setValues(values);
  form_holder_->addWidget(form_);
  for (const std::string& key : derived_)
    if (ParamEditor* e = form_->editor(key)) {
      e->setReadOnly(true);
      e->setButtonSymbols(QAbstractSpinBox::NoButtons);
      e->setToolTip(derived_why_);
      if (QSlider* slider = form_->slider(key)) slider->setEnabled(false);
    }
  task_row_->setVisible(form_->editor("beta") != nullptr);
  description_->setText(
      tr("On the command line: --preset %1").arg(QString::fromStdString(preset().name)));
  description_->setToolTip(
      QString::fromStdString(preset().description + "\n\nSource: " + preset().source));
  connect(form_, &ParamForm::dragStarted, this, &MechanismPanel::dragStarted);
  connect(form_, &ParamForm::dragFinished, this, &MechanismPanel::dragFinished);
  connect(form_, &ParamForm::changed, this, [this](int index) {
    emit edited(tr("Change %1")
                    .arg(QString::fromStdString(
                        mechanism_->params()[static_cast<std::size_t>(index)].label)));
  });
}

project::Project MechanismPanel::applyTo(project::Project project) const {
  if (presets_.empty()) return project;
  return project::withMechanism(std::move(project), preset(), values());
}

}  // namespace exo::widgets
