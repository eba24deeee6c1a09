#pragma once
// A spin box generated from a parameter's metadata (exo::ParamMeta): range, step, decimals and
// unit come from the metadata, the value is shown in display units (mm, deg) and read back in
// SI. This is how every numeric editor of the studio is made (one source of truth).
//
// Bad input (issue 9): a plain QDoubleSpinBox refuses keystrokes and turns what was typed into
// the nearest or previous value without a word. This one takes any text; text that is not a
// number in the range (at the metadata's decimals) is never committed: on Enter or on leaving
// the field it stays visible, red, and the message line under the field says why, naming the
// range from the metadata, and that the project keeps its value. The message goes when the
// text is fixed (docs/decisions.md D-BAD-UI-1, D-BAD-UI-2).

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPalette>
#include <QPointer>
#include <QStringList>

#include "exo/common/param.hpp"

class QFormLayout;

namespace exo::widgets {

class ParamEditor : public QDoubleSpinBox {
  Q_OBJECT
 public:
  explicit ParamEditor(ParamMeta meta, QWidget* parent = nullptr);

  const ParamMeta& meta() const { return meta_; }
  /// The value in SI units, at full precision: a value set by setValueSi() is kept exactly
  /// (the spin box shows it rounded to the metadata's decimals); a value typed by the user is
  /// what the user typed.
  double valueSi() const;
  /// Sets the value from SI units (clamped to the range by the spin box). With signals blocked
  /// it is a silent update: the next change is measured from this value. Text the field
  /// refused stays (with its message) while the value stays the same.
  void setValueSi(double value_si);

  /// The accepted range in words, from the metadata: "from 1.20 to 2.30 m".
  QString rangeText() const;
  /// Why the field's text is not taken, with what the project keeps; empty when it is taken.
  /// (The message line shows it with each number and its unit kept on one line.)
  QString message() const;
  /// The message line; a form puts it under the field (addParamRow()). Hidden when empty.
  QLabel* messageLabel() const { return message_; }
  /// Takes the field's text as Enter does (a shortcut pressed while typing must not act on
  /// the value from before): a value of the field is committed, other text stays, explained.
  /// Returns message(): empty when the field's text is its value.
  QString commitTyped();

 signals:
  /// Emitted only when the SI value really changes.
  void valueSiChanged(double value_si);

 protected:
  QValidator::State validate(QString& text, int& pos) const override;
  void fixup(QString& text) const override;
  double valueFromText(const QString& text) const override;
  void keyPressEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  /// The message's height for the field's width: a form in a narrow box gave it one line too
  /// few, cut at the top and the bottom (seen in the population view at 1366 px).
  void fitMessageHeight();
  /// Why `text` (prefix and suffix included) is not a value of this field; empty when it is.
  QString rejection(const QString& text) const;
  /// After the spin box interpreted `typed` (Enter, leaving, hiding): refused text is put
  /// back and explained.
  void keepRefused(const QString& typed);
  void showRefusal(bool refused);

  ParamMeta meta_;
  double exact_si_;       ///< the value, unrounded
  double last_si_;        ///< the value last announced by valueSiChanged
  bool setting_ = false;  ///< inside setValueSi
  QPointer<QLabel> message_;
  QString message_text_;  ///< what message_ shows (empty: nothing refused)
};

/// Every editor under `root` committed (commitTyped), and the messages of those whose text is
/// refused, each naming the field, what it shows, the range and the value the project keeps.
/// An action that uses the project (export, print) runs only when this is empty (issue 21).
QStringList refusedFields(QWidget* root);

/// Adds a row to `form`: `label`, then `editor` with `below` (a slider, optional) and its
/// message line under it.
void addParamRow(QFormLayout* form, const QString& label, ParamEditor* editor);
void addParamRow(QFormLayout* form, QWidget* label, ParamEditor* editor, QWidget* below = nullptr);

}  // namespace exo::widgets
