#pragma once
// Long work that reports how far it is and stops when asked (issue 11: the studio runs it off
// the UI thread with a progress bar and Cancel; the CLI passes nothing). Qt-free: the worker
// reads a flag and writes a fraction, both atomics owned by the caller. A cancelled call throws
// Cancelled at its next check, so no partial result ever leaves it (docs/decisions.md D-TASK-1).

#include <atomic>
#include <stdexcept>

namespace exo {

/// Thrown by work that saw its cancel flag. Not an InputError: nothing was wrong with the input.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

class Progress {
 public:
  /// No reporting, never cancelled (the CLI, the tests of the models).
  Progress() = default;
  /// `fraction` receives 0..1 as the work goes (may be null); `cancel` is read at each check.
  Progress(std::atomic<double>* fraction, const std::atomic<bool>* cancel)
      : fraction_(fraction), cancel_(cancel) {}

  /// Reports `fraction` (0..1) done, then throws Cancelled if the caller asked to stop. Call
  /// it between units of work (a video frame, a grid row), never inside one.
  void step(double fraction) const {
    if (fraction_) fraction_->store(fraction, std::memory_order_relaxed);
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw Cancelled();
  }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }

 private:
  std::atomic<double>* fraction_ = nullptr;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace exo
