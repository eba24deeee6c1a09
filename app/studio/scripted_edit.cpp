#include "scripted_edit.hpp"

#include <nlohmann/json.hpp>

#include "exo/common/parse_number.hpp"
#include "studio_document.hpp"

namespace exo::studio {

QString applyScriptedEdit(StudioDocument& doc, const QString& key_eq_value) {
  const qsizetype eq = key_eq_value.indexOf('=');
  if (eq <= 0) return QObject::tr("--edit '%1' is not KEY=VALUE").arg(key_eq_value);
  const QString key = key_eq_value.left(eq);
  const QString text = key_eq_value.mid(eq + 1);
  const auto value = parseNumber(text.toStdString());
  if (!value)
    return QObject::tr("--edit %1 = '%2' is not accepted: expected a finite decimal number (SI)")
        .arg(key, text);
  nlohmann::json j = nlohmann::json::parse(project::formatProject(doc.project()));
  nlohmann::json* node = &j;
  for (const QString& part : key.split('.')) {
    const std::string k = part.toStdString();
    if (!node->is_object() || !node->contains(k))
      return QObject::tr(
                 "--edit %1: the project has no key '%2' (a key path of the project "
                 "file, e.g. wearer.mass_kg or mechanism.params.beta)")
          .arg(key, part);
    node = &(*node)[k];
  }
  if (!node->is_number() && !node->is_null())
    return QObject::tr("--edit %1: that key does not hold a number").arg(key);
  *node = *value;
  const project::ProjectRead r = project::salvageProject(j.dump(), "--edit", &doc.presets());
  if (!r.problems.empty())
    return QObject::tr("--edit %1 = %2: %3")
        .arg(key, text, QString::fromStdString(r.problems.front().message));
  doc.edit(r.project, QObject::tr("Change %1").arg(key));
  return {};
}

}  // namespace exo::studio
