#include "exo/widgets/param_editor.hpp"
#include "exo/widgets/theme.hpp"

#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace exo::widgets {

namespace {}  // namespace

ParamEditor::ParamEditor(ParamMeta meta, QWidget* parent)
    : QDoubleSpinBox(parent), meta_(std::move(meta)) {
  setObjectName(QString::fromStdString(meta_.key));
  setDecimals(meta_.decimals);
  setRange(meta_.unit.toDisplay(meta_.min_value), meta_.unit.toDisplay(meta_.max_value));
  setSingleStep(meta_.unit.toDisplay(meta_.step));
  if (!meta_.unit.symbol.empty()) setSuffix(" " + QString::fromStdString(meta_.unit.symbol));
  setKeyboardTracking(false);  // recompute on Enter / focus out / arrows, not on every digit
  setAccelerated(true);
  QString tip = QString::fromStdString(meta_.description);
  if (!meta_.symbol.empty()) tip += QString::fromStdString(" (" + meta_.symbol + ")");
  setToolTip(tr("%1. Accepted: %2.").arg(tip, rangeText()));
  setValue(meta_.unit.toDisplay(meta_.default_value));
  exact_si_ = meta_.default_value;
  last_si_ = exact_si_;
  // Owned by the editor until a form places it under the field (addParamRow()).
  message_ = new QLabel(this);
  message_->setObjectName(objectName() + "_message");
  message_->setWordWrap(true);
  setTone(message_, Tone::kError);
  message_->hide();
  connect(this, &QDoubleSpinBox::valueChanged, this, [this] {
    if (!setting_) exact_si_ = meta_.unit.fromDisplay(value());  // typed, arrows, wheel
    const double si = exact_si_;
    if (si == last_si_) return;
    last_si_ = si;
    emit valueSiChanged(si);
  });
  // Once a refusal is shown it follows the text: it changes as the user types and goes when
  // the text is a value of the field again (fixed, or reverted by the arrows or undo).
  connect(lineEdit(), &QLineEdit::textChanged, this, [this] {
    if (!message_text_.isEmpty()) showRefusal(!rejection(lineEdit()->text()).isEmpty());
  });
}

double ParamEditor::valueSi() const {
  return exact_si_;
}

void ParamEditor::setValueSi(double value_si) {
  const double clamped = std::clamp(value_si, meta_.min_value, meta_.max_value);
  const QString refused = message_ && !message_->text().isEmpty() ? lineEdit()->text() : QString();
  const bool same = clamped == exact_si_;
  setting_ = true;
  exact_si_ = clamped;
  const double shown_before = value();
  setValue(meta_.unit.toDisplay(clamped));
  setting_ = false;
  // The spin box says nothing when the rounded display does not change; the value may have.
  if (value() == shown_before && !signalsBlocked() && clamped != last_si_) {
    last_si_ = clamped;
    emit valueSiChanged(clamped);
  }
  last_si_ = exact_si_;  // also when signals are blocked, so the next real edit is compared right
  // A refresh with the value the field kept does not wipe what the user is being told about;
  // a new value (undo, open) does.
  if (!refused.isEmpty() && same) keepRefused(refused);
}

QString ParamEditor::rangeText() const {
  const auto shown = [this](double si) {
    return locale().toString(meta_.unit.toDisplay(si), 'f', meta_.decimals);
  };
  QString text = tr("from %1 to %2").arg(shown(meta_.min_value), shown(meta_.max_value));
  if (!meta_.unit.symbol.empty()) text += " " + QString::fromStdString(meta_.unit.symbol);
  return text;
}

QString ParamEditor::message() const {
  QString plain = message_text_;
  return plain.replace(QChar(0x00A0), ' ');
}

QString ParamEditor::rejection(const QString& text) const {
  QString body = text;
  if (!prefix().isEmpty() && body.startsWith(prefix())) body.remove(0, prefix().size());
  if (!suffix().isEmpty() && body.endsWith(suffix())) body.chop(suffix().size());
  body = body.trimmed();
  const QString label = QString::fromStdString(meta_.label);
  if (body.isEmpty()) return tr("%1 is empty; it must be %2.").arg(label, rangeText());
  // Group separators are refused: "2,5" must not become 25 (D-BAD-UI-3).
  QLocale parse = locale();
  parse.setNumberOptions(parse.numberOptions() | QLocale::RejectGroupSeparator);
  bool ok = false;
  const double v = parse.toDouble(body, &ok);
  if (!ok || !std::isfinite(v)) {
    QString why = tr("“%1” is not a number; %2 must be %3.").arg(body, label, rangeText());
    const QString point = parse.decimalPoint();
    if (point != "," && body.contains(',')) {
      QString dotted = body;
      dotted.replace(',', point);
      parse.toDouble(dotted, &ok);
      if (ok) why += " " + tr("The decimal mark is “%1”.").arg(point);
    }
    return why;
  }
  const QString typed = body + suffix();
  if (v < minimum() || v > maximum())
    return tr("%1 must be %2; %3 is not accepted.").arg(label, rangeText(), typed);
  const double scaled = v * std::pow(10.0, meta_.decimals);
  if (std::abs(scaled - std::round(scaled)) > 1e-6) {  // never rounded without a word
    if (meta_.decimals == 0) return tr("%1 takes whole numbers; %2 is not one.").arg(label, typed);
    if (meta_.decimals == 1)
      return tr("%1 takes at most 1 decimal; %2 has more.").arg(label, typed);
    return tr("%1 takes at most %2 decimals; %3 has more.")
        .arg(label, QString::number(meta_.decimals), typed);
  }
  return {};
}

