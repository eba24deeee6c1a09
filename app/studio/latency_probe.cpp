// The edit-to-repaint timer of `exostudio --measure-latency N` (latency_probe.hpp, D-BENCH-5).
//
// A paint of the torque plot is seen by an event filter on the chart view's viewport (before
// the widget paints); a zero-time timer started there runs once the paint has been handled and
// the window's backing store flushed to the screen, and that is when the paint counts. Each
// edit changes the spring stiffness by one spin-box step (alternately up and down) through
// StudioDocument::edit, as the mechanism panel's spin box does, and the next edit waits 30 ms
// after the previous paint (a fast typist; a drag sends edits no faster than it repaints).

#include "latency_probe.hpp"

#include <QApplication>
#include <QEvent>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "exo/widgets/curve_plot.hpp"
#include "main_window.hpp"
#include "studio_document.hpp"

namespace exo::studio {

namespace {
constexpr int kGapMs = 30;            // between a paint and the next edit
constexpr int kSettleMs = 500;        // after the first paint, before the first edit
constexpr int kTimeoutMs = 5000;      // an edit that never repaints fails the run
constexpr double kStepNPerM = 500.0;  // one step of the stiffness spin box (0.5 N/mm)

double msSince(LatencyProbe::Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(LatencyProbe::Clock::now() - t).count();
}
}  // namespace

LatencyProbe::LatencyProbe(MainWindow* window, int edits, Clock::time_point started)
    : QObject(window), window_(window), edits_(edits), started_(started) {
  window_->selectView("torque");
  window_->plot()->viewport()->installEventFilter(this);
  timeout_ = new QTimer(this);
  timeout_->setSingleShot(true);
  connect(timeout_, &QTimer::timeout, this, [this] {
    std::fprintf(stderr, "error: --measure-latency: no repaint of the torque plot within %d ms\n",
                 kTimeoutMs);
    finish(false);
  });
  timeout_->start(kTimeoutMs);
}

bool LatencyProbe::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Paint && !paint_seen_) {
    paint_seen_ = true;
    QTimer::singleShot(0, this, &LatencyProbe::onPainted);
  }
  return QObject::eventFilter(watched, event);
}

void LatencyProbe::onPainted() {
  paint_seen_ = false;
  if (!first_painted_) {
    first_painted_ = true;
    startup_ms_ = msSince(started_);
    timeout_->stop();
    QTimer::singleShot(kSettleMs, this, &LatencyProbe::applyEdit);
    return;
  }
  if (!waiting_) return;  // a repaint of its own (a tooltip, the window), not an edit's
  waiting_ = false;
  timeout_->stop();
  edit_ms_.push_back(msSince(edit_at_));
  if (static_cast<int>(edit_ms_.size()) >= edits_) {
    finish(true);
    return;
  }
  QTimer::singleShot(kGapMs, this, &LatencyProbe::applyEdit);
}

void LatencyProbe::applyEdit() {
  StudioDocument* doc = window_->document();
  const torque::Preset* preset = doc->currentPreset();
  if (preset == nullptr) {
    std::fprintf(stderr, "error: --measure-latency: the project has no torque generator\n");
    finish(false);
    return;
  }
  torque::ParamValues values = doc->mechanismValues();
  const std::size_t k = torque::makeMechanism(preset->mechanism)->indexOf("k");
  values[k] += edit_ms_.size() % 2 == 0 ? kStepNPerM : -kStepNPerM;
  waiting_ = true;
  timeout_->start(kTimeoutMs);
  edit_at_ = Clock::now();
  doc->edit(doc->withMechanism(*preset, values), tr("Change Spring stiffness"));
  sync_ms_.push_back(msSince(edit_at_));  // the document and every view's slot, before painting
}

void LatencyProbe::finish(bool ok) {
  timeout_->stop();
  if (ok)
    std::printf("%s", formatLatencyReport(startup_ms_, edit_ms_, sync_ms_).toUtf8().constData());
  std::fflush(stdout);
  emit finished(ok);
}

namespace {
double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

QString formatLatencyReport(double startup_ms, const std::vector<double>& edit_ms,
                            const std::vector<double>& sync_ms) {
  const std::size_t n = edit_ms.size();
  const double median = medianOf(edit_ms);
  const double worst = n == 0 ? 0.0 : *std::max_element(edit_ms.begin(), edit_ms.end());
  double load[3] = {0.0, 0.0, 0.0};
  const bool have_load = getloadavg(load, 3) == 3;
  const auto verdict = [](bool pass) { return pass ? QString("pass") : QString("FAIL"); };
  QString out;
  out += QString("start-up, main() to the first painted window: %1 ms (target <= 1000 ms: %2)\n")
             .arg(startup_ms, 0, 'f', 1)
             .arg(verdict(startup_ms <= 1000.0));
  out += QString(
             "edit to repainted torque plot, %1 edits: median %2 ms (target <= 16 ms: %3), "
             "worst %4 ms (target <= 33 ms: %5)\n")
             .arg(n)
             .arg(median, 0, 'f', 2)
             .arg(verdict(median <= 16.0))
             .arg(worst, 0, 'f', 2)
             .arg(verdict(worst <= 33.0));
  out += QString("  of which the edit itself (document and views, before painting): median %1 ms\n")
             .arg(medianOf(sync_ms), 0, 'f', 2);
  // Which edits were slow, and whether the edit call or the paint was (where to look next).
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return edit_ms[a] > edit_ms[b]; });
  QString slowest;
  for (std::size_t k = 0; k < std::min<std::size_t>(5, n); ++k) {
    const std::size_t i = order[k];
    slowest += QString(" #%1 %2 ms").arg(i + 1).arg(edit_ms[i], 0, 'f', 1);
    if (i < sync_ms.size()) slowest += QString(" (edit %1)").arg(sync_ms[i], 0, 'f', 1);
  }
  if (n > 0) out += "  slowest:" + slowest + "\n";
  if (have_load)
    out += QString("load average: %1 %2 %3\n")
               .arg(load[0], 0, 'f', 2)
               .arg(load[1], 0, 'f', 2)
               .arg(load[2], 0, 'f', 2);
  return out;
}

}  // namespace exo::studio
