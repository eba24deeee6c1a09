#pragma once
// `exostudio --edit KEY=VALUE`: an edit made as if typed, for scripted checks and tests (the
// autosave test edits a child studio this way before killing it). KEY is a project file key
// path (wearer.mass_kg, task.tool_mass_kg, mechanism.params.beta), VALUE a number in SI as in
// the file. The project goes through the one project reader, so what a panel would refuse is
// refused here, and the edit is one undoable step, unsaved, like any other.

#include <QString>

namespace exo::studio {

class StudioDocument;

/// Applies `key_eq_value` to `doc`; empty on success, else why (naming the key and the value).
QString applyScriptedEdit(StudioDocument& doc, const QString& key_eq_value);

}  // namespace exo::studio
