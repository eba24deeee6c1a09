#include "exo/widgets/param_form.hpp"

#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "exo/widgets/param_editor.hpp"

namespace exo::widgets {

namespace {
constexpr int kMaxSliderSteps = 2000;  ///< finer metadata steps are grouped (a slider is coarse)

int sliderSteps(const ParamMeta& m) {
  const double n = m.step > 0.0 ? std::round((m.max_value - m.min_value) / m.step) : 100.0;
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxSliderSteps)));
}
}  // namespace

ParamForm::ParamForm(std::vector<ParamMeta> metas, QWidget* parent, Sliders sliders)
    : QWidget(parent), metas_(std::move(metas)) {
  auto* layout = new QFormLayout(this);
  for (std::size_t i = 0; i < metas_.size(); ++i) {
    const ParamMeta& m = metas_[i];
    auto* e = new ParamEditor(m);
    QString label = QString::fromStdString(m.label);
    if (!m.symbol.empty()) label += QString::fromStdString("  (" + m.symbol + ")");
    auto* l = new QLabel(label);
    l->setToolTip(QString::fromStdString(m.description));
    editors_.push_back(e);
    // The field, its slider, and its message line (issue 9).
    addParamRow(layout, l, e, sliders == Sliders::Under ? makeSlider(i) : nullptr);
    connect(e, &ParamEditor::valueSiChanged, this, [this, i] {
      showOnSlider(i);
      emit changed(static_cast<int>(i));
    });
    showOnSlider(i);
  }
}

namespace {
// The label column of a form's rows.
QList<QWidget*> rowLabels(const QWidget& form) {
  QList<QWidget*> out;
  if (auto* fl = qobject_cast<QFormLayout*>(form.layout()))
    for (int r = 0; r < fl->rowCount(); ++r)
      if (QLayoutItem* item = fl->itemAt(r, QFormLayout::LabelRole); item && item->widget())
        out.append(item->widget());
  return out;
}
}  // namespace

void ParamForm::alignLabelsWith(const ParamForm& other) {
  int width = 0;
  for (const QWidget* l : rowLabels(other)) width = std::max(width, l->sizeHint().width());
  for (QWidget* l : rowLabels(*this)) l->setMinimumWidth(std::max(width, l->minimumWidth()));
}

QSlider* ParamForm::makeSlider(std::size_t i) {
  const ParamMeta& m = metas_[i];
  auto* s = new QSlider(Qt::Horizontal);
  s->setObjectName(QString::fromStdString(m.key) + "_slider");
  s->setRange(0, sliderSteps(m));
  s->setToolTip(tr("Drag to see the curves follow; one drag is one undo step"));
  s->setFocusPolicy(Qt::NoFocus);  // the keyboard edits the field above it
  sliders_.resize(metas_.size(), nullptr);
  sliders_[i] = s;
  connect(s, &QSlider::sliderPressed, this, [this, i] { emit dragStarted(static_cast<int>(i)); });
  connect(s, &QSlider::sliderReleased, this, [this, i] { emit dragFinished(static_cast<int>(i)); });
  connect(s, &QSlider::valueChanged, this, [this, i](int position) {
    const ParamMeta& meta = metas_[i];
    double v =
        meta.min_value + (meta.max_value - meta.min_value) * position / sliders_[i]->maximum();
    if (meta.step > 0.0)  // on the metadata's steps, as the field's arrows would put it
      v = std::clamp(meta.min_value + std::round((v - meta.min_value) / meta.step) * meta.step,
                     meta.min_value, meta.max_value);
    editors_[i]->setValueSi(v);
  });
  return s;
}

void ParamForm::showOnSlider(std::size_t i) {
  if (i >= sliders_.size() || !sliders_[i]) return;
  QSlider* s = sliders_[i];
  const ParamMeta& m = metas_[i];
  const double span = m.max_value - m.min_value;
  const double t = span > 0.0 ? (editors_[i]->valueSi() - m.min_value) / span : 0.0;
  const QSignalBlocker block(s);
  s->setValue(static_cast<int>(std::lround(t * s->maximum())));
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
    showOnSlider(i);
  }
}

QSlider* ParamForm::slider(const std::string& key) const {
  for (std::size_t i = 0; i < metas_.size() && i < sliders_.size(); ++i)
    if (metas_[i].key == key) return sliders_[i];
  return nullptr;
}

ParamEditor* ParamForm::editor(const std::string& key) const {
  for (std::size_t i = 0; i < metas_.size(); ++i)
    if (metas_[i].key == key) return editors_[i];
  return nullptr;
}

}  // namespace exo::widgets
