#pragma once
// The View menu: every view by name with Ctrl+1..Ctrl+9 (a tenth Ctrl+0) in the order of the
// tabs (so a focused field never stands between the user and a view), and the light/dark theme,
// kept in QSettings (docs/decisions.md D-THEME-1, D-KEYS-1).

#include <functional>

#include "exo/widgets/theme.hpp"

class QMainWindow;
class QMenu;
class QTabWidget;

namespace exo::studio {

/// Adds the View menu to `window`'s menu bar, before its last menu (Help) when there is one.
/// `theme_changed` runs after the user picks a theme (the window re-renders its rich text).
QMenu* addViewMenu(QMainWindow& window, QTabWidget& views, std::function<void()> theme_changed);

/// The theme the user chose last (QSettings "studio/theme"); kSystem the first time.
widgets::Theme savedTheme();

}  // namespace exo::studio
