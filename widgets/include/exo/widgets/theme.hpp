#pragma once
// Light and dark palettes for the studio, and the few colours of its own that must follow them:
// the tones of message lines (muted, caution, error) and the charts' background, axes, grid and
// legend. Series keep their own pens in both (docs/decisions.md D-THEME-1..4).

#include <QColor>
#include <QPalette>
#include <QString>
#include <optional>

class QChart;
class QWidget;

namespace exo::widgets {

enum class Theme { kSystem, kLight, kDark };

/// "system", "light", "dark": the QSettings value and `exostudio --theme`.
QString themeName(Theme theme);
std::optional<Theme> themeFromName(const QString& name);

/// Sets the application's style and palette (Fusion with an explicit palette for light and
/// dark; the platform's own for system) and tells every widget. Needs a QApplication.
void applyTheme(Theme theme);
/// The theme last applied (kSystem before any).
Theme currentTheme();
/// The light palette: what plots and pages exported as files use in every theme.
QPalette lightPalette();

/// True for a palette whose windows are dark.
bool isDark(const QPalette& palette);

/// What a line of text says by its colour.
enum class Tone { kMuted, kCaution, kError };
/// The tone's colour, readable on `palette`'s window.
QColor toneColour(Tone tone, const QPalette& palette);
/// The same as "#rrggbb" for rich text, on the application's palette.
QString toneCss(Tone tone);
/// Colours `label`'s text in `tone` and keeps it so when the theme changes; Tone-less text
/// (std::nullopt) takes the palette's own again.
void setTone(QWidget* label, std::optional<Tone> tone);

/// A series' colour on `palette`: colours stay; a neutral ink (a grey darker than the middle,
/// such as a task marker's dotted line) turns as light on a dark palette (D-THEME-2).
QColor themedColour(const QColor& colour, const QPalette& palette);

/// Gives `chart` the palette's background, title, axis, grid and legend colours, and its series
/// their themed colours (the colour each was given is kept in the series, property
/// "exo_colour").
void styleChart(QChart& chart, const QPalette& palette);

}  // namespace exo::widgets
