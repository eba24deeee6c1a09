#include "studio_document.hpp"

#include <QUndoStack>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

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
  recompute();
  connect(undo_, &QUndoStack::cleanChanged, this, &StudioDocument::fileChanged);
}

void StudioDocument::edit(const config::Project& next, const QString& what) {
  if (next == project_) return;
  undo_->push(new EditCommand(this, project_, next, what));  // push() calls redo()
}

void StudioDocument::setProject(const config::Project& project) {
  if (project == project_) return;
  project_ = project;
  recompute();
  emit changed();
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
  setProject(config::Project{});
  undo_->clear();
  file_path_.clear();
  emit fileChanged();
}

bool StudioDocument::isModified() const { return !undo_->isClean(); }

void StudioDocument::recompute() {
  try {
    LoadResult r;
    r.wearer = makeWearer(project_.wearer);
    const auto grid = makeAngleGrid(degToRad(0.5), kPi);
    r.torque_Nm = calcLoadCurve(r.wearer, project_.task, grid);
    r.theta_deg.reserve(grid.size());
    for (double t : grid) r.theta_deg.push_back(radToDeg(t));
    r.peak = calcLoadPeak(calcLoadMoments(r.wearer, project_.task));
    r.target_torque_Nm = calcTargetTorque(r.wearer);
    r.inertia_kgm2 = calcArmInertia(r.wearer, project_.task);
    r.warnings = checkFit(project_.wearer, fitRangeBowdenCable());
    result_ = std::move(r);
  } catch (const InputError& e) {
    result_.error = QString::fromStdString(e.what());
  }
}

}  // namespace exo::studio
