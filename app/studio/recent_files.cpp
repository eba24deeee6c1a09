#include "recent_files.hpp"

#include <QFileInfo>
#include <QSettings>

namespace exo::studio {

namespace {
constexpr const char* kKey = "studio/recentFiles";
}

QStringList RecentFiles::list() {
  return QSettings().value(kKey).toStringList();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList l = list();
  l.removeAll(absolute);
  l.prepend(absolute);
  while (l.size() > kMax) l.removeLast();
  QSettings().setValue(kKey, l);
}

void RecentFiles::remove(const QString& path) {
  QStringList l = list();
  l.removeAll(path);
  QSettings().setValue(kKey, l);
}

void RecentFiles::clear() {
  QSettings().remove(kKey);
}

}  // namespace exo::studio
