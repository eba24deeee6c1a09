// File > Export device configuration (device_export.hpp). The export is one core call,
// project::exportDevice (exo/project/export_device.hpp), the one `exostudio-cli export` makes,
// from project::exportInputsOf; this file only shows its report.

#include "device_export.hpp"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <exception>

#include "exo/common/check.hpp"
#include "exo/common/version.hpp"
#include "exo/config/diff.hpp"
#include "exo/config/schema.hpp"
#include "exo/project/device_project.hpp"
#include "exo/project/export_device.hpp"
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

DeviceExportResult exportDeviceConfig(const StudioDocument& doc, const QString& path,
                                      const QString& key_dir) {
  DeviceExportResult out;
  out.path = path;
  project::ExportReport r;
  try {
    const torque::Preset* preset = doc.currentPreset();
    if (!preset)
      throw InputError("mechanism",
                       "the project has no installed torque generator; choose a preset in the "
                       "Torque generator panel");
    project::ExportRequest request = project::exportInputsOf(doc.project(), *preset);
    request.studio_version = kVersion;
    request.path = path.toStdString();
    request.keys = config::keyPathsIn(key_dir.toStdString());
    request.key_use = project::KeyUse::LoadOrCreate;  // the studio makes its pair on first use
    r = project::exportDevice(request);
  } catch (const std::exception& e) {
    out.reasons << q(e.what());
    return out;
  }
  if (r.device_kind) out.device_kind = q(config::toString(*r.device_kind));
  for (const std::string& reason : r.reasons) out.reasons << q(reason);
  if (!r.written) return out;
  out.written = true;
  out.sha256 = q(r.sha256);
  out.key_id = q(r.key_id);
  out.public_key_path = q(r.public_key_path);
  out.key_created = r.key_created;
  if (r.previous_path) out.previous_path = q(*r.previous_path);
  out.replaced_unreadable = r.replaced_unreadable;
  for (const config::FieldChange& c : r.changes) out.changes << q(c.path + ": " + c.text);
  return out;
}

DeviceExporter::DeviceExporter(QWidget* window, StudioDocument* doc, QStatusBar* status)
    : QObject(window), window_(window), doc_(doc), status_(status) {}

std::optional<DeviceExportResult> fieldsRefusal(QWidget* window, const QString& path) {
  QStringList refused = widgets::refusedFields(window);
  if (refused.isEmpty()) return std::nullopt;
  DeviceExportResult r;  // the project is not what the screen says (issue 21)
  r.path = path;
  r.reasons = std::move(refused);
  r.fields_refused = true;
  return r;
}

void DeviceExporter::exportInteractively() {
  if (const auto refused = fieldsRefusal(window_, QString())) {
    present(*refused);  // says why before asking for a file; writes nothing
    return;
  }
  QString path = QFileDialog::getSaveFileName(window_, tr("Export device configuration"), QString(),
                                              tr("Device configuration (*.exodev.json *.json)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(".json")) path += ".exodev.json";
  exportTo(path);
}

DeviceExportResult DeviceExporter::exportTo(const QString& path, const QString& key_dir) {
  const auto refused = fieldsRefusal(window_, path);
  const DeviceExportResult r =
      refused ? *refused
              : exportDeviceConfig(*doc_, path, key_dir.isEmpty() ? studioKeyDir() : key_dir);
  present(r);
  return r;
}

void DeviceExporter::present(const DeviceExportResult& r) {
  status_->showMessage(r.written
                           ? tr("Wrote %1 (sha256 %2)").arg(QFileInfo(r.path).fileName(), r.sha256)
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
}

}  // namespace exo::studio
