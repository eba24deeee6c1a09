#pragma once
// `exostudio --measure-latency N` (issue 11, docs/decisions.md D-BENCH-5): in the real window,
// the time from main() to the first painted torque plot, then N parameter edits through the
// document, each timed from the edit to the torque plot's next paint reaching the screen; prints
// the start-up time, the median and the worst, and quits. Nothing of it runs otherwise.

#include <QObject>
#include <chrono>
#include <vector>

class QTimer;

namespace exo::studio {

class MainWindow;

class LatencyProbe : public QObject {
  Q_OBJECT
 public:
  using Clock = std::chrono::steady_clock;
  /// Shows the torque view of `window` (call before it is shown); `started` is main()'s start.
  LatencyProbe(MainWindow* window, int edits, Clock::time_point started);

  /// The measured times (ms), for tests.
  double startupMs() const { return startup_ms_; }
  const std::vector<double>& editMs() const { return edit_ms_; }

 signals:
  void finished(bool ok);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void onPainted();  // after a paint of the plot has been handled and flushed
  void applyEdit();
  void finish(bool ok);

  MainWindow* window_;
  int edits_;
  Clock::time_point started_;
  Clock::time_point edit_at_;
  bool paint_seen_ = false;  // a paint of the plot is being handled
  bool first_painted_ = false;
  bool waiting_ = false;  // an edit waits for its paint
  double startup_ms_ = 0.0;
  std::vector<double> edit_ms_;
  std::vector<double> sync_ms_;  // edit() itself: the document and the views' slots
  QTimer* timeout_;
};

/// The report printed by --measure-latency: start-up, median and worst against the issue's
/// targets (<= 1 s, <= 16 ms, <= 33 ms), the median of the edit calls alone (`sync_ms`) and the
/// machine's load average.
QString formatLatencyReport(double startup_ms, const std::vector<double>& edit_ms,
                            const std::vector<double>& sync_ms);

}  // namespace exo::studio
