#pragma once
// Long work off the UI thread (issue 11): a worker thread runs it with an exo::Progress, this
// bar shows how far it is with a Cancel button, and `done` runs on the UI thread when it ends,
// finished, failed or cancelled. Starting new work while one runs cancels the old and runs the
// new one after it, so a stale result never lands (docs/decisions.md D-TASK-1, D-TASK-2).

#include <QWidget>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>

#include "exo/common/progress.hpp"

class QLabel;
class QProgressBar;
class QPushButton;
class QThread;
class QTimer;

namespace exo::widgets {

class LongTask : public QWidget {
  Q_OBJECT
 public:
  /// The work: runs on the worker thread; may throw (InputError, exo::Cancelled, ...).
  using Work = std::function<void(const Progress&)>;
  /// How it ended, on the UI thread: `error` is null after a success; holds exo::Cancelled
  /// after a cancel.
  using Done = std::function<void(std::exception_ptr error)>;

  explicit LongTask(QWidget* parent = nullptr);
  ~LongTask() override;

  /// Runs `work` ("Measuring video.mp4…" as `what`); see the header comment for a running one.
  void start(const QString& what, Work work, Done done);
  bool busy() const { return thread_ != nullptr; }
  /// Asks the work to stop at its next Progress::step (and drops any queued work).
  void cancel();
  /// Spins the event loop until idle or `timeout_ms`; true when idle (tests, --screenshot).
  bool wait(int timeout_ms = 60000);
  QPushButton* cancelButton() const { return cancel_button_; }
  /// How far the work said it is (0..1), read now.
  double fraction() const { return fraction_.load(); }
  QProgressBar* bar() const { return bar_; }
  /// Whether an exception_ptr is exo::Cancelled.
  static bool isCancel(const std::exception_ptr& error);

 signals:
  void finished();

 private:
  struct Job {
    QString what;
    Work work;
    Done done;
  };
  void run(Job job);
  void onThreadDone();

  QLabel* label_;
  QProgressBar* bar_;
  QPushButton* cancel_button_;
  QTimer* poll_;
  QThread* thread_ = nullptr;
  Job current_;
  std::unique_ptr<Job> queued_;
  std::atomic<double> fraction_{0.0};
  std::atomic<bool> cancel_flag_{false};
  std::exception_ptr error_;
};

}  // namespace exo::widgets
