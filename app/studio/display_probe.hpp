#pragma once
// Whether the studio has a display to show its window on, asked before any QApplication exists
// (Qt aborts with "could not connect to display" when it has none: issue 11, D-SAFE-7).

namespace exo::studio {

/// A display Qt can reach: Wayland named, or an X display (a local one, ":N" or ":N.S", must
/// answer at its Unix socket; a remote one, host:N, is left to Qt).
bool displayReachable();

}  // namespace exo::studio
