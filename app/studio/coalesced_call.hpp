#pragma once
// A view update that keeps out of the way of fast edits (docs/decisions.md D-BENCH-5): request()
// runs the function at once, unless the previous request came less than `quiet_ms` ago (a drag,
// a held arrow key); then it runs once, `quiet_ms` after the last of them. The torque plot is
// redrawn on every edit; the numbers under it follow when the edits pause.

#include <QElapsedTimer>
#include <QObject>
#include <functional>

class QTimer;

namespace exo::studio {

class CoalescedCall : public QObject {
  Q_OBJECT
 public:
  CoalescedCall(int quiet_ms, std::function<void()> fn, QObject* parent);
  void request();
  /// Forgets the last request: the next one runs at once (after a window's first showing).
  void forget() { last_.invalidate(); }
  /// True while a deferred run is waiting.
  bool pending() const;

 private:
  int quiet_ms_;
  std::function<void()> fn_;
  QElapsedTimer last_;
  QTimer* timer_;
};

}  // namespace exo::studio
