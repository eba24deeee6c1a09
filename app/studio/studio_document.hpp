#pragma once
// The studio's document: the one owner of what the user is designing (a config::Project: the
// wearer, the task, the mechanism, the ROM design, the controller settings) and of the results
// derived from it. Panels change it through edit(), which goes through the undo stack; views
// listen to changed(). Each input part has a version that grows when that part changes, and
// each result is recomputed only when a part it depends on changed (versions()). Files are
// read whole or not at all and written atomically.

#include <QObject>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/config/project_file.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/preset.hpp"

class QUndoStack;

namespace exo::studio {

/// Everything the views show about the wearer's load. When `error` is set the inputs were
/// rejected and the other fields hold the last valid result.
struct LoadResult {
  Wearer wearer;
  std::vector<double> theta_rad;  ///< 0-180 deg in 0.5 deg steps
  std::vector<double> torque_Nm;  ///< tau_load at each angle
  LoadPeak peak;
  double target_torque_Nm = 0.0;  ///< 0.5 tau_load(90 deg), straight arm, no tool
  double inertia_kgm2 = 0.0;
  /// About this wearer for the device in use (torque::findWearerWarnings).
  std::vector<torque::WearerWarning> warnings;
  QString error;
};

/// The chosen torque generator's curve and metrics against the wearer's load. When `error` is
/// set the parameter set is invalid (the reason) and nothing else is filled.
struct MechanismResult {
  std::vector<double> theta_rad;  ///< 0-180 deg in 0.5 deg steps
  std::vector<double> torque_Nm;
  torque::Metrics metrics;
  std::optional<double> assist_at_pata;  ///< tau / tau_load at the PATA (fraction)
  /// What one step of each parameter does (recomputed only when the values change).
  std::vector<torque::Sensitivity> sensitivities;
  QString error;
};

/// A version number per input part of the project: a part's number grows when it changes.
struct PartVersions {
  std::uint64_t wearer = 0, task = 0, mechanism = 0, rom_design = 0, controller = 0;
};

class StudioDocument : public QObject {
  Q_OBJECT
 public:
  explicit StudioDocument(QObject* parent = nullptr);

  const config::Project& project() const { return project_; }
  const WearerSpec& wearer() const { return project_.wearer; }
  const LoadCase& loadCase() const { return project_.task; }
  const LoadResult& loadResult() const { return result_; }
  const MechanismResult& mechanismResult() const { return mech_result_; }
  const PartVersions& versions() const { return versions_; }
  /// How many times each result was computed (for tests and the benchmark).
  struct RecomputeCounts {
    int load = 0, mechanism = 0, sensitivities = 0;
  };
  const RecomputeCounts& recomputeCounts() const { return counts_; }
  /// The presets found in the asset directories (may be empty on a broken install).
  const std::vector<torque::Preset>& presets() const { return presets_; }
  /// The preset the project's mechanism started from, or nullptr.
  const torque::Preset* currentPreset() const;
  /// The project's mechanism values in params() order (empty without a mechanism).
  torque::ParamValues mechanismValues() const;
  /// The project with the mechanism set to `preset` and `values` (SI, params() order).
  config::Project withMechanism(const torque::Preset& preset, const torque::ParamValues& values) const;
  /// The built-in default project: default wearer, default device (the HIT-POSE pulley preset
  /// when present, else the first preset).
  config::Project defaultProject() const;
  QUndoStack* undoStack() const { return undo_; }

  /// A user's edit: becomes one undoable step (consecutive edits of the same field merge).
  void edit(const config::Project& next, const QString& what);

  /// Replaces the project without an undo step (used by undo/redo and by open()).
  void setProject(const config::Project& project);

  /// Opens a project file. On failure the document is unchanged and `error` says why.
  bool open(const QString& path, QString* error);
  /// Saves to `path` atomically. On failure `error` says why and nothing on disk changed.
  bool save(const QString& path, QString* error);
  /// Back to the built-in default wearer, with a fresh undo history and no file.
  void reset();

  QString filePath() const { return file_path_; }
  bool isModified() const;

 signals:
  void changed();
  void fileChanged();

 private:
  void recompute(const PartVersions& before);
  void recomputeLoad();
  void recomputeMechanism();

  std::vector<torque::Preset> presets_;
  config::Project project_;
  LoadResult result_;
  MechanismResult mech_result_;
  PartVersions versions_;
  RecomputeCounts counts_;
  torque::ParamValues sensitivities_for_;  ///< the values the sensitivities are of
  std::string sensitivities_id_;
  QUndoStack* undo_;
  QString file_path_;
};

}  // namespace exo::studio