QValidator::State ParamEditor::validate(QString& text, int& /*pos*/) const {
  // Any text may be typed; only a value of the field is taken (the spin box's own validator
  // would refuse keystrokes, so that 1e9 became 19).
  return rejection(text).isEmpty() ? QValidator::Acceptable : QValidator::Intermediate;
}

void ParamEditor::fixup(QString& /*text*/) const {
  // Nothing: typed text is never turned into another value (issue 9, D-BAD-UI-1).
}

double ParamEditor::valueFromText(const QString& text) const {
  QString body = text;
  if (!prefix().isEmpty() && body.startsWith(prefix())) body.remove(0, prefix().size());
  if (!suffix().isEmpty() && body.endsWith(suffix())) body.chop(suffix().size());
  QLocale parse = locale();
  parse.setNumberOptions(parse.numberOptions() | QLocale::RejectGroupSeparator);
  return parse.toDouble(body.trimmed());
}

void ParamEditor::keyPressEvent(QKeyEvent* event) {
  const bool commit = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
  const QString typed = lineEdit()->text();
  QDoubleSpinBox::keyPressEvent(event);
  if (commit) keepRefused(typed);
}

void ParamEditor::focusOutEvent(QFocusEvent* event) {
  const QString typed = lineEdit()->text();
  QDoubleSpinBox::focusOutEvent(event);
  keepRefused(typed);
}

void ParamEditor::hideEvent(QHideEvent* event) {
  const QString typed = lineEdit()->text();
  QDoubleSpinBox::hideEvent(event);
  keepRefused(typed);
}

QString ParamEditor::commitTyped() {
  const QString typed = lineEdit()->text();
  if (rejection(typed).isEmpty()) interpretText();  // emits valueSiChanged when it changed
  keepRefused(typed);
  return message();
}

QStringList refusedFields(QWidget* root) {
  QStringList out;
  if (!root) return out;
  for (ParamEditor* e : root->findChildren<ParamEditor*>())
    if (const QString why = e->commitTyped(); !why.isEmpty()) out << why;
  return out;
}

void ParamEditor::keepRefused(const QString& typed) {
  // The spin box has put its value's text back; refused text is shown again as typed, and
  // the project keeps the value (D-BAD-UI-1).
  if (rejection(typed).isEmpty()) {
    showRefusal(false);
    return;
  }
  if (lineEdit()->text() != typed) lineEdit()->setText(typed);
  showRefusal(true);
}

void ParamEditor::fitMessageHeight() {
  if (!message_ || message_->isHidden() || width() <= 0) return;
  // The label sits in the field's column, as wide as the field.
  message_->setMinimumHeight(message_->heightForWidth(width()));
}

void ParamEditor::resizeEvent(QResizeEvent* event) {
  QDoubleSpinBox::resizeEvent(event);
  fitMessageHeight();
}

void ParamEditor::showRefusal(bool refused) {
  if (!message_) return;
  if (!refused) {
    message_text_.clear();
    message_->clear();
    message_->setMinimumHeight(0);
    message_->hide();
    lineEdit()->setPalette(QPalette());  // the theme's own again
    return;
  }
  QString text = rejection(lineEdit()->text()) + " " +
                 tr("The project keeps %1.").arg(textFromValue(value()) + suffix());
  // A number and its unit stay on one line when the message wraps ("2.30 m", not "2.30 / m").
  if (!meta_.unit.symbol.empty()) {
    const QString unit = QString::fromStdString(meta_.unit.symbol);
    const QString nbsp(QChar(0x00A0));
    text.replace(QRegularExpression("(\\d) " + QRegularExpression::escape(unit) + "(?!\\w)"),
                 "\\1" + nbsp + QString(unit).replace(' ', nbsp));
  }
  message_text_ = text;
  message_->setText(text);
  message_->show();
  fitMessageHeight();
  QPalette red = palette();
  red.setColor(QPalette::Text, toneColour(Tone::kError, red));
  lineEdit()->setPalette(red);
}

void addParamRow(QFormLayout* form, QWidget* label, ParamEditor* editor, QWidget* below) {
  auto* column = new QVBoxLayout;
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addWidget(editor);
  if (below) column->addWidget(below);
  column->addWidget(editor->messageLabel());
  form->addRow(label, column);
}

void addParamRow(QFormLayout* form, const QString& label, ParamEditor* editor) {
  addParamRow(form, new QLabel(label), editor);
}

}  // namespace exo::widgets
