#include "studio_settings.hpp"

#include "exo/common/check.hpp"

namespace exo::studio::settings {

namespace {
template <typename T>
QVariant plain(const T& value) {
  return QVariant::fromValue(value);
}
std::optional<QString> readString(const QVariant& v) {
  return v.toString();
}
std::optional<QByteArray> readBytes(const QVariant& v) {
  return v.toByteArray();
}
std::optional<QStringList> readStrings(const QVariant& v) {
  return v.toStringList();  // a one-path list reads back as a string: this makes it a list again
}
}  // namespace

const SettingsEntry<QString> view{"studio/view", QString(), plain<QString>, readString};

const SettingsEntry<QByteArray> geometry{"studio/geometry", QByteArray(), plain<QByteArray>,
                                         readBytes};

const SettingsEntry<QByteArray> windowState{"studio/windowState", QByteArray(), plain<QByteArray>,
                                            readBytes};

const SettingsEntry<widgets::Theme> theme{
    "studio/theme", widgets::Theme::kSystem,
    [](const widgets::Theme& t) { return QVariant(widgets::themeName(t)); },
    [](const QVariant& v) { return widgets::themeFromName(v.toString()); }};

const SettingsEntry<QStringList> recentFiles{"studio/recentFiles", QStringList(),
                                             plain<QStringList>, readStrings};

const SettingsEntry<fitting::UnitSystem> fittingUnits{
    "fitting/units", fitting::UnitSystem::Metric,
    [](const fitting::UnitSystem& u) {
      return QVariant(QString::fromStdString(fitting::toString(u)));
    },
    [](const QVariant& v) -> std::optional<fitting::UnitSystem> {
      try {
        return fitting::parseUnitSystem(v.toString().toStdString());
      } catch (const InputError&) {
        return std::nullopt;
      }
    }};

const SettingsEntry<PageSize> fittingPaper{
    "fitting/paper", PageSize::A4,
    [](const PageSize& p) { return QVariant(QString(p == PageSize::Letter ? "letter" : "a4")); },
    [](const QVariant& v) -> std::optional<PageSize> {
      return v.toString() == "letter" ? PageSize::Letter : PageSize::A4;
    }};

}  // namespace exo::studio::settings
