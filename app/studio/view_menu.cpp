#include "view_menu.hpp"

#include <QActionGroup>
#include <QMainWindow>
#include <QMenuBar>
#include <QTabWidget>

#include "studio_settings.hpp"
#include "views.hpp"

namespace exo::studio {

widgets::Theme savedTheme() {
  return settings::theme.get();
}

QMenu* addViewMenu(QMainWindow& window, QTabWidget& views, std::function<void()> theme_changed) {
  auto* menu = new QMenu(QObject::tr("&View"), &window);
  menu->setObjectName("view_menu");
  auto* group = new QActionGroup(menu);
  for (int i = 0; i < views.count(); ++i) {
    QAction* a = menu->addAction(views.tabText(i).remove('&'));
    a->setObjectName("view_" + views.widget(i)->property("view").toString());
    a->setCheckable(true);
    a->setChecked(i == views.currentIndex());
    // Window-wide: the shortcut works with a spin box or a table focused.
    a->setShortcut(viewShortcut(i));
    a->setShortcutContext(Qt::WindowShortcut);
    group->addAction(a);
    QObject::connect(a, &QAction::triggered, &views, [&views, i] { views.setCurrentIndex(i); });
  }
  QObject::connect(&views, &QTabWidget::currentChanged, group, [group](int i) {
    if (i >= 0 && i < group->actions().size()) group->actions()[i]->setChecked(true);
  });

  menu->addSeparator();
  auto* theme_menu = menu->addMenu(QObject::tr("&Theme"));
  theme_menu->setObjectName("theme_menu");
  auto* themes = new QActionGroup(theme_menu);
  const std::pair<widgets::Theme, QString> choices[] = {
      {widgets::Theme::kSystem, QObject::tr("&System")},
      {widgets::Theme::kLight, QObject::tr("&Light")},
      {widgets::Theme::kDark, QObject::tr("&Dark")}};
  for (const auto& [theme, label] : choices) {
    QAction* a = theme_menu->addAction(label);
    a->setObjectName("theme_" + widgets::themeName(theme));
    a->setCheckable(true);
    a->setChecked(theme == widgets::currentTheme());
    themes->addAction(a);
    QObject::connect(a, &QAction::triggered, menu, [theme = theme, theme_changed] {
      widgets::applyTheme(theme);
      settings::theme.set(theme);
      if (theme_changed) theme_changed();
    });
  }

  const QList<QAction*> top = window.menuBar()->actions();
  if (top.isEmpty())
    window.menuBar()->addMenu(menu);
  else
    window.menuBar()->insertMenu(top.last(), menu);
  return menu;
}

}  // namespace exo::studio
