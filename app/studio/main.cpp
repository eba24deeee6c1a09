// exostudio: the desktop studio. --version and --help are answered before any display is
// needed; --screenshot FILE renders the window once to a PNG and exits (README, checks).

#include <QApplication>
#include <QTabWidget>
#include <QTimer>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exo/common/version.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/measure_panel.hpp"
#include "latency_probe.hpp"
#include "main_window.hpp"
#include "scripted_edit.hpp"
#include "studio_document.hpp"
#include "view_menu.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace {
// Whether a local X server answers at `display` (":N" or ":N.S"): its Unix socket, in the
// file system or the abstract namespace (Xvfb listens on both).
bool localXServerAnswers(const std::string& display) {
  const std::string number = display.substr(1, display.find('.') - 1);
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return true;
  const std::string path = "/tmp/.X11-unix/X" + number;
  for (const bool abstract : {false, true}) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (fd < 0) return true;  // cannot tell: let Qt try
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    const std::size_t offset = abstract ? 1 : 0;  // abstract: a leading NUL byte
    std::memcpy(addr.sun_path + offset, path.c_str(), path.size());
    const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + offset + path.size());
    const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), len) == 0;
    ::close(fd);
    if (ok) return true;
  }
  return false;
}

// A display Qt can reach: Wayland named, or an X display (a local one must answer; a remote
// one, host:N, is left to Qt).
bool displayReachable() {
  if (!qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) return true;
  const std::string display = qgetenv("DISPLAY").toStdString();
  if (display.empty()) return false;
  return display[0] != ':' || localXServerAnswers(display);
}

void printHelp() {
  std::printf(
      "Usage: exostudio [--version] [--help] [--view "
      "fit|torque|rom|measure|fits|controller|compare|bench|3d] "
      "[--measure PHOTO|VIDEO] [--screenshot FILE.png] [--edit KEY=VALUE]... "
      "[--measure-latency N] [--theme system|light|dark] [PROJECT.exoproj]\n\n"
      "Exo Studio %s: design studio for shoulder exoskeletons.\n"
      "Opens PROJECT, or starts on a built-in default wearer (1.75 m, 70 kg, Winter table).\n"
      "  --version           print the version and exit (no display needed)\n"
      "  --view NAME         start on the fitting page (fit), the torque view, the "
      "range-of-motion\n"
      "                      view, the measurement view, the population view (fits), the\n"
      "                      controller view, the comparison of two configurations (compare),\n"
      "                      the fit to a bench measurement (bench) or the wearer and the\n"
      "                      device in 3D (3d);\n"
      "                      default: the view used last (fit the first time)\n"
      "  --measure FILE      open a photo or video in the measurement view (implies --view "
      "measure)\n"
      "  --screenshot FILE   render the main window to FILE (PNG) and exit\n"
      "  --edit KEY=VALUE    after opening, make an unsaved edit as if typed (for scripted\n"
      "                      checks): KEY is a project file key (wearer.mass_kg,\n"
      "                      mechanism.params.beta), VALUE in SI; repeatable\n"
      "Unsaved work is autosaved every minute (EXOSTUDIO_AUTOSAVE_SECONDS changes it) under\n"
      "the user's data directory and offered back after a crash.\n"
      "  --measure-latency N time start-up and N edits to the torque plot's repaint, print, exit\n"
      "  --theme NAME        system, light or dark (View > Theme; default: the one chosen last)\n"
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
  std::vector<std::string> edits;
  std::optional<exo::widgets::Theme> theme;  // empty: the user's (a screenshot: the system's)
  bool platform_given = false;               // -platform NAME: Qt's own choice, never replaced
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
    } else if (std::strcmp(argv[i], "--theme") == 0 && i + 1 < argc) {
      theme = exo::widgets::themeFromName(QString::fromLocal8Bit(argv[++i]));
      if (!theme) {
        std::fprintf(stderr, "error: --theme '%s': expected system, light or dark\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--edit") == 0 && i + 1 < argc) {
      edits.push_back(argv[++i]);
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
      platform_given = true;
    } else if (argv[i][0] == '-') {
      std::fprintf(stderr, "error: unknown option '%s'\nRun exostudio --help for usage.\n",
                   argv[i]);
      return 2;
    } else {
      project = argv[i];
    }
  }
  // No display (issue 11: Qt aborted with "could not connect to display", exit 134): a
  // screenshot is rendered offscreen; a window has nowhere to go and says so (D-SAFE-7).
  if (!platform_given && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && !displayReachable()) {
    if (screenshot.empty()) {
      std::fprintf(stderr,
                   "error: no display to show the studio on (DISPLAY '%s', WAYLAND_DISPLAY '%s'); "
                   "use --screenshot FILE.png, -platform offscreen or exostudio-cli\n",
                   qgetenv("DISPLAY").constData(), qgetenv("WAYLAND_DISPLAY").constData());
      return 1;
    }
    qputenv("QT_QPA_PLATFORM", "offscreen");
    std::fprintf(stderr, "note: no display reachable: the screenshot is rendered offscreen\n");
  }
  QApplication app(argc, argv);
  QApplication::setApplicationName("Exo Studio");
  QApplication::setApplicationVersion(exo::kVersion);
  QApplication::setOrganizationName("ExoStudio");
  // A screenshot is of the default start unless a theme is asked for (D-THEME-1).
  const auto chosen =
      theme.value_or(screenshot.empty() ? exo::studio::savedTheme() : exo::widgets::Theme::kSystem);
  if (chosen != exo::widgets::Theme::kSystem) exo::widgets::applyTheme(chosen);
  exo::studio::MainWindow window;
  // A screenshot is of the default start, whatever view this user left open last.
  if (view.empty() && screenshot.empty()) view = exo::studio::MainWindow::lastView().toStdString();
  if (screenshot.empty()) window.restoreLayout();  // D-SAFE-5
  if (view.empty() || !window.selectView(QString::fromStdString(view))) window.selectView("fit");
  if (latency_edits > 0) {  // D-BENCH-5
    auto* probe = new exo::studio::LatencyProbe(&window, latency_edits, started);
    QObject::connect(probe, &exo::studio::LatencyProbe::finished,
                     [](bool ok) { QApplication::exit(ok ? 0 : 1); });
  }
  window.show();
  // After a crash: offer the autosaved work first (never in a screenshot); a recovered project
  // takes the place of the one named on the command line.
  if (screenshot.empty() && window.offerRecovery() && !project.empty()) {
    std::fprintf(stderr, "note: recovered unsaved work; %s was not opened\n", project.c_str());
    project.clear();
  }
  if (!project.empty() && !window.openFile(QString::fromStdString(project))) {
    std::fprintf(stderr, "error: %s\n", window.lastError().toStdString().c_str());
    if (!screenshot.empty()) {  // no picture of a project that is not there (D-BAD-UI-4)
      std::fprintf(stderr, "error: no screenshot written: the project did not open\n");
      return 1;
    }
  }
  for (const std::string& e : edits) {
    const QString error =
        exo::studio::applyScriptedEdit(*window.document(), QString::fromStdString(e));
    if (!error.isEmpty()) {
      std::fprintf(stderr, "error: %s\n", error.toStdString().c_str());
      return 2;
    }
  }
  if (!measure.empty() &&
      !window.measurePanel()->measureNow(QString::fromLocal8Bit(measure.c_str())))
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
