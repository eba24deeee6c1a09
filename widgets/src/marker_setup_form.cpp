#include "exo/widgets/marker_setup_form.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QSignalBlocker>
#include <QSpinBox>

#include "exo/imaging/marker_params.hpp"
#include "exo/widgets/param_editor.hpp"

namespace exo::widgets {

using imaging::MarkedSegment;

MarkerSetupForm::MarkerSetupForm(QWidget* parent) : QWidget(parent) {
  const imaging::MarkerSetup defaults;
  dict_ = new QComboBox;
  dict_->setObjectName("marker_dictionary");
  for (const auto& d : imaging::listMarkerDictionaries())
    dict_->addItem(QString::fromStdString(d.name));
  dict_->setCurrentText(QString::fromStdString(defaults.dictionary));
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Dictionary"), dict_);
  for (int i = 0; i < imaging::kMarkedSegmentCount; ++i) {
    const auto seg = static_cast<MarkedSegment>(i);
    auto* box = new QSpinBox;
    box->setObjectName(QString::fromStdString("marker_id_" + imaging::toString(seg)));
    box->setValue(defaults.idOf(seg));
    ids_[static_cast<std::size_t>(i)] = box;
    QString label = QString::fromStdString(imaging::toLabel(seg));
    label[0] = label[0].toUpper();
    form->addRow(tr("%1 id").arg(label), box);
    connect(box, &QSpinBox::valueChanged, this, [this] {
      if (!silent_) emit changed();
    });
  }
  facing_ = new QComboBox;
  facing_->setObjectName("marker_facing");
  facing_->addItem(tr("Right (camera sees the right side)"), "right");
  facing_->addItem(tr("Left (camera sees the left side)"), "left");
  form->addRow(tr("Wearer faces"), facing_);
  size_ = new ParamEditor(imaging::markerSizeParam());
  size_->setObjectName("marker_size");
  addParamRow(form, tr("Printed size"), size_);
  onDictionaryChanged();
  connect(dict_, &QComboBox::currentTextChanged, this, [this] {
    onDictionaryChanged();
    if (!silent_) emit changed();
  });
  connect(facing_, &QComboBox::currentIndexChanged, this, [this] {
    if (!silent_) emit changed();
  });
}

void MarkerSetupForm::onDictionaryChanged() {
  const auto& info = imaging::findMarkerDictionary(dict_->currentText().toStdString());
  const bool was = silent_;
  silent_ = true;  // clamping the ids to the new range is part of this one change
  for (QSpinBox* box : ids_) {
    box->setRange(0, info.size - 1);
    box->setToolTip(
        tr("%1 has ids 0 to %2").arg(QString::fromStdString(info.name)).arg(info.size - 1));
  }
  silent_ = was;
}

imaging::MarkerSetup MarkerSetupForm::setup() const {
  imaging::MarkerSetup s;
  s.dictionary = dict_->currentText().toStdString();
  for (std::size_t i = 0; i < ids_.size(); ++i) s.ids[i] = ids_[i]->value();
  s.facing = imaging::parseFacing(facing_->currentData().toString().toStdString());
  return s;
}

void MarkerSetupForm::setSetup(const imaging::MarkerSetup& setup) {
  silent_ = true;
  dict_->setCurrentText(
      QString::fromStdString(imaging::findMarkerDictionary(setup.dictionary).name));
  onDictionaryChanged();
  silent_ = true;
  for (std::size_t i = 0; i < ids_.size(); ++i) ids_[i]->setValue(setup.ids[i]);
  facing_->setCurrentIndex(setup.facing == imaging::Facing::Right ? 0 : 1);
  silent_ = false;
}

double MarkerSetupForm::markerSizeM() const {
  return size_->valueSi();
}

}  // namespace exo::widgets
