#pragma once
// The main window's views, one row each in the order of the tabs: the name `exostudio --view`,
// the View menu and QSettings use, the tab's title and tooltip, how --help names it, whether the
// docks give way to it, and the MainWindow member that builds its page. A new view is one row
// here and its member; the tabs, the View menu with its shortcut, --view and --help follow from
// the table (docs/decisions.md D-STUDIO-1).

#include <QKeySequence>
#include <QString>
#include <vector>

class QWidget;

namespace exo::studio {

class MainWindow;

struct View {
  const char* name;     ///< "fit", "torque", ...: --view NAME, the tab's "view" property
  const char* title;    ///< the tab's text (in MainWindow's translation context)
  const char* tooltip;  ///< the tab's tooltip; empty: none
  const char* help;     ///< how `exostudio --help` names it ("the fitting page (fit)")
  bool hides_docks;     ///< a page with its own fields: the wearer and generator docks hide
  QWidget* (MainWindow::*page)();  ///< builds the tab's widget (once, in the constructor)
};

/// Every view, in the order of the tabs. Plain data: needs no QApplication.
const std::vector<View>& viewTable();

/// The row named `name`, or null.
const View* findView(const QString& name);

/// The View menu's shortcut of the view at `index` in viewTable(): Ctrl+1..Ctrl+9 for the first
/// nine, Ctrl+0 for a tenth, none after that (docs/decisions.md D-KEYS-1).
QKeySequence viewShortcut(int index);

}  // namespace exo::studio
