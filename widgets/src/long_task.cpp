#include "exo/widgets/long_task.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QThread>
#include <QTimer>

namespace exo::widgets {

namespace {
constexpr int kPollMs = 50;  ///< how often the bar reads the worker's fraction
}  // namespace

LongTask::LongTask(QWidget* parent) : QWidget(parent) {
  label_ = new QLabel;
  label_->setObjectName("task_label");
  bar_ = new QProgressBar;
  bar_->setObjectName("task_progress");
  bar_->setRange(0, 1000);
  bar_->setTextVisible(true);
  bar_->setFormat("%p %");
  cancel_button_ = new QPushButton(tr("Cancel"));
  cancel_button_->setObjectName("task_cancel");
  cancel_button_->setShortcut(Qt::Key_Escape);
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(label_);
  row->addWidget(bar_, 1);
  row->addWidget(cancel_button_);
  poll_ = new QTimer(this);
  poll_->setInterval(kPollMs);
  connect(poll_, &QTimer::timeout, this,
          [this] { bar_->setValue(static_cast<int>(1000.0 * fraction_.load())); });
  connect(cancel_button_, &QPushButton::clicked, this, &LongTask::cancel);
  hide();
}

LongTask::~LongTask() {
  if (thread_) {  // the window closes mid-work: stop it and wait, never leave it running
    queued_.reset();
    cancel_flag_ = true;
    thread_->wait();
    delete thread_;
  }
}

void LongTask::start(const QString& what, Work work, Done done) {
  Job job{what, std::move(work), std::move(done)};
  if (thread_) {  // the running work is stale: stop it; this one runs when it has ended
    queued_ = std::make_unique<Job>(std::move(job));
    cancel_flag_ = true;
    return;
  }
  run(std::move(job));
}

void LongTask::run(Job job) {
  current_ = std::move(job);
  cancel_flag_ = false;
  fraction_ = 0.0;
  error_ = nullptr;
  label_->setText(current_.what);
  bar_->setValue(0);
  cancel_button_->setEnabled(true);
  show();
  const Progress progress(&fraction_, &cancel_flag_);
  Work work = current_.work;
  thread_ = QThread::create([this, work, progress] {
    try {
      work(progress);
    } catch (...) {
      error_ = std::current_exception();  // read on the UI thread after finished()
    }
  });
  connect(thread_, &QThread::finished, this, &LongTask::onThreadDone);
  poll_->start();
  thread_->start();
}

void LongTask::onThreadDone() {
  poll_->stop();
  thread_->deleteLater();
  thread_ = nullptr;
  const Job ended = std::move(current_);
  // Work that ended after Cancel without seeing it (one that cannot stop midway) is cancelled
  // all the same: the user was told nothing would land.
  const std::exception_ptr error =
      !error_ && cancel_flag_ ? std::make_exception_ptr(Cancelled()) : error_;
  if (queued_) {  // the newer work replaces the cancelled one: no result of the old lands
    std::unique_ptr<Job> next = std::move(queued_);
    run(std::move(*next));
    return;
  }
  hide();
  if (ended.done) ended.done(error);
  emit finished();
}

void LongTask::cancel() {
  queued_.reset();
  if (!thread_) return;
  cancel_flag_ = true;
  cancel_button_->setEnabled(false);
  label_->setText(tr("Cancelling…"));
}

bool LongTask::wait(int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (busy() && t.elapsed() < timeout_ms)
    QApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 20);
  return !busy();
}

bool LongTask::isCancel(const std::exception_ptr& error) {
  if (!error) return false;
  try {
    std::rethrow_exception(error);
  } catch (const Cancelled&) {
    return true;
  } catch (...) {
    return false;
  }
}

}  // namespace exo::widgets
