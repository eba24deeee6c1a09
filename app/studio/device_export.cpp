// File > Export device configuration (device_export.hpp). The building, validation, signing,
// atomic write and read-back are core/config's (exo/project/device_export.hpp), shared with
// `exostudio-cli export`; this file maps the project onto it and shows the outcome.

#include "device_export.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <exception>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/common/version.hpp"
#include "exo/config/diff.hpp"
#include "exo/config/schema.hpp"
#include "exo/config/validate.hpp"
#include "exo/control/controller_settings.hpp"
#include "exo/project/device_export.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/widgets/param_editor.hpp"
#include "studio_document.hpp"

namespace exo::studio {

namespace {
QString q(const std::string& s) {
  return QString::fromStdString(s);
}
}  // namespace

QString DeviceExportResult::message() const {
  if (!written) {
    QString m = QObject::tr("The device configuration was not written:");
    for (const QString& r : reasons) m += "\n  • " + r;
    return m;
  }
  QString m = QObject::tr("Wrote %1 (%2, sha256 %3), signed with key %4.")
                  .arg(path, device_kind, sha256, key_id);
  m += key_created
           ? QObject::tr(" A new key pair was created; install the public key %1 on the device.")
                 .arg(public_key_path)
           : QObject::tr(" Public key for the device: %1").arg(public_key_path);
  if (previous_path.isEmpty()) return m;
  m += "\n" + QObject::tr("The file it replaced is kept as %1.").arg(previous_path);
  if (replaced_unreadable)
    return m + " " + QObject::tr("It was not a readable device configuration.");
  if (changes.isEmpty()) return m + " " + QObject::tr("Nothing changed by meaning.");
  m += " " + QObject::tr("Changes by meaning:");
  for (const QString& c : changes) m += "\n  • " + c;
  return m;
}

QString studioKeyDir() {
  // The same directory as `exostudio-cli keygen` and `export`: one key pair per user, whichever
  // tool signs, so one public key on the device verifies both.
  try {
    return QString::fromStdString(config::keyPathsIn("").dir);
  } catch (const std::exception&) {  // neither XDG_CONFIG_HOME nor HOME: Qt's own location
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation))
        .filePath("keys");
  }
}

ProjectExport exportInputsOf(const StudioDocument& doc) {
  const project::Project& project = doc.project();
  const torque::Preset* preset = doc.currentPreset();
  if (!project.mechanism || !preset)
    throw InputError("mechanism",
                     "the project has no installed torque generator; choose a preset in the "
                     "Torque generator panel");
  const auto kind = project::deviceKindForMechanism(preset->mechanism);
  if (!kind)
    throw InputError("mechanism",
                     "the " + preset->mechanism +
                         " generator has no device file; choose "
                         "motorised_hit_sase (semi-active), pulley_hit_pose or spring_cam");
  torque::Preset edited = *preset;
  edited.params = doc.mechanismValues();  // the project's values, as the torque view shows them
  edited.origin = "project mechanism (" + preset->name + ")";
  ProjectExport out{project::exportInputsFromPreset(*kind, edited), {}, makeWearer(project.wearer)};
  if (*kind == config::DeviceKind::SemiActive) {
    // The project's controller settings (D-STUDIO-CONTROL-2), its beta (D-STUDIO-CONTROL-4) and
    // its task angle, recorded as the task the rod was set for.
    out.inputs.controller = control::controllerSettingsFrom(project.controller);
    out.rail.beta_rad = edited.params[torque::motorised_param::kBeta];
    out.rail.task_rad = project.task.task_angle_rad;
    out.inputs.semi.target = project::assistTargetOf(project);  // and what level 1 follows
  }
  return out;
}

DeviceExportResult exportDeviceConfig(const StudioDocument& doc, const QString& path,
                                      const QString& key_dir) {
  DeviceExportResult out;
  out.path = path;
  try {
    const ProjectExport e = exportInputsOf(doc);
    const project::BuiltConfig built =
        project::buildDeviceConfig(e.inputs, e.wearer, e.rail, false, kVersion);
    out.device_kind = q(config::toString(built.config.device.kind));
    const std::vector<std::string> reasons = config::validateConfig(built.config);
    if (!reasons.empty()) {  // before a key is made or a file touched
      for (const auto& r : reasons) out.reasons << q(r);
      return out;
    }
    const project::StudioKey key =
        project::loadOrCreateKeyPair(config::keyPathsIn(key_dir.toStdString()));
    const project::ExportOutcome done =
        project::exportReplacing(path.toStdString(), built.config, key.secret);
    if (done.previous_path) out.previous_path = q(*done.previous_path);
    out.replaced_unreadable = done.replaced_unreadable;
    for (const config::FieldChange& c : done.changes) out.changes << q(c.path + ": " + c.text);
    out.written = true;
    out.sha256 = q(done.back.sha256);
    out.key_id = q(done.back.key_id);
    out.public_key_path = q(key.paths.public_path);
    out.key_created = key.created;
  } catch (const config::UnsafeConfigError& e) {
    for (const auto& r : e.reasons()) out.reasons << q(r);
  } catch (const std::exception& e) {
    out.reasons << q(e.what());
  }
  return out;
}

DeviceExporter::DeviceExporter(QWidget* window, StudioDocument* doc, QStatusBar* status)
    : QObject(window), window_(window), doc_(doc), status_(status) {}

void DeviceExporter::exportInteractively() {
  if (const QStringList refused = widgets::refusedFields(window_); !refused.isEmpty()) {
    exportTo(QString());  // says why, writes nothing
    return;
  }
  QString path = QFileDialog::getSaveFileName(window_, tr("Export device configuration"), QString(),
                                              tr("Device configuration (*.exodev.json *.json)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(".json")) path += ".exodev.json";
  exportTo(path);
}

DeviceExportResult DeviceExporter::exportTo(const QString& path, const QString& key_dir) {
  // A field showing text it does not take: the project is not what the screen says (issue 21).
  DeviceExportResult r;
  r.path = path;
  r.reasons = widgets::refusedFields(window_);
  r.fields_refused = !r.reasons.isEmpty();
  if (!r.fields_refused)
    r = exportDeviceConfig(*doc_, path, key_dir.isEmpty() ? studioKeyDir() : key_dir);
  status_->showMessage(r.written
                           ? tr("Wrote %1 (sha256 %2)").arg(QFileInfo(path).fileName(), r.sha256)
                           : tr("Device configuration refused: %n reason(s)", "",
                                static_cast<int>(r.reasons.size())));
  if (dialog_) dialog_->deleteLater();
  dialog_ = new QMessageBox(r.written ? QMessageBox::Information : QMessageBox::Warning,
                            r.written          ? tr("Device configuration written")
                            : r.fields_refused ? tr("A field is not taken")
                                               : tr("Unsafe device configuration refused"),
                            r.written ? tr("The device configuration was written and verified.")
                            : r.fields_refused
                                ? tr("A field shows a value the project does not have; nothing was "
                                     "written.")
                                : tr("The configuration was refused; nothing was written."),
                            QMessageBox::Ok, window_);
  dialog_->setObjectName("device_export_dialog");
  dialog_->setInformativeText(r.message());
  dialog_->setWindowModality(Qt::NonModal);
  dialog_->setAttribute(Qt::WA_DeleteOnClose, false);
  dialog_->show();  // non-modal: never blocks (tests read the text)
  return r;
}

}  // namespace exo::studio
