#include "recent_files.hpp"

#include <QFileInfo>

#include "studio_settings.hpp"

namespace exo::studio {

QStringList RecentFiles::list() {
  return settings::recentFiles.get();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList l = list();
  l.removeAll(absolute);
  l.prepend(absolute);
  while (l.size() > kMax) l.removeLast();
  settings::recentFiles.set(l);
}

void RecentFiles::remove(const QString& path) {
  QStringList l = list();
  l.removeAll(path);
  settings::recentFiles.set(l);
}

void RecentFiles::clear() {
  settings::recentFiles.remove();
}

}  // namespace exo::studio
