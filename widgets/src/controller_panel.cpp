// The controller view (controller_panel.hpp). Nothing of the physics is here: the run is
// core/control's runPreview on MotorisedAssistModel (core/torque's motorised generator) over
// core/control's default script; this file only collects the inputs, runs them off the GUI
// thread and draws what came back.

#include "exo/widgets/controller_panel.hpp"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <type_traits>

#include "controller_summary.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/motorised_assist_model.hpp"
#include "exo/control/preview_policy.hpp"
#include "exo/control/preview_setup.hpp"
#include "exo/project/edits.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/widgets/controller_plots.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/param_form.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/theme.hpp"

namespace exo::widgets {

using namespace exo::control;

namespace {

template <class T>
T fromForm(const ParamForm* form, bool (*set)(T&, const std::string&, double)) {
  T p{};
  if constexpr (std::is_same_v<T, LoopParams>) p = defaultLoopParams();
  const std::vector<double> v = form->values();
  for (std::size_t i = 0; i < v.size(); ++i) set(p, form->metas()[i].key, v[i]);
  return p;
}

ParamForm* makeForm(const std::vector<ParamMeta>& metas, const std::vector<double>& values,
                    const char* name) {
  auto* f = new ParamForm(metas);
  f->setObjectName(name);
  f->setValues(values);
  return f;
}

QWidget* scrolled(QWidget* w) {
  auto* area = new QScrollArea;
  area->setWidget(w);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

}  // namespace

bool ControllerInputs::operator==(const ControllerInputs& o) const {
  return wearer.spec == o.wearer.spec && load == o.load && target == o.target &&
         mechanism == o.mechanism && driveParamValues(drive) == driveParamValues(o.drive) &&
         loopParamValues(loop) == loopParamValues(o.loop) &&
         modeParamValues(modes) == modeParamValues(o.modes) && output_Hz == o.output_Hz;
}

ControllerOutcome calcControllerOutcome(const ControllerInputs& in, const Progress& progress) {
  // The policy (checks, the unstable-loop refusal, the paper comparison) is core/control's,
  // the CLI's too; this view only hides a run whose simulated loop failed.
  try {
    const MotorisedAssistModel mechanism(in.mechanism, in.wearer, in.target);  // tau_low: D-PART-8
    PreviewInputs p;
    p.wearer = in.wearer;
    p.load = in.load;
    p.target = in.target;
    p.drive = in.drive;
    p.loop = in.loop;
    p.modes = in.modes;
    p.mechanism = &mechanism;
    p.output_Hz = in.output_Hz;
    p.progress = progress;
    applyScript(makeScript(kDefaultScript), p);
    ControllerOutcome o = runCheckedPreview(p);
    if (!o.error.empty()) o.result.reset();
    return o;
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {
    ControllerOutcome o;
    o.error = e.what();
    return o;
  }
}

ControllerPanel::ControllerPanel(QWidget* parent) : QWidget(parent) {
  loop_form_ = makeForm(loopParams(), loopParamValues(defaultLoopParams()), "controller_loop_form");
  drive_form_ = makeForm(driveParams(), driveParamValues(DriveParams{}), "controller_drive_form");
  mode_form_ = makeForm(modeParams(), modeParamValues(ModeParams{}), "controller_mode_form");
  auto* settings = new QTabWidget;
  settings->setObjectName("controller_settings");
  settings->addTab(scrolled(loop_form_), tr("Position loop"));
  settings->addTab(scrolled(drive_form_), tr("Motor and drive"));
  settings->addTab(scrolled(mode_form_), tr("Mode switch"));

  message_ = new QLabel;
  message_->setObjectName("controller_message");
  message_->setWordWrap(true);
  message_->setTextFormat(Qt::RichText);
  summary_ = new QLabel;
  summary_->setObjectName("controller_summary");
  summary_->setTextFormat(Qt::RichText);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  connect(message_, &QLabel::linkActivated, this, [this](const QString&) {
    shown_for_.reset();  // run the same inputs again after a Cancel
    schedule();
  });
  task_ = new LongTask;
  task_->setObjectName("controller_task");

  plots_ = new ControllerPlots;
  arm_plot_ = plots_->armPlot();
  nut_plot_ = plots_->nutPlot();
  torque_plot_ = plots_->torquePlot();
  power_plot_ = plots_->powerPlot();
  new PlotExporter(plots_, [this]() -> std::optional<CsvTable> {
    if (!shown_ || !shown_->result) return std::nullopt;
    return makePreviewTable(shown_->result->series);
  });

  auto* settings_box = new QGroupBox(tr("Controller of the motorised device"));
  settings_box_ = settings_box;
  auto* sl = new QVBoxLayout(settings_box);
  sl->addWidget(settings, 1);
  summary_area_ = scrolled(summary_);
  auto* left = new QVBoxLayout;
  left->addWidget(settings_box, 2);
  left->addWidget(summary_area_, 3);
  message_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  auto* right = new QVBoxLayout;
  right->addWidget(message_);
  right->addWidget(task_);
  right->addWidget(plots_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 0);
  layout->addLayout(right, 1);
  settings_box->setMinimumWidth(400);
  settings_box->setMaximumWidth(460);

  for (ParamForm* f : {loop_form_, drive_form_, mode_form_})
    connect(f, &ParamForm::changed, this, [this, f](int index) {
      schedule();
      emit edited(
          tr("Change %1")
              .arg(QString::fromStdString(f->metas()[static_cast<std::size_t>(index)].label)));
    });
  setInputs(WearerSpec{}, LoadCase{}, AssistTarget{}, "", {});
}

ControllerPanel::~ControllerPanel() = default;  // the LongTask child stops its run and waits

bool ControllerPanel::busy() const {
  return task_->busy();
}

DriveParams ControllerPanel::drive() const {
  return fromForm<DriveParams>(drive_form_, &setDriveParam);
}
LoopParams ControllerPanel::loop() const {
  return fromForm<LoopParams>(loop_form_, &setLoopParam);
}
ModeParams ControllerPanel::modes() const {
  return fromForm<ModeParams>(mode_form_, &setModeParam);
}

ControllerSettings ControllerPanel::settings() const {
  return {loop(), drive(), modes()};
}

void ControllerPanel::setSettings(const ControllerSettings& s) {
  loop_form_->setValues(loopParamValues(s.loop));  // silent: no changed()
  drive_form_->setValues(driveParamValues(s.drive));
  mode_form_->setValues(modeParamValues(s.modes));
  schedule();
}

void ControllerPanel::setInputs(const WearerSpec& wearer, const LoadCase& load,
                                const AssistTarget& target, const std::string& mechanism_id,
                                const torque::ParamValues& values) {
  const bool applied = applies_;
  const torque::MechanismInfo* info = torque::findMechanismInfo(mechanism_id);
  applies_ = info && info->has_levels;
  if (!applies_ && !applied && mechanism_id == shown_mechanism_id_) {
    emit shown();  // the same message as now: nothing to redraw on every edit (D-BENCH-5)
    return;
  }
  shown_mechanism_id_ = mechanism_id;
  if (!applies_) {
    task_->cancel();
    wanted_.reset();
    shown_.reset();
    shown_for_.reset();
    clearPlots();
    plots_->hide();
    summary_area_->hide();
    settings_box_->setEnabled(false);
    const QString current = mechanism_id.empty()
                                ? tr("no torque generator")
                                : tr("the %1 generator").arg(QString::fromStdString(mechanism_id));
    message_->setText(tr("<h3>The controller preview applies to the motorised generator</h3>"
                         "<p>The project uses %1. The controller (mode switch, PATA capture, motor "
                         "position loop) "
                         "belongs to the semi-active HIT-SASE device of seed 002.</p>"
                         "<p>To preview it, choose the preset <b>motorised_hit_sase</b> in the "
                         "<i>Torque generator</i> panel on the right.</p>")
                          .arg(current));
    summary_->clear();
    emit shown();
    return;
  }
  plots_->show();
  summary_area_->show();
  settings_box_->setEnabled(true);
  ControllerInputs in;
  try {
    in.wearer = makeWearer(wearer);
    checkLoadCase(in.wearer, load);
    in.load = load;
    in.load.task_angle_rad = LoadCase{}.task_angle_rad;  // not the preview's: no rerun for it
    in.target = target;
  } catch (const InputError& e) {
    // The wearer panel reports the rejected input; keep what is shown.
    message_->setText("<p style='color:" + toneCss(Tone::kError) + "'>" +
                      QString::fromStdString(e.what()).toHtmlEscaped() + "</p>");
    return;
  }
  in.mechanism = values;
  wanted_ = in;
  schedule();
}

void ControllerPanel::schedule() {
  if (!wanted_) return;
  wanted_->drive = drive();
  wanted_->loop = loop();
  wanted_->modes = modes();
  if (task_->busy() ? running_for_ && *running_for_ == *wanted_
                    : shown_for_ && *shown_for_ == *wanted_)
    return;    // nothing changed (the window calls this on every edit of the project)
  startRun();  // a run in progress is outdated: the LongTask cancels it and runs this one
}

void ControllerPanel::startRun() {
  const ControllerInputs in = *wanted_;
  running_for_ = in;
  auto out = std::make_shared<ControllerOutcome>();
  message_->setText(tr("<p>Running the controller preview (%1 s of seed 002's sequence)…</p>")
                        .arg(makeScript(kDefaultScript).duration_s, 0, 'f', 0));
  task_->start(
      tr("Controller preview"),
      [in, out](const Progress& progress) { *out = calcControllerOutcome(in, progress); },
      [this, in, out](std::exception_ptr error) {
        running_for_.reset();
        if (!wanted_) return;  // the preview stopped applying meanwhile
        if (LongTask::isCancel(error)) {
          message_->setText(
              tr("<p>Cancelled: the preview of these settings was not finished, and the plots "
                 "show nothing. <a href='run'>Run it again</a>, or change a setting.</p>"));
          clearPlots();
          summary_->clear();
          shown_for_.reset();
          shown_.reset();
          emit shown();
          return;
        }
        // calcControllerOutcome turns every other failure into the outcome's error.
        shown_for_ = in;
        shown_ = std::move(*out);
        present(*shown_);
        emit shown();
      });
}

void ControllerPanel::clearPlots() {
  plots_->clearCurves();
}

void ControllerPanel::present(const ControllerOutcome& o) {
  if (!o.error.empty() || !o.result) {
    clearPlots();
    message_->setText("<p style='color:" + toneCss(Tone::kError) + "'><b>" +
                      QString::fromStdString(o.error).toHtmlEscaped() + "</b></p><p>" +
                      tr("Change the settings on the left (the default gains place a triple pole "
                         "at 30 Hz).") +
                      "</p>");
    summary_->setText(summaryHtml(o));
    return;
  }
  const PreviewResult& r = *o.result;
  plots_->draw(r);
  QString msg =
      tr("<p><b>%1</b> — seed 002's sequence: free mode; −1 with the arm raised and held (PATA "
         "capture); levels 1 → 2 → 3 → 1; −1 (reset); 0 (free).</p>")
          .arg(tr("Controller preview"));
  for (const auto& w : r.warnings)
    msg += "<p style='color:" + toneCss(Tone::kCaution) + "'>" +
           QString::fromStdString(w).toHtmlEscaped() + "</p>";
  message_->setText(msg);
  summary_->setText(summaryHtml(o));
}

QString ControllerPanel::summaryHtml(const ControllerOutcome& o) const {
  return controllerSummaryHtml(o, drive());
}

project::Project ControllerPanel::applyTo(project::Project project) const {
  return project::withController(std::move(project), control::toMap(settings()));
}

}  // namespace exo::widgets
