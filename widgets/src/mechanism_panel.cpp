#include "exo/widgets/mechanism_panel.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "exo/widgets/param_form.hpp"

namespace exo::widgets {

MechanismPanel::MechanismPanel(std::vector<torque::Preset> presets, QWidget* parent)
    : QWidget(parent), presets_(std::move(presets)) {
  preset_box_ = new QComboBox;
  preset_box_->setObjectName("preset");
  for (const auto& p : presets_)
    preset_box_->addItem(QString::fromStdString(p.name), QString::fromStdString(p.name));
  description_ = new QLabel;
  description_->setObjectName("preset_description");
  description_->setWordWrap(true);
  description_->setStyleSheet("color: #555;");
  reset_ = new QPushButton(tr("Reset to preset"));
  reset_->setObjectName("reset_preset");
  message_ = new QLabel;
  message_->setObjectName("mechanism_message");
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00020;");
  message_->hide();

  auto* box = new QGroupBox(tr("Torque generator"));
  auto* layout = new QVBoxLayout(box);
  auto* top = new QFormLayout;
  top->addRow(tr("Preset"), preset_box_);
  layout->addLayout(top);
  layout->addWidget(description_);
  form_holder_ = new QVBoxLayout;
  layout->addLayout(form_holder_);
  layout->addWidget(reset_);
  layout->addWidget(message_);
  auto* outer = new QVBoxLayout(this);
  outer->addWidget(box);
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
    emit changed(tr("Choose preset %1").arg(QString::fromStdString(preset().name)));
  });
  connect(reset_, &QPushButton::clicked, this, [this] {
    if (values() == preset().params) return;
    form_->setValues(preset().params);
    emit changed(tr("Reset to preset"));
  });
}

const torque::Preset& MechanismPanel::preset() const { return presets_.at(current_); }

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
    if (same_mechanism) form_->setValues(v);
    else rebuildForm(v);
    return true;
  }
  return false;
}

void MechanismPanel::setMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

void MechanismPanel::rebuildForm(const torque::ParamValues& values) {
  delete form_;
  form_ = new ParamForm(mechanism_->params());
  form_->setObjectName("mechanism_form");
  form_->setValues(values);
  form_holder_->addWidget(form_);
  description_->setText(QString::fromStdString(preset().title));
  description_->setToolTip(QString::fromStdString(preset().description + "\n\nSource: " + preset().source));
  connect(form_, &ParamForm::changed, this, [this](int index) {
    emit changed(tr("Change %1").arg(QString::fromStdString(
        mechanism_->params()[static_cast<std::size_t>(index)].label)));
  });
}

}  // namespace exo::widgets
