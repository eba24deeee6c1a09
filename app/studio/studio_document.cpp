#include "studio_document.hpp"

#include <QUndoStack>

#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/rom/design.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/for_wearer.hpp"

namespace exo::studio {

namespace {

// One undoable change of the project. Consecutive edits of the same field (same `what`) merge
// into one step, so holding an arrow key on a spin box undoes in one go.
class EditCommand : public QUndoCommand {
 public:
  EditCommand(StudioDocument* doc, config::Project before, config::Project after, const QString& what)
      : doc_(doc), before_(std::move(before)), after_(std::move(after)), what_(what) {
    setText(what);
  }
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const EditCommand*>(other);
    if (o->what_ != what_) return false;
    after_ = o->after_;
    return true;
  }
  void undo() override { doc_->setProject(before_); }
  void redo() override { doc_->setProject(after_); }

 private:
  StudioDocument* doc_;
  config::Project before_, after_;
  QString what_;
};

}  // namespace

StudioDocument::StudioDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
  const auto dirs = defaultAssetSearchPath();
  for (const std::string& name : torque::listPresetNames(dirs)) {
    try {
      presets_.push_back(torque::findPreset(name, dirs));
    } catch (const InputError&) {
      // A broken preset file is left out of the list; `exostudio-cli curve --preset` names why.
    }
  }
  project_ = defaultProject();
  recomputeLoad();
  recomputeMechanism();
  connect(undo_, &QUndoStack::cleanChanged, this, &StudioDocument::fileChanged);
}

void StudioDocument::edit(const config::Project& next, const QString& what) {
  if (next == project_) return;
  undo_->push(new EditCommand(this, project_, next, what));  // push() calls redo()
}

void StudioDocument::setProject(const config::Project& project) {
  if (project == project_) return;
  const PartVersions before = versions_;
  if (project.wearer != project_.wearer) ++versions_.wearer;
  if (project.task != project_.task) ++versions_.task;
  if (project.mechanism != project_.mechanism) ++versions_.mechanism;
  if (project.rom_design != project_.rom_design) ++versions_.rom_design;
  if (project.controller != project_.controller) ++versions_.controller;
  project_ = project;
  recompute(before);
  emit changed();
}

void StudioDocument::recompute(const PartVersions& before) {
  const bool wearer = versions_.wearer != before.wearer, task = versions_.task != before.task,
             mechanism = versions_.mechanism != before.mechanism;
  // The load depends on the wearer and the task; its warnings on the device in use too.
  if (wearer || task || mechanism) recomputeLoad();
  // The curve depends on the mechanism and (motorised tau_low) the wearer; the assist fraction
  // at the PATA on the task too. The ROM design and the controller change neither.
  if (wearer || task || mechanism) recomputeMechanism();
}

