// exostudio: the desktop studio. --version and --help are answered before any display is
// needed; --screenshot FILE renders the window once to a PNG and exits (README, checks).

#include <QApplication>
#include <QCommandLineParser>
#include <QTabWidget>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "display_probe.hpp"
#include "exo/common/version.hpp"
#include "exo/widgets/controller_panel.hpp"
#include "exo/widgets/measure_panel.hpp"
#include "latency_probe.hpp"
#include "main_window.hpp"
#include "scripted_edit.hpp"
#include "studio_document.hpp"
#include "view_menu.hpp"
#include "views.hpp"

namespace {
// What the command line asks for (printHelp says what each option does).
struct Options {
  int latency_edits = 0;
  std::string screenshot;
  std::string project;
  std::string view;  // empty: the view used last (the fitting page on a first start)
  std::string measure;
  std::vector<std::string> edits;
  std::optional<exo::widgets::Theme> theme;  // empty: the user's (a screenshot: the system's)
  bool platform_given = false;               // -platform NAME: Qt's own choice, never replaced
};

// --view's paragraph of the help: "start on" and every view as the table names it, wrapped
// under the option's description column.
std::string viewHelp() {
  const auto& views = exo::studio::viewTable();
  std::string text = "start on";
  for (std::size_t i = 0; i < views.size(); ++i)
    text += std::string(i == 0 ? " " : i + 1 == views.size() ? " or " : ", ") + views[i].help;
  text += ";";
  std::string out = "  --view NAME         ";  // the descriptions start in column 22
  std::size_t line = 0;                        // where the last line of `out` starts
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    const bool line_empty = out.size() == line + 22;
    if (!line_empty && out.size() - line + 1 + word.size() > 92) {  // the help's widest line
      line = out.size() + 1;
      out += "\n" + std::string(22, ' ');
    } else if (!line_empty) {
      out += ' ';
    }
    out += word;
  }
  return out + "\n";
}

void printHelp() {
  QStringList names;
  for (const exo::studio::View& v : exo::studio::viewTable()) names << v.name;
  std::printf(
      "Usage: exostudio [--version] [--help] [--view %s] "
      "[--measure PHOTO|VIDEO] [--screenshot FILE.png] [--edit KEY=VALUE]... "
      "[--measure-latency N] [--theme system|light|dark] [PROJECT.exoproj]\n\n"
      "Exo Studio %s: design studio for shoulder exoskeletons.\n"
      "Opens PROJECT, or starts on a built-in default wearer (1.75 m, 70 kg, Winter table).\n"
      "  --version           print the version and exit (no display needed)\n"
      "%s"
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
      names.join('|').toStdString().c_str(), exo::kVersion, viewHelp().c_str());
}

// The option as it was typed, for "unknown option '--x'" (the parser keeps the bare name).
QString typedOption(const QStringList& args, const QString& name) {
  for (const QString& a : args.mid(1))
    if (a.startsWith('-') &&
        (a.mid(1) == name || a.mid(2) == name || a.startsWith("--" + name + "=")))
      return a;
  return "--" + name;
}

