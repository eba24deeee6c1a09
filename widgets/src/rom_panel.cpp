#include "exo/widgets/rom_panel.hpp"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/project/edits.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/reference.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/rom_plot.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {

RomPanel::RomPanel(QWidget* parent) : QWidget(parent) {
  form_ = new ParamForm(rom::romDesignParams());
  form_->setObjectName("rom_form");
  step_form_ = new ParamForm({rom::romMapStepParam()});
  step_form_->setObjectName("rom_step_form");
  step_form_->alignLabelsWith(*form_);  // its field under the design's fields
  task_ = new LongTask;
  task_->setObjectName("rom_task");
  plot_ = new CurvePlot;
  plot_->setObjectName("rom_plot");
  plot_->setMinimumSize(360, 300);
  setupRomPlot(*plot_);
  new PlotExporter(plot_, [this] { return envelope_; });
  summary_ = new QLabel;
  summary_->setObjectName("rom_summary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);

  auto* design_box = new QGroupBox(tr("Shoulder structure of the exoskeleton"));
  auto* dl = new QVBoxLayout(design_box);
  dl->addWidget(form_);
  dl->addWidget(step_form_);
  dl->addWidget(task_);
  dl->addWidget(summary_);
  dl->addStretch(1);
  design_box->setSizePolicy(QSizePolicy::Maximum,
                            QSizePolicy::Preferred);  // the plot takes the rest
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(design_box);
  layout->addWidget(plot_, 1);
  connect(form_, &ParamForm::changed, this, [this](int index) {
    emit edited(tr("Change %1")
                    .arg(QString::fromStdString(
                        rom::romDesignParams()[static_cast<std::size_t>(index)].label)));
  });
  connect(step_form_, &ParamForm::changed, this, [this](int) { refine(); });
  updateSummary();
}

void RomPanel::setTorqueLimits(const QString& name, std::vector<rom::ZeroTorqueZone> zones,
                               bool valid) {
  torque_name_ = name;
  torque_zones_ = std::move(zones);
  torque_valid_ = valid;
  updateSummary();
}

void RomPanel::setRomResult(const rom::RomMap& map, const rom::RomRanges& ranges,
                            const rom::SafetyCheck& safety, const std::string& error) {
  ++generation_;  // a finer map still running is of the old design
  have_result_ = true;
  rom_error_ = QString::fromStdString(error);
  ranges_ = ranges;
  safety_ = safety;
  if (!error.empty()) {
    task_->cancel();
    clearRom(*plot_);
    envelope_.reset();
    shown_step_rad_ = doc_step_rad_ = 0.0;
    updateSummary();
    return;
  }
  doc_step_rad_ = map.grid.step_rad;
  showMap(map);
  refine();
}

void RomPanel::showMap(const rom::RomMap& map) {
  free_fraction_ = map.free_fraction;
  shown_step_rad_ = map.grid.step_rad;
  showRom(*plot_, map, safety_);
  envelope_ = rom::makeRomEnvelopeTable(map);
  updateSummary();
}

void RomPanel::refine() {
  const double step = step_form_->values()[0];
  if (!have_result_ || !rom_error_.isEmpty() || std::abs(step - doc_step_rad_) < 1e-12) {
    task_->cancel();  // the document's own map is the one wanted
    return;
  }
  // The worker has its own copy of the design; the result lands only if no newer one came.
  const rom::RomDesign d = design();
  auto out = std::make_shared<rom::RomMap>();
  task_->start(
      tr("Map at %1°").arg(radToDeg(step), 0, 'f', 2),
      [d, step, out](const Progress& progress) {
        *out = rom::calcRomMap(d, rom::ExoJointLimits{}, rom::makeRomGrid(step), progress);
      },
      [this, out, generation = generation_](std::exception_ptr error) {
        if (generation != generation_) return;
        if (!error) return showMap(*out);
        updateSummary();  // cancelled or refused: the 1 deg map stays, and says its step
      });
}

QString RomPanel::torqueLimitsHtml(const rom::SafetyCheck& safety) const {
  auto deg = [](double rad) { return QString::number(radToDeg(rad), 'f', 1); };
  QString rows =
      tr("<tr><td>Safety limit (exoskeleton at %1°)</td><td align='right'><b>%2°</b></td></tr>")
          .arg(deg(safety.exo_limit_rad), deg(safety.wearer_limit_rad));
  if (safety.limits_rom)
    rows +=
        tr("<tr><td colspan='2'>The safety limit, not the structure, ends the sagittal "
           "range.</td></tr>");
  if (!torque_valid_) {
    rows += tr(
        "<tr><td colspan='2'>No valid torque generator: no zero-torque zones to show.</td></tr>");
  } else {
    QString zero, negative;
    for (const rom::ZeroTorqueZone& z : torque_zones_) {
      QString& text = z.kind == "negative" ? negative : zero;
      text += (text.isEmpty() ? "" : ", ") +
              tr("%1–%2°").arg(deg(z.wearer_from_rad), deg(z.wearer_to_rad));
    }
    rows += tr("<tr><td>No torque from %1</td><td align='right'><b>%2</b></td></tr>")
                .arg(torque_name_.toHtmlEscaped(), zero.isEmpty() ? tr("nowhere") : zero);
    if (!negative.isEmpty())
      rows +=
          tr("<tr><td>Pulls the arm down</td><td align='right'><b>%1</b></td></tr>").arg(negative);
  }
  return tr("<h3>Torque-side limits (wearer's elevation)</h3><table cellspacing='3'>%1</table>")
      .arg(rows);
}

void RomPanel::setDesign(const rom::RomDesign& design) {
  form_->setValues(rom::toValues(design));
}

rom::RomDesign RomPanel::design() const {
  return rom::romDesignFromValues(form_->values());  // romDesignParams() order
}

void RomPanel::updateSummary() {
  if (!have_result_) {
    summary_->clear();
    return;
  }
  if (!rom_error_.isEmpty()) {
    summary_->setText("<p style='color:" + toneCss(Tone::kError) + "'>" +
                      rom_error_.toHtmlEscaped() + "</p>");
    return;
  }
  {
    const rom::RomRanges& ranges = ranges_;
    const rom::SafetyCheck& safety = safety_;
    const auto& measured = rom::measuredRomHitPose().rows;
    QString rows;
    for (const auto& r : measured)
      rows += tr("<tr><td>%1</td><td align='right'>%2°</td></tr>")
                  .arg(QString::fromStdString(r.label))
                  .arg(radToDeg(r.with_rad), 0, 'f', 1);
    summary_->setText(
        tr("<h3>Simulated</h3><table cellspacing='3'>"
           "<tr><td>Sagittal flexion</td><td align='right'><b>%1°</b></td></tr>"
           "<tr><td>Horizontal span</td><td align='right'><b>%2°</b></td></tr>"
           "<tr><td>Free poses (%6° map)</td><td align='right'>%3 %</td></tr></table>"
           "<h3>Measured with HIT-POSE (seed 001)</h3><table cellspacing='3'>%4</table>%5")
            .arg(radToDeg(ranges.sagittal_max.angle_rad), 0, 'f', 1)
            .arg(radToDeg(ranges.horizontalRange()), 0, 'f', 1)
            .arg(100.0 * free_fraction_, 0, 'f', 1)
            .arg(rows, torqueLimitsHtml(safety))
            .arg(radToDeg(shown_step_rad_), 0, 'f', 2));
  }
}

project::Project RomPanel::applyTo(project::Project project) const {
  return project::withRomDesign(std::move(project), design());
}

}  // namespace exo::widgets
