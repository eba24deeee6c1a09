#include "exo/widgets/arm_view_panel.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/scene_painter.hpp"
#include "exo/widgets/scene_view.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {

namespace {
constexpr int kSliderSteps = 10;  // 0.1 deg a step

QSlider* angleSlider(int min_deg, int max_deg, const QString& name) {
  auto* s = new QSlider(Qt::Horizontal);
  s->setObjectName(name);
  s->setRange(min_deg * kSliderSteps, max_deg * kSliderSteps);
  s->setSingleStep(kSliderSteps);
  s->setPageStep(10 * kSliderSteps);
  return s;
}
}  // namespace

ArmViewPanel::ArmViewPanel(QWidget* parent) : QWidget(parent) {
  setObjectName("arm_view_panel");
  caption_ = new QLabel;
  caption_->setObjectName("arm_view_caption");
  caption_->setWordWrap(true);
  caption_->setTextFormat(Qt::RichText);
  view_ = new SceneView;
  note_ = new QLabel;
  note_->setObjectName("arm_view_note");
  note_->setWordWrap(true);
  setTone(note_, Tone::kMuted);
  sagittal_ = angleSlider(0, 180, "sagittal_slider");
  horizontal_ = angleSlider(-90, 90, "horizontal_slider");
  sagittal_value_ = new QLabel;
  horizontal_value_ = new QLabel;
  for (QLabel* l : {sagittal_value_, horizontal_value_}) {
    l->setMinimumWidth(l->fontMetrics().horizontalAdvance("-180.0°  "));
    l->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  reset_ = new QPushButton(tr("Reset view"));
  reset_->setObjectName("reset_view");
  reset_->setToolTip(tr("Back to the starting camera (also Home or a double-click on the view)"));

  auto* controls = new QGridLayout;
  controls->addWidget(new QLabel(tr("Sagittal flexion θs")), 0, 0);
  controls->addWidget(sagittal_, 0, 1);
  controls->addWidget(sagittal_value_, 0, 2);
  controls->addWidget(new QLabel(tr("Horizontal θh")), 1, 0);
  controls->addWidget(horizontal_, 1, 1);
  controls->addWidget(horizontal_value_, 1, 2);
  controls->addWidget(reset_, 0, 3, 2, 1);
  controls->setColumnStretch(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(caption_);
  layout->addWidget(view_, 1);
  layout->addLayout(controls);
  layout->addWidget(note_);

  const QString how =
      tr("Drag to turn the view, Shift+drag or the middle button to move it, the "
         "wheel to zoom, Home or a double-click to reset. The pose follows the "
         "torque view's cursor, a click on the range-of-motion map and the "
         "measured angle.");
  note_->setText(view_->usesOpenGl() ? how : how + " " + view_->fallbackReason() + ".");

  auto fromSliders = [this] {
    setPose({degToRad(horizontal_->value() / double(kSliderSteps)),
             degToRad(sagittal_->value() / double(kSliderSteps))},
            tr("the sliders"));
  };
  connect(sagittal_, &QSlider::valueChanged, this, fromSliders);
  connect(horizontal_, &QSlider::valueChanged, this, fromSliders);
  connect(reset_, &QPushButton::clicked, view_, &SceneView::resetCamera);
  // Like every view: the picture as PNG/SVG/PDF, the pose's points as CSV (D-3D-1).
  new PlotExporter(view_, [this] {
    return std::optional<CsvTable>(makeArmSceneTable(view_->scene(), inputs_.pose));
  });
  inputs_.pose = {0.0, degToRad(90.0)};
  source_ = tr("the sliders");
  setPose(inputs_.pose, source_);
}

void ArmViewPanel::setMeshes(SceneMeshes meshes, const QString& error) {
  meshes_ = std::move(meshes);
  mesh_error_ = error;
  rebuild();
}

void ArmViewPanel::setInputs(const SceneInputs& inputs, const QString& device_title) {
  const rom::ShoulderAngles pose = inputs_.pose;
  inputs_ = inputs;
  inputs_.pose = pose;
  device_title_ = device_title;
  rebuild();
}

void ArmViewPanel::setPose(rom::ShoulderAngles pose, const QString& source) {
  inputs_.pose = pose;
  source_ = source;
  {
    const QSignalBlocker b1(sagittal_), b2(horizontal_);
    sagittal_->setValue(int(std::lround(radToDeg(pose.s_rad) * kSliderSteps)));
    horizontal_->setValue(int(std::lround(radToDeg(pose.h_rad) * kSliderSteps)));
  }
  sagittal_value_->setText(tr("%1°").arg(radToDeg(pose.s_rad), 0, 'f', 1));
  horizontal_value_->setText(tr("%1°").arg(radToDeg(pose.h_rad), 0, 'f', 1));
  rebuild();
}

void ArmViewPanel::rebuild() {
  ArmScene scene = buildArmScene(meshes_, inputs_);
  QString text = tr("<b>%1</b> on the wearer at sagittal flexion %2°, horizontal %3° (from %4).")
                     .arg(device_title_.isEmpty() ? tr("No device") : device_title_.toHtmlEscaped())
                     .arg(radToDeg(inputs_.pose.s_rad), 0, 'f', 1)
                     .arg(radToDeg(inputs_.pose.h_rad), 0, 'f', 1)
                     .arg(source_.toHtmlEscaped());
  if (!mesh_error_.isEmpty())
    text += " <span style='color:" + toneCss(Tone::kError) + "'>" +
            tr("The 3D meshes could not be read: %1").arg(mesh_error_.toHtmlEscaped()) + "</span>";
  else if (!scene.error.empty())
    text += " <span style='color:" + toneCss(Tone::kError) + "'>" +
            tr("The shoulder design is invalid: %1")
                .arg(QString::fromStdString(scene.error).toHtmlEscaped()) +
            "</span>";
  else if (scene.collides)
    text += " <span style='color:" + toneCss(Tone::kError) + "'><b>" + tr("Collides:") + "</b> " +
            describeCollision(scene).toHtmlEscaped() + ".</span>";
  else
    text +=
        " " + tr("The exoskeleton follows (its joints at %1° and %2°; the sleeve slides %3 mm).")
                  .arg(radToDeg(scene.check.exo.h_rad), 0, 'f', 1)
                  .arg(radToDeg(scene.check.exo.s_rad), 0, 'f', 1)
                  .arg(1000.0 * scene.check.slip_m, 0, 'f', 1);
  caption_->setText(text);
  view_->setScene(std::move(scene));
}

}  // namespace exo::widgets
