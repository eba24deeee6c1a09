#include "exo/widgets/mechanism_view.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/widgets/theme.hpp"
#include "mechanism_canvas.hpp"

namespace exo::widgets {
namespace {
constexpr int kTicksPerDeg = 10;  // the scrubber moves in 0.1 deg steps
}

MechanismView::MechanismView(QWidget* parent)
    : QWidget(parent), theta_rad_(degToRad(90.0)), canvas_(new MechanismCanvas) {
  setObjectName("mechanism_view");
  caption_ = new QLabel;
  caption_->setObjectName("mechanism_caption");
  caption_->setWordWrap(true);
  caption_->setTextFormat(Qt::RichText);
  caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  caption_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setObjectName("mechanism_angle");
  slider_->setRange(0, 180 * kTicksPerDeg);
  slider_->setSingleStep(kTicksPerDeg);
  slider_->setPageStep(15 * kTicksPerDeg);
  slider_->setToolTip(
      tr("Arm angle: the shoulder flexion the mechanism is drawn at (0° = arm "
         "down, 180° = straight up)"));
  slider_->setAccessibleName(tr("Arm angle"));
  angle_label_ = new QLabel;
  angle_label_->setObjectName("mechanism_angle_value");
  angle_label_->setMinimumWidth(angle_label_->fontMetrics().horizontalAdvance("θ = 180.0°"));
  auto* scrub = new QHBoxLayout;
  scrub->addWidget(slider_, 1);
  scrub->addWidget(angle_label_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(canvas_, 1);
  layout->addLayout(scrub);
  layout->addWidget(caption_);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    const double theta = degToRad(static_cast<double>(v) / kTicksPerDeg);
    if (std::abs(theta - theta_rad_) < 1e-12) return;
    theta_rad_ = theta;
    redraw();
    emit angleChanged(theta);
  });
  slider_->blockSignals(true);
  slider_->setValue(static_cast<int>(std::lround(radToDeg(theta_rad_) * kTicksPerDeg)));
  slider_->blockSignals(false);
  clearMechanism(tr("No mechanism chosen"));
}

MechanismView::~MechanismView() = default;

void MechanismView::setMechanism(const torque::Preset& preset, const torque::ParamValues& values) {
  if (mech_ && mech_->id() == preset.mechanism && values_ == values && title_ == preset.title)
    return;  // nothing changed: no redraw
  if (!mech_ || mech_->id() != preset.mechanism) mech_ = torque::makeMechanism(preset.mechanism);
  values_ = values;
  title_ = preset.title;
  redraw();
}

void MechanismView::clearMechanism(const QString& why) {
  mech_.reset();
  values_.clear();
  title_.clear();
  drawing_ = {};
  drawing_.theta_rad = theta_rad_;
  drawing_.invalid_reason = why.toStdString();
  redraw();
}

void MechanismView::setAngle(double theta_rad) {
  if (!std::isfinite(theta_rad)) return;
  theta_rad = std::clamp(theta_rad, 0.0, kPi);
  if (std::abs(theta_rad - theta_rad_) < 1e-12) return;
  theta_rad_ = theta_rad;
  slider_->blockSignals(true);  // the scrubber follows; angleChanged is for the user's moves
  slider_->setValue(static_cast<int>(std::lround(radToDeg(theta_rad) * kTicksPerDeg)));
  slider_->blockSignals(false);
  redraw();
}

void MechanismView::redraw() {
  angle_label_->setText(tr("θ = %1°").arg(radToDeg(theta_rad_), 0, 'f', 1));
  if (mech_) {
    drawing_ = torque::buildMechanismDrawing(*mech_, values_, theta_rad_, title_);
    ++draw_count_;
  } else {
    drawing_.theta_rad = theta_rad_;
  }
  canvas_->setDrawing(drawing_);
  if (!drawing_.valid()) {
    caption_->setText("<span style='color:" + toneCss(Tone::kError) + "'>" +
                      QString::fromStdString(drawing_.invalid_reason).toHtmlEscaped() + "</span>");
    caption_->setToolTip({});
    return;
  }
  // Line 0 of the core caption names the device and the angle (the panel names the device: the
  // angle here), line 1 gives the figures, line 2 the design (in the tooltip with line 0).
  const auto line = [this](std::size_t i) {
    return i < drawing_.caption.size() ? QString::fromStdString(drawing_.caption[i]) : QString();
  };
  caption_->setText(tr("<b>θ = %1°</b>: ").arg(radToDeg(theta_rad_), 0, 'f', 1) +
                    line(1).toHtmlEscaped());
  caption_->setToolTip(line(0) + "\n" + line(2));
}

}  // namespace exo::widgets
