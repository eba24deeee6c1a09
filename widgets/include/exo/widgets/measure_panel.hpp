#pragma once
// The measurement view: the clinician opens a side-view photo or video of the wearer with
// ArUco markers on trunk, upper arm and forearm (core/imaging measures it). A photo is shown with
// the markers' outlines and axes and the joint-angle arcs drawn over it, and the shoulder and
// elbow flexion beside it; a video gives the angle-over-time plot, its maximum (the range of
// motion) and the held task angle with its 1 s window marked (SPEC 4.3). The range of motion is
// shown beside the design's simulated one and the range measured with HIT-POSE (seed 001).
// Manual fallback: three points picked on the photo give an angle (calcThreePointAngle).
// Every new file or setup clears the old result first, so an error never leaves a stale result.

#include <QWidget>
#include <optional>

#include "exo/imaging/measure_media.hpp"
#include "exo/rom/design.hpp"

class QAreaSeries;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QStackedWidget;

namespace exo::widgets {

class CurvePlot;
class LongTask;
class MarkerSetupForm;
class MeasureImageView;

class MeasurePanel : public QWidget {
  Q_OBJECT
 public:
  explicit MeasurePanel(QWidget* parent = nullptr);

  /// Measures the photo or video at `path` with the current setup, on a worker thread (the view
  /// shows a progress bar with Cancel; measured() tells when it ended). Returns false at once
  /// when the file is missing or not a photo or video (the view shows why); the file's other
  /// problems (no markers) come with measured().
  bool openMedia(const QString& path);
  /// openMedia, then waits for the measurement: true when it measured without an error (tests,
  /// `exostudio --measure`).
  bool measureNow(const QString& path);
  /// A measurement is running.
  bool busy() const;
  LongTask* task() const { return long_task_; }
  /// Writes the printable marker sheet (PDF, SVG or PNG by extension, A4) for the current
  /// dictionary, ids and size. Returns the error message, empty on success.
  QString saveMarkerSheet(const QString& path);
  /// The design whose simulated sagittal ROM is shown beside a measured one.
  void setDesign(const rom::RomDesign& design);

  QString mediaPath() const { return path_; }
  /// The task angle the measurement gives (rad): a photo's shoulder flexion, a video's held
  /// task angle or three picked shoulder points; empty when nothing was measured. The fitting
  /// page takes it with one click.
  std::optional<double> taskAngle() const { return task_angle_; }
  /// The message shown (an error in red or a warning), empty when none.
  QString message() const;
  bool hasError() const { return has_error_; }

  MarkerSetupForm* setupForm() const { return setup_form_; }
  MeasureImageView* imageView() const { return image_; }
  CurvePlot* plot() const { return plot_; }
  QAreaSeries* taskWindow() const { return task_window_; }
  QLabel* shoulderLabel() const { return shoulder_; }
  QLabel* elbowLabel() const { return elbow_; }
  QLabel* romLabel() const { return rom_; }
  QLabel* taskLabel() const { return task_; }
  QPushButton* pickButton() const { return pick_; }
  QComboBox* pickJointBox() const { return pick_joint_; }
  QLabel* pickLabel() const { return pick_result_; }
  QCheckBox* rectifyBox() const { return rectify_; }

 signals:
  /// After every measurement attempt (success or not).
  void measured();

 private:
  void remeasure();
  void clearResults();
  void showError(const QString& text);
  void showWarning(const QString& text);
  void showPhoto(const imaging::PhotoMeasurement& m, const imaging::MarkerSetup& setup);
  void showVideo(const imaging::VideoMeasurement& v, const imaging::MarkerSetup& setup);
  void showPicked();
  QString romComparison(double measured_rad) const;

  QString path_;
  bool has_error_ = false;
  rom::RomDesign design_;
  MarkerSetupForm* setup_form_;
  QCheckBox* rectify_;
  QLabel* file_label_;
  QLabel* shoulder_;
  QLabel* elbow_;
  QLabel* rom_;
  QLabel* task_;
  std::optional<double> task_angle_;
  QLabel* message_;
  QLabel* sheet_label_;
  QPushButton* pick_;
  QComboBox* pick_joint_;
  QLabel* pick_result_;
  QStackedWidget* stack_;
  QLabel* placeholder_;
  MeasureImageView* image_;
  CurvePlot* plot_;
  LongTask* long_task_;
  QAreaSeries* task_window_ = nullptr;
  std::optional<CsvTable> angles_;  ///< the video's angles as `measure --csv` writes them
};

}  // namespace exo::widgets
