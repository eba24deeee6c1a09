// CoalescedCall (coalesced_call.hpp, D-BENCH-5).

#include "coalesced_call.hpp"

#include <QTimer>

namespace exo::studio {

CoalescedCall::CoalescedCall(int quiet_ms, std::function<void()> fn, QObject* parent)
    : QObject(parent), quiet_ms_(quiet_ms), fn_(std::move(fn)), timer_(new QTimer(this)) {
  timer_->setSingleShot(true);
  connect(timer_, &QTimer::timeout, this, [this] { fn_(); });
}

void CoalescedCall::request() {
  const bool burst = last_.isValid() && last_.elapsed() < quiet_ms_;
  last_.start();
  if (burst || timer_->isActive()) {
    timer_->start(quiet_ms_);  // restarts: once, after the last request of the burst
    return;
  }
  fn_();
}

bool CoalescedCall::pending() const {
  return timer_->isActive();
}

}  // namespace exo::studio