// Reads argv into `o` with QCommandLineParser, which needs no QApplication: --version and
// --help are answered before a display is looked for. The exit code when the program ends
// here (--version, --help, a bad option or value), else nullopt.
std::optional<int> parseArguments(int argc, char** argv, Options& o) {
  QCommandLineParser parser;
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);  // -platform NAME
  const QCommandLineOption version("version"), help(QStringList{"h", "help"}),
      screenshot("screenshot", {}, "FILE"), view("view", {}, "NAME"), theme("theme", {}, "NAME"),
      edit("edit", {}, "KEY=VALUE"), latency("measure-latency", {}, "N"),
      measure("measure", {}, "FILE"), platform("platform", {}, "NAME");
  parser.addOptions({version, help, screenshot, view, theme, edit, latency, measure, platform});
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  const bool parsed = parser.parse(args);
  if (parser.isSet(version)) {
    std::printf("exostudio %s\n", exo::kVersion);
    return 0;
  }
  if (parser.isSet(help)) {
    printHelp();
    return 0;
  }
  if (!parser.unknownOptionNames().isEmpty()) {
    std::fprintf(stderr, "error: unknown option '%s'\nRun exostudio --help for usage.\n",
                 qPrintable(typedOption(args, parser.unknownOptionNames().first())));
    return 2;
  }
  if (!parsed) {
    std::fprintf(stderr, "error: %s\nRun exostudio --help for usage.\n",
                 qPrintable(parser.errorText()));
    return 2;
  }
  for (const QString& v : parser.values(view))
    if (!exo::studio::findView(v)) {
      std::fprintf(stderr, "error: --view '%s': expected one of %s\n", qPrintable(v),
                   qPrintable(exo::studio::MainWindow::viewNames().join(", ")));
      return 2;
    }
  for (const QString& t : parser.values(theme))
    if (!(o.theme = exo::widgets::themeFromName(t))) {
      std::fprintf(stderr, "error: --theme '%s': expected system, light or dark\n", qPrintable(t));
      return 2;
    }
  for (const QString& n : parser.values(latency)) {
    o.latency_edits = std::atoi(n.toLocal8Bit().constData());
    if (o.latency_edits < 1 || o.latency_edits > 10000) {
      std::fprintf(stderr, "error: --measure-latency '%s': expected 1 to 10000 edits\n",
                   qPrintable(n));
      return 2;
    }
  }
  for (const QString& e : parser.values(edit)) o.edits.push_back(e.toStdString());
  o.screenshot = parser.value(screenshot).toStdString();
  o.measure = parser.value(measure).toStdString();
  for (const QString& name :
       parser.optionNames())  // --measure implies --view measure: the later wins
    if (name == "view")
      o.view = parser.value(view).toStdString();
    else if (name == "measure")
      o.view = "measure";
  o.platform_given = parser.isSet(platform);  // Qt's own option, handled by QApplication
  if (!parser.positionalArguments().isEmpty())
    o.project = parser.positionalArguments().last().toStdString();
  return std::nullopt;
}
}  // namespace

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();  // --measure-latency's start-up time
  Options o;
  if (const std::optional<int> done = parseArguments(argc, argv, o)) return *done;
  // No display (issue 11: Qt aborted with "could not connect to display", exit 134): a
  // screenshot is rendered offscreen; a window has nowhere to go and says so (D-SAFE-7).
  if (!o.platform_given && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
      !exo::studio::displayReachable()) {
    if (o.screenshot.empty()) {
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
  const auto chosen = o.theme.value_or(o.screenshot.empty() ? exo::studio::savedTheme()
                                                            : exo::widgets::Theme::kSystem);
  if (chosen != exo::widgets::Theme::kSystem) exo::widgets::applyTheme(chosen);
  exo::studio::MainWindow window;
  // A screenshot is of the default start, whatever view this user left open last.
  if (o.view.empty() && o.screenshot.empty())
    o.view = exo::studio::MainWindow::lastView().toStdString();
  if (o.screenshot.empty()) window.restoreLayout();  // D-SAFE-5
  if (o.view.empty() || !window.selectView(QString::fromStdString(o.view)))
    window.selectView("fit");
  if (o.latency_edits > 0) {  // D-BENCH-5
    auto* probe = new exo::studio::LatencyProbe(&window, o.latency_edits, started);
    QObject::connect(probe, &exo::studio::LatencyProbe::finished,
                     [](bool ok) { QApplication::exit(ok ? 0 : 1); });
  }
  window.show();
  // After a crash: offer the autosaved work first (never in a screenshot); a recovered project
  // takes the place of the one named on the command line.
  if (o.screenshot.empty() && window.offerRecovery() && !o.project.empty()) {
    std::fprintf(stderr, "note: recovered unsaved work; %s was not opened\n", o.project.c_str());
    o.project.clear();
  }
  if (!o.project.empty() && !window.openFile(QString::fromStdString(o.project))) {
    std::fprintf(stderr, "error: %s\n", window.lastError().toStdString().c_str());
    if (!o.screenshot.empty()) {  // no picture of a project that is not there (D-BAD-UI-4)
      std::fprintf(stderr, "error: no screenshot written: the project did not open\n");
      return 1;
    }
  }
  for (const std::string& e : o.edits) {
    const QString error =
        exo::studio::applyScriptedEdit(*window.document(), QString::fromStdString(e));
    if (!error.isEmpty()) {
      std::fprintf(stderr, "error: %s\n", error.toStdString().c_str());
      return 2;
    }
  }
  if (!o.measure.empty() &&
      !window.measurePanel()->measureNow(QString::fromLocal8Bit(o.measure.c_str())))
    std::fprintf(stderr, "error: %s\n", window.measurePanel()->message().toStdString().c_str());
  // Waits for the controller view's run (a worker thread) so its plots are in the picture.
  std::function<void()> shoot = [&] {
    if (window.controllerPanel()->busy()) {
      QTimer::singleShot(100, &window, shoot);
      return;
    }
    const bool ok = window.grab().save(QString::fromStdString(o.screenshot), "PNG");
    if (!ok) std::fprintf(stderr, "error: cannot write screenshot '%s'\n", o.screenshot.c_str());
    QApplication::exit(ok ? 0 : 1);
  };
  if (!o.screenshot.empty()) QTimer::singleShot(500, &window, shoot);
  return app.exec();
}
