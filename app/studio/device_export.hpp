#pragma once
// File > Export device configuration: the project's device file (SPEC 7), built by core/config's
// export path (device_export.hpp, the one the CLI uses), signed with the studio's own Ed25519
// key pair and written atomically.
//   * motorised mechanism -> the semi-active file: the level table of core/torque's motorised
//     model for the wearer at the project's rail angle beta, the project's task angle recorded,
//     the gains of the project's controller settings (refused when the loop is unstable);
//   * pulley / spring_cam -> the passive settings sheet from the project's mechanism values.
// An unsafe or impossible configuration is refused with every reason and nothing is written.
// The key pair is the CLI's (exostudio-cli keygen): $XDG_CONFIG_HOME/exostudio or
// ~/.config/exostudio, created on the first export when missing.

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "exo/config/device_config.hpp"
#include "exo/project/device_export.hpp"

class QMessageBox;
class QStatusBar;
class QWidget;

namespace exo::studio {

class StudioDocument;

struct DeviceExportResult {
  bool written = false;
  QString path;
  QString device_kind;  ///< "semi_active", "passive_pulley", "passive_spring_cam" (when built)
  QString sha256;       ///< of the canonical body, as read back
  QString key_id;
  QString public_key_path;   ///< the file to install on the device
  bool key_created = false;  ///< this export created the studio's key pair
  QStringList reasons;  ///< why nothing was written: every validation reason, or the input error
  /// Nothing was built: a field of the window shows text it does not take (reasons name them).
  bool fields_refused = false;
  /// When the export replaced a file: where its bytes were kept (path + ".previous"), and what
  /// changed by meaning (config::diffConfigs from the old file to the new one; empty when the
  /// old file was no readable configuration, see replaced_unreadable).
  QString previous_path;
  QStringList changes;
  bool replaced_unreadable = false;
  /// One paragraph for the status bar or a dialog.
  QString message() const;
};

/// The studio's key directory, the CLI's default: config::keyPathsIn("").dir.
QString studioKeyDir();

/// An export of nothing because a field of `window` shows text it does not take (its messages
/// as the reasons, fields_refused set); nullopt when every field's text is its value
/// (widgets::refusedFields, which commits what is typed first). Both export actions ask it.
std::optional<DeviceExportResult> fieldsRefusal(QWidget* window, const QString& path);

/// project::exportDevice of `doc`'s project (project::exportInputsOf) to `path` with the key
/// pair in `key_dir` (created when missing): a file already at `path` is kept as
/// `path.previous` and the result lists the changes by meaning. Never throws.
DeviceExportResult exportDeviceConfig(const StudioDocument& doc, const QString& path,
                                      const QString& key_dir);

/// The menu action's side: asks for the file, exports, shows the outcome in the status bar and
/// in a non-modal message box (so nothing blocks; tests read lastDialog()).
class DeviceExporter : public QObject {
  Q_OBJECT
 public:
  DeviceExporter(QWidget* window, StudioDocument* doc, QStatusBar* status);
  /// File dialog, then exportTo().
  void exportInteractively();
  /// Exports to `path` with the studio's key directory (or `key_dir` when given).
  DeviceExportResult exportTo(const QString& path, const QString& key_dir = QString());
  /// The message box of the last export (nullptr before any).
  QMessageBox* lastDialog() const { return dialog_; }

 private:
  /// The outcome in the status bar and in the non-modal message box.
  void present(const DeviceExportResult& r);

  QWidget* window_;
  StudioDocument* doc_;
  QStatusBar* status_;
  QMessageBox* dialog_ = nullptr;
};

}  // namespace exo::studio