bool StudioDocument::open(const QString& path, QString* error) {
  try {
    config::Project p = config::readProject(path.toStdString());
    makeWearer(p.wearer);  // already checked by the reader; cheap
    setProject(p);
    undo_->clear();
    file_path_ = path;
    emit fileChanged();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool StudioDocument::save(const QString& path, QString* error) {
  if (!result_.error.isEmpty()) {  // never write a project that could not be opened again
    if (error) *error = tr("The project has an input error and was not saved: %1").arg(result_.error);
    return false;
  }
  try {
    rom::checkRomDesign(project_.rom_design);  // the reader refuses what this refuses
  } catch (const InputError& e) {
    if (error) *error = tr("The range-of-motion design has an input error and was not saved: %1").arg(e.what());
    return false;
  }
  try {
    config::writeProject(path.toStdString(), project_);
    file_path_ = path;
    undo_->setClean();
    emit fileChanged();
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void StudioDocument::reset() {
  setProject(defaultProject());
  undo_->clear();
  file_path_.clear();
  emit fileChanged();
}

bool StudioDocument::isModified() const { return !undo_->isClean(); }

const torque::Preset* StudioDocument::currentPreset() const {
  if (!project_.mechanism) return nullptr;
  for (const auto& p : presets_)
    if (p.name == project_.mechanism->preset) return &p;
  return nullptr;
}

torque::ParamValues StudioDocument::mechanismValues() const {
  const torque::Preset* preset = currentPreset();
  if (!preset) return {};
  const auto mech = torque::makeMechanism(preset->mechanism);
  torque::ParamValues v = preset->params;
  const auto& metas = mech->params();
  for (std::size_t i = 0; i < metas.size(); ++i)
    if (auto it = project_.mechanism->params.find(metas[i].key); it != project_.mechanism->params.end())
      v[i] = it->second;
  try {
    v = torque::setForWearer(preset->mechanism, makeWearer(project_.wearer), v);  // the one tau_low rule
  } catch (const InputError&) {
    // An invalid wearer is reported by the load result; keep the stored value meanwhile.
  }
  return v;
}

namespace {
// `base` with its mechanism set to `preset` and `values` (SI, params() order), keyed by name.
config::Project setMechanism(config::Project base, const torque::Preset& preset,
                             const torque::ParamValues& values) {
  config::ProjectMechanism m;
  m.id = preset.mechanism;
  m.preset = preset.name;
  const auto mech = torque::makeMechanism(preset.mechanism);
  const auto& metas = mech->params();
  for (std::size_t i = 0; i < metas.size() && i < values.size(); ++i) m.params[metas[i].key] = values[i];
  base.mechanism = std::move(m);
  return base;
}
}  // namespace

config::Project StudioDocument::withMechanism(const torque::Preset& preset,
                                              const torque::ParamValues& values) const {
  return setMechanism(project_, preset, values);
}

config::Project StudioDocument::defaultProject() const {
  if (presets_.empty()) return {};
  const torque::Preset* chosen = &presets_.front();
  for (const auto& preset : presets_)
    if (preset.name == "pulley_hit_pose") chosen = &preset;
  return setMechanism(config::Project{}, *chosen, chosen->params);
}

void StudioDocument::recomputeLoad() {
  ++counts_.load;
  try {
    LoadResult r;
    r.wearer = makeWearer(project_.wearer);
    const auto grid = makeAngleGrid(degToRad(0.5), kPi);
    r.torque_Nm = calcLoadCurve(r.wearer, project_.task, grid);
    r.theta_rad = grid;
    r.peak = calcLoadPeak(calcLoadMoments(r.wearer, project_.task));
    r.target_torque_Nm = calcTargetTorque(r.wearer);
    r.inertia_kgm2 = calcArmInertia(r.wearer, project_.task);
    r.warnings = torque::findWearerWarnings(project_.wearer, project_.mechanism ? project_.mechanism->id : "");
    result_ = std::move(r);
  } catch (const InputError& e) {
    result_.error = QString::fromStdString(e.what());
  }
}

void StudioDocument::recomputeMechanism() {
  ++counts_.mechanism;
  std::vector<torque::Sensitivity> sensitivities = std::move(mech_result_.sensitivities);
  mech_result_ = MechanismResult{};
  const torque::Preset* preset = currentPreset();
  if (!preset) {
    if (project_.mechanism)
      mech_result_.error = tr("The project's preset '%1' is not installed")
                               .arg(QString::fromStdString(project_.mechanism->preset));
    return;
  }
  try {
    const auto mech = torque::makeMechanism(preset->mechanism);
    const torque::ParamValues values = mechanismValues();
    const auto grid = makeAngleGrid(degToRad(0.5), kPi);
    const torque::Curve curve = mech->calcCurve(values, grid);
    if (!curve.valid()) {
      mech_result_.error = QString::fromStdString(curve.invalid_reason);
      return;
    }
    mech_result_.metrics = torque::calcMetrics(*mech, values);
    mech_result_.torque_Nm = curve.torque_Nm;
    mech_result_.theta_rad = grid;
    // Two curves per parameter: only when the values themselves changed (a wearer edit changes
    // the motorised tau_low, and so the values, but not e.g. the pulley's).
    if (values != sensitivities_for_ || mech->id() != sensitivities_id_ || sensitivities.empty()) {
      ++counts_.sensitivities;
      sensitivities = torque::calcSensitivities(*mech, values);
      sensitivities_for_ = values;
      sensitivities_id_ = mech->id();
    }
    mech_result_.sensitivities = std::move(sensitivities);
    const Wearer w = makeWearer(project_.wearer);
    const double pata = mech_result_.metrics.peak.angle_rad;
    const double load = calcLoadTorque(w, project_.task, pata);
    if (load > 0.01) mech_result_.assist_at_pata = mech_result_.metrics.peak.torque_Nm / load;
  } catch (const InputError& e) {
    mech_result_ = MechanismResult{};
    mech_result_.error = QString::fromStdString(e.what());
    sensitivities_for_.clear();
  }
}

}  // namespace exo::studio
