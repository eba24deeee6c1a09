#include "exo/widgets/rom_panel.hpp"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "exo/common/check.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/reference.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/param_form.hpp"

namespace exo::widgets {

RomPanel::RomPanel(QWidget* parent) : QWidget(parent) {
  form_ = new ParamForm(rom::romDesignParams());
  form_->setObjectName("rom_form");
  plot_ = new CurvePlot;
  plot_->setObjectName("rom_plot");
  plot_->setMinimumSize(360, 300);
  plot_->setAxes(tr("Simulated range of motion (area below the curve)"),
                 tr("Horizontal flexion/extension θh (deg)"), -90.0, 90.0,
                 tr("Highest sagittal flexion θs (deg)"));
  summary_ = new QLabel;
  summary_->setObjectName("rom_summary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);

  auto* design_box = new QGroupBox(tr("Shoulder structure of the exoskeleton"));
  auto* dl = new QVBoxLayout(design_box);
  dl->addWidget(form_);
  dl->addWidget(summary_);
  dl->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(design_box);
  layout->addWidget(plot_, 1);
  connect(form_, &ParamForm::changed, this, [this](int index) {
    recompute();
    emit edited(index);
  });
  recompute();
}

void RomPanel::setDesign(const rom::RomDesign& design) {
  form_->setValues(rom::toValues(design));
  recompute();
}

rom::RomDesign RomPanel::design() const {
  return rom::romDesignFromValues(form_->values());  // romDesignParams() order
}

void RomPanel::recompute() {
  const rom::ExoJointLimits limits;
  try {
    const rom::RomDesign d = design();
    rom::calcRomMapInto(d, limits, rom::makeRomGrid(degToRad(1.0)), map_);
    const rom::RomRanges ranges = rom::calcRomRanges(d, limits);
    std::vector<double> x, y;
    for (std::size_t i = 0; i < map_.h_rad.size(); ++i)
      if (map_.envelope_valid[i]) {
        x.push_back(radToDeg(map_.h_rad[i]));
        y.push_back(radToDeg(map_.envelope_s_rad[i]));
      }
    plot_->setCurve("envelope", tr("Simulated envelope"), x, y, QPen(QColor(0x2c, 0xa0, 0x2c), 2.5));
    const auto& measured = rom::measuredRomHitPose().rows;
    const double sagittal_with = radToDeg(measured.at(0).with_rad);
    plot_->setCurve("measured", tr("Measured (%1°)").arg(sagittal_with, 0, 'f', 1),
                    {-90.0, 90.0}, {sagittal_with, sagittal_with}, QPen(Qt::darkGray, 1.5, Qt::DashLine));
    plot_->setCurve("safety", tr("170° safety limit"), {-90.0, 90.0}, {170.0, 170.0},
                    QPen(QColor(0xd6, 0x27, 0x28), 1.0, Qt::DotLine));
    QString rows;
    for (const auto& r : measured)
      rows += tr("<tr><td>%1</td><td align='right'>%2°</td></tr>")
                  .arg(QString::fromStdString(r.label))
                  .arg(radToDeg(r.with_rad), 0, 'f', 1);
    summary_->setText(
        tr("<h3>Simulated</h3><table cellspacing='3'>"
           "<tr><td>Sagittal flexion</td><td align='right'><b>%1°</b></td></tr>"
           "<tr><td>Horizontal span</td><td align='right'><b>%2°</b></td></tr>"
           "<tr><td>Free poses</td><td align='right'>%3 %</td></tr></table>"
           "<h3>Measured with HIT-POSE (seed 001)</h3><table cellspacing='3'>%4</table>")
            .arg(radToDeg(ranges.sagittal_max.angle_rad), 0, 'f', 1)
            .arg(radToDeg(ranges.horizontalRange()), 0, 'f', 1)
            .arg(100.0 * map_.free_fraction, 0, 'f', 1)
            .arg(rows));
  } catch (const InputError& e) {
    plot_->removeCurve("envelope");
    summary_->setText("<p style='color:#b00020'>" + QString::fromStdString(e.what()).toHtmlEscaped() + "</p>");
  }
}

}  // namespace exo::widgets
