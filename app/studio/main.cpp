// exostudio: the desktop studio. --version and --help are answered before any display is
// needed; --screenshot FILE renders the window once to a PNG and exits (README, checks).

#include <QApplication>
#include <QTabWidget>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

#include "exo/common/version.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/measure_panel.hpp"
#include "latency_probe.hpp"
#include "main_window.hpp"

namespace {
void printHelp() {
  std::printf(
      "Usage: exostudio [--version] [--help] [--view fit|torque|rom|measure|fits|controller] "
      "[--measure PHOTO|VIDEO] [--screenshot FILE.png] [--measure-latency N] [PROJECT.exoproj]\n\n"
      "Exo Studio %s: design studio for shoulder exoskeletons.\n"
      "Opens PROJECT, or starts on a built-in default wearer (1.75 m, 70 kg, Winter table).\n"
      "  --version           print the version and exit (no display needed)\n"
      "  --view NAME         start on the fitting page (fit), the torque view, the "
      "range-of-motion\n"
      "                      view, the measurement view, the population view (fits) or the\n"
      "                      controller view; default: the view used last (fit the first time)\n"
      "  --measure FILE      open a photo or video in the measurement view (implies --view "
      "measure)\n"
      "  --screenshot FILE   render the main window to FILE (PNG) and exit\n"
      "  --measure-latency N time start-up and N edits to the torque plot's repaint, print, exit\n"
      "Command-line models without a window: exostudio-cli --help\n",
      exo::kVersion);
}
}  // namespace

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();  // --measure-latency's start-up time
  int latency_edits = 0;
  std::string screenshot;
  std::string project;
  std::string view;  // empty: the view used last (the fitting page on a first start)
  std::string measure;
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
      if (!exo::studio::MainWindow::viewNames().contains(QString::fromStdString(view))) {
        std::fprintf(stderr, "error: --view '%s': expected one of %s\n", view.c_str(),
                     exo::studio::MainWindow::viewNames().join(", ").toStdString().c_str());
        return 2;
      }
    } else if (std::strcmp(argv[i], "--measure-latency") == 0 && i + 1 < argc) {
      latency_edits = std::atoi(argv[++i]);
      if (latency_edits < 1 || latency_edits > 10000) {
        std::fprintf(stderr, "error: --measure-latency '%s': expected 1 to 10000 edits\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--measure") == 0 && i + 1 < argc) {
      measure = argv[++i];
      view = "measure";
    } else if (std::strcmp(argv[i], "-platform") == 0 && i + 1 < argc) {
      ++i;  // Qt's own option, handled by QApplication
    } else if (argv[i][0] == '-') {
      std::fprintf(stderr, "error: unknown option '%s'\nRun exostudio --help for usage.\n",
                   argv[i]);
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
  // A screenshot is of the default start, whatever view this user left open last.
  if (view.empty() && screenshot.empty()) view = exo::studio::MainWindow::lastView().toStdString();
  if (view.empty() || !window.selectView(QString::fromStdString(view))) window.selectView("fit");
  if (latency_edits > 0) {  // D-BENCH-5
    auto* probe = new exo::studio::LatencyProbe(&window, latency_edits, started);
    QObject::connect(probe, &exo::studio::LatencyProbe::finished,
                     [](bool ok) { QApplication::exit(ok ? 0 : 1); });
  }
  window.show();
  if (!project.empty() && !window.openFile(QString::fromStdString(project))) {
    std::fprintf(stderr, "error: %s\n", window.lastError().toStdString().c_str());
    if (!screenshot.empty()) {  // no picture of a project that is not there (D-BAD-UI-4)
      std::fprintf(stderr, "error: no screenshot written: the project did not open\n");
      return 1;
    }
  }
  if (!measure.empty() &&
      !window.measurePanel()->openMedia(QString::fromLocal8Bit(measure.c_str())))
    std::fprintf(stderr, "error: %s\n", window.measurePanel()->message().toStdString().c_str());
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
