// exostudio: the desktop studio. --version and --help are answered before any display is
// needed; --screenshot FILE renders the window once to a PNG and exits (README, checks).

#include <QApplication>
#include <QTabWidget>
#include <QTimer>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "exo/common/version.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "main_window.hpp"

namespace {
void printHelp() {
  std::printf(
      "Usage: exostudio [--version] [--help] [--view torque|rom|controller] [--screenshot FILE.png] [PROJECT.exoproj]\n\n"
      "Exo Studio %s: design studio for shoulder exoskeletons.\n"
      "Opens PROJECT, or starts on a built-in default wearer (1.75 m, 70 kg, Winter table).\n"
      "  --version           print the version and exit (no display needed)\n"
      "  --view NAME         start on the torque view (default), the range-of-motion view or the\n"
      "                      controller view (semi-active device)\n"
      "  --screenshot FILE   render the main window to FILE (PNG) and exit\n"
      "Command-line models without a window: exostudio-cli --help\n",
      exo::kVersion);
}
}  // namespace

int main(int argc, char** argv) {
  std::string screenshot;
  std::string project;
  std::string view = "torque";
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("exostudio %s\n", exo::kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      printHelp();
      return 0;
    }
    if (std::strcmp(argv[i], "--screenshot") == 0 && i + 1 < argc) {
      screenshot = argv[++i];
    } else if (std::strcmp(argv[i], "--view") == 0 && i + 1 < argc) {
      view = argv[++i];
      if (view != "torque" && view != "rom" && view != "controller") {
        std::fprintf(stderr, "error: --view '%s': expected torque, rom or controller\n", view.c_str());
        return 2;
      }
    } else if (std::strcmp(argv[i], "-platform") == 0 && i + 1 < argc) {
      ++i;  // Qt's own option, handled by QApplication
    } else if (argv[i][0] == '-') {
      std::fprintf(stderr, "error: unknown option '%s'\nRun exostudio --help for usage.\n", argv[i]);
      return 2;
    } else {
      project = argv[i];
    }
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName("Exo Studio");
  QApplication::setApplicationVersion(exo::kVersion);
  QApplication::setOrganizationName("ExoStudio");
  exo::studio::MainWindow window;
  window.views()->setCurrentIndex(view == "rom" ? 1 : view == "controller" ? 2 : 0);
  window.show();
  if (!project.empty() && !window.openFile(QString::fromStdString(project)))
    std::fprintf(stderr, "error: %s\n", window.lastError().toStdString().c_str());
  // Waits for the controller view's run (a worker thread) so its plots are in the picture.
  std::function<void()> shoot = [&] {
    if (window.controllerPanel()->busy()) {
      QTimer::singleShot(100, &window, shoot);
      return;
    }
    const bool ok = window.grab().save(QString::fromStdString(screenshot), "PNG");
    if (!ok) std::fprintf(stderr, "error: cannot write screenshot '%s'\n", screenshot.c_str());
    QApplication::exit(ok ? 0 : 1);
  };
  if (!screenshot.empty()) QTimer::singleShot(500, &window, shoot);
  return app.exec();
}
