#include "exo/widgets/param_form.hpp"

#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>

#include "exo/widgets/param_editor.hpp"

namespace exo::widgets {

ParamForm::ParamForm(std::vector<ParamMeta> metas, QWidget* parent)
    : QWidget(parent), metas_(std::move(metas)) {
  auto* layout = new QFormLayout(this);
  for (std::size_t i = 0; i < metas_.size(); ++i) {
    const ParamMeta& m = metas_[i];
    auto* e = new ParamEditor(m);
    QString label = QString::fromStdString(m.label);
    if (!m.symbol.empty()) label += QString::fromStdString("  (" + m.symbol + ")");
    auto* l = new QLabel(label);
    l->setToolTip(QString::fromStdString(m.description));
    addParamRow(layout, l, e);  // the field and its message line (issue 9)
    editors_.push_back(e);
    connect(e, &ParamEditor::valueSiChanged, this,
            [this, i] { emit changed(static_cast<int>(i)); });
  }
}

std::vector<double> ParamForm::values() const {
  std::vector<double> v;
  v.reserve(editors_.size());
  for (const ParamEditor* e : editors_) v.push_back(e->valueSi());
  return v;
}

void ParamForm::setValues(const std::vector<double>& values_si) {
  for (std::size_t i = 0; i < editors_.size() && i < values_si.size(); ++i) {
    const QSignalBlocker block(editors_[i]);
    editors_[i]->setValueSi(values_si[i]);
  }
}

ParamEditor* ParamForm::editor(const std::string& key) const {
  for (std::size_t i = 0; i < metas_.size(); ++i)
    if (metas_[i].key == key) return editors_[i];
  return nullptr;
}

}  // namespace exo::widgets
