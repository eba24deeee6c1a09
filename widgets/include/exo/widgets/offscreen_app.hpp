#pragma once
// The Qt application a command-line program needs to draw (fonts, QtCharts' scene) without a
// display: exostudio-cli's report, --plot and marker sheet. Created on first use on Qt's
// offscreen platform, whatever DISPLAY says, so a file drawn by the CLI does not depend on the
// screen it was run from; Qt's own warnings (XDG_RUNTIME_DIR and the like) are dropped, so the
// CLI's standard error holds only its own messages. In a program that already has a
// QApplication (the studio, the GUI tests) it does nothing.

namespace exo::widgets {

/// Makes sure a QApplication exists (see above). Not thread-safe: call from main's thread.
void ensureOffscreenApp();

}  // namespace exo::widgets
