#include "exo/widgets/offscreen_app.hpp"

#include <QApplication>
#include <QtGlobal>
#include <cstdio>

namespace exo::widgets {
namespace {
void dropQtChatter(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtCriticalMsg || type == QtFatalMsg) {
    std::fprintf(stderr, "qt: %s\n", qPrintable(message));
  }
}
}  // namespace

void ensureOffscreenApp() {
  if (QCoreApplication::instance() != nullptr) {
    return;
  }
  qputenv("QT_QPA_PLATFORM", "offscreen");
  qInstallMessageHandler(dropQtChatter);
  static int argc = 1;
  static char name[] = "exostudio-cli";
  static char* argv[] = {name, nullptr};
  // Never destroyed: it must outlive every static that Qt tears down at exit (reachable, so
  // LeakSanitizer does not count it).
  static QApplication* app = new QApplication(argc, argv);
  (void)app;
}

}  // namespace exo::widgets
