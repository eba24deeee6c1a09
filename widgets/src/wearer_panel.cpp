#include "exo/widgets/wearer_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "exo/widgets/param_editor.hpp"

namespace exo::widgets {

namespace {
QString labelFor(const ParamMeta& m) { return QString::fromStdString(m.label); }
}  // namespace

WearerPanel::WearerPanel(QWidget* parent) : QWidget(parent) {
  const auto& wp = wearerParams();
  const auto& lp = loadCaseParams();
  height_ = new ParamEditor(wp[0]);
  mass_ = new ParamEditor(wp[1]);
  sex_ = new QComboBox;
  sex_->setObjectName("sex");
  sex_->addItem(tr("Male"), QStringLiteral("m"));
  sex_->addItem(tr("Female"), QStringLiteral("f"));
  table_ = new QComboBox;
  table_->setObjectName("table");
  table_->addItem(tr("Winter (2009)"), QStringLiteral("winter"));
  table_->addItem(tr("de Leva (1996)"), QStringLiteral("deleva"));
  table_->setToolTip(tr("Segment table for masses, lengths and centres of mass"));

  elbow_ = new ParamEditor(lp[0]);
  tool_mass_ = new ParamEditor(lp[1]);
  tool_at_hand_ = new QCheckBox(tr("at the hand's centre of mass"));
  tool_at_hand_->setObjectName("tool_at_hand");
  tool_at_hand_->setChecked(true);
  tool_distance_ = new ParamEditor(lp[2]);
  tool_distance_->setEnabled(false);
  device_mass_ = new ParamEditor(lp[3]);
  device_distance_ = new ParamEditor(lp[4]);

  auto* wearer_box = new QGroupBox(tr("Wearer"));
  auto* wf = new QFormLayout(wearer_box);
  wf->addRow(labelFor(wp[0]), height_);
  wf->addRow(labelFor(wp[1]), mass_);
  wf->addRow(tr("Sex"), sex_);
  wf->addRow(tr("Segment table"), table_);

  auto* task_box = new QGroupBox(tr("Task"));
  auto* tf = new QFormLayout(task_box);
  tf->addRow(labelFor(lp[0]), elbow_);
  tf->addRow(labelFor(lp[1]), tool_mass_);
  tf->addRow(tr("Tool position"), tool_at_hand_);
  tf->addRow(labelFor(lp[2]), tool_distance_);

  auto* device_box = new QGroupBox(tr("Arm-borne device part"));
  auto* df = new QFormLayout(device_box);
  df->addRow(labelFor(lp[3]), device_mass_);
  df->addRow(labelFor(lp[4]), device_distance_);

  message_ = new QLabel;
  message_->setObjectName("message");
  message_->setWordWrap(true);
  message_->hide();

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(wearer_box);
  layout->addWidget(task_box);
  layout->addWidget(device_box);
  layout->addWidget(message_);
  layout->addStretch(1);

  last_wearer_ = wearerSpec();
  last_load_ = loadCase();
  for (ParamEditor* e : {height_, mass_, elbow_, tool_mass_, tool_distance_, device_mass_, device_distance_})
    connect(e, &ParamEditor::valueSiChanged, this, &WearerPanel::emitIfChanged);
  connect(sex_, &QComboBox::currentIndexChanged, this, &WearerPanel::emitIfChanged);
  connect(table_, &QComboBox::currentIndexChanged, this, &WearerPanel::emitIfChanged);
  connect(tool_at_hand_, &QCheckBox::toggled, this, [this](bool at_hand) {
    tool_distance_->setEnabled(!at_hand);
    emitIfChanged();
  });
}

WearerSpec WearerPanel::wearerSpec() const {
  WearerSpec s;
  s.height_m = height_->valueSi();
  s.mass_kg = mass_->valueSi();
  s.sex = parseSex(sex_->currentData().toString().toStdString());
  s.table = parseSegmentTableId(table_->currentData().toString().toStdString());
  return s;
}

LoadCase WearerPanel::loadCase() const {
  LoadCase l;
  l.elbow_flexion_rad = elbow_->valueSi();
  l.tool_mass_kg = tool_mass_->valueSi();
  if (!tool_at_hand_->isChecked()) l.tool_distance_m = tool_distance_->valueSi();
  if (device_mass_->valueSi() > 0.0)
    l.device_masses.push_back({"device part", device_mass_->valueSi(), device_distance_->valueSi()});
  return l;
}

void WearerPanel::setValues(const WearerSpec& wearer, const LoadCase& load) {
  const QSignalBlocker blockers[] = {QSignalBlocker(height_),      QSignalBlocker(mass_),
                                     QSignalBlocker(sex_),         QSignalBlocker(table_),
                                     QSignalBlocker(elbow_),       QSignalBlocker(tool_mass_),
                                     QSignalBlocker(tool_at_hand_), QSignalBlocker(tool_distance_),
                                     QSignalBlocker(device_mass_), QSignalBlocker(device_distance_)};
  height_->setValueSi(wearer.height_m);
  mass_->setValueSi(wearer.mass_kg);
  sex_->setCurrentIndex(wearer.sex == Sex::Male ? 0 : 1);
  table_->setCurrentIndex(wearer.table == SegmentTableId::Winter2009 ? 0 : 1);
  elbow_->setValueSi(load.elbow_flexion_rad);
  tool_mass_->setValueSi(load.tool_mass_kg);
  tool_at_hand_->setChecked(!load.tool_distance_m.has_value());
  tool_distance_->setEnabled(load.tool_distance_m.has_value());
  if (load.tool_distance_m) tool_distance_->setValueSi(*load.tool_distance_m);
  device_mass_->setValueSi(load.device_masses.empty() ? 0.0 : load.device_masses.front().mass_kg);
  if (!load.device_masses.empty()) device_distance_->setValueSi(load.device_masses.front().distance_m);
  last_wearer_ = wearerSpec();
  last_load_ = loadCase();
}

void WearerPanel::setMessage(const QString& text, bool is_error) {
  message_->setText(text);
  message_->setStyleSheet(is_error ? "color: #b00020;" : "color: #8a5a00;");
  message_->setVisible(!text.isEmpty());
}

void WearerPanel::emitIfChanged() {
  const WearerSpec w = wearerSpec();
  const LoadCase l = loadCase();
  if (w == last_wearer_ && l == last_load_) return;
  last_wearer_ = w;
  last_load_ = l;
  emit changed();
}

}  // namespace exo::widgets
