#include "exo/widgets/measure_panel.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <memory>

#include "exo/common/check.hpp"
#include "exo/common/hold_window.hpp"
#include "exo/common/units.hpp"
#include "exo/imaging/joint_angles.hpp"
#include "exo/imaging/marker_sheet.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/reference.hpp"
#include "exo/widgets/curve_plot.hpp"
#include "exo/widgets/long_task.hpp"
#include "exo/widgets/marker_setup_form.hpp"
#include "exo/widgets/marker_sheet_page.hpp"
#include "exo/widgets/measure_image_view.hpp"
#include "exo/widgets/plot_export.hpp"
#include "exo/widgets/theme.hpp"
#include "measure_overlay.hpp"

namespace exo::widgets {

using namespace exo::imaging;

namespace {

const QColor kShoulderColor = kMeasureShoulderColor;
const QColor kElbowColor = kMeasureElbowColor;
const QColor kTaskColor(0x2c, 0xa0, 0x2c);

QString deg(double rad) {
  return measureDegrees(rad);
}

std::string localPath(const QString& path) {
  return QFile::encodeName(path).toStdString();
}

QLabel* resultLabel(const char* name) {
  auto* l = new QLabel;
  l->setObjectName(name);
  l->setTextFormat(Qt::RichText);
  l->setWordWrap(true);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return l;
}

}  // namespace

MeasurePanel::MeasurePanel(QWidget* parent) : QWidget(parent) {
  setup_form_ = new MarkerSetupForm;
  setup_form_->setObjectName("measure_setup");
  rectify_ =
      new QCheckBox(tr("Undo camera tilt (markers on flat plates)"));  // off: D-STUDIO-MEASURE-2
  rectify_->setObjectName("measure_rectify");
  rectify_->setToolTip(
      tr("Removes a tilted camera from the markers' square shape. Leave off for "
         "markers stuck on round arms (D-IMAGING-3)."));
  auto* sheet = new QPushButton(tr("Save marker sheet…"));
  sheet->setObjectName("measure_sheet");
  sheet_label_ = new QLabel;
  sheet_label_->setObjectName("measure_sheet_status");
  sheet_label_->setWordWrap(true);

  auto* setup_box = new QGroupBox(tr("Markers"));
  auto* sl = new QVBoxLayout(setup_box);
  sl->addWidget(setup_form_);
  sl->addWidget(rectify_);
  sl->addWidget(sheet);
  sl->addWidget(sheet_label_);

  shoulder_ = resultLabel("measure_shoulder");
  elbow_ = resultLabel("measure_elbow");
  rom_ = resultLabel("measure_rom");
  task_ = resultLabel("measure_task");
  message_ = resultLabel("measure_message");
  message_->setTextFormat(Qt::PlainText);
  auto* result_box = new QGroupBox(tr("Measured"));
  auto* rl = new QVBoxLayout(result_box);
  for (QLabel* l : {shoulder_, elbow_, rom_, task_, message_}) rl->addWidget(l);

  pick_joint_ = new QComboBox;
  pick_joint_->setObjectName("measure_pick_joint");
  pick_joint_->addItem(tr("Shoulder: hip, shoulder, elbow"), "shoulder");
  pick_joint_->addItem(tr("Elbow: shoulder, elbow, wrist"), "elbow");
  pick_ = new QPushButton(tr("Pick three points"));
  pick_->setObjectName("measure_pick");
  pick_->setCheckable(true);
  pick_result_ = resultLabel("measure_pick_result");
  auto* pick_box = new QGroupBox(tr("Manual: three points on the photo"));
  auto* pl = new QVBoxLayout(pick_box);
  pl->addWidget(pick_joint_);
  pl->addWidget(pick_);
  pl->addWidget(pick_result_);

  auto* left = new QWidget;
  auto* ll = new QVBoxLayout(left);
  ll->setContentsMargins(0, 0, 0, 0);
  ll->addWidget(setup_box);
  ll->addWidget(result_box);
  ll->addWidget(pick_box);
  ll->addStretch(1);
  left->setFixedWidth(340);

  auto* open_button = new QPushButton(tr("Open photo or video…"));
  open_button->setObjectName("measure_open");
  file_label_ = new QLabel;
  file_label_->setObjectName("measure_file");
  file_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  image_ = new MeasureImageView;
  image_->setObjectName("measure_image");
  plot_ = new CurvePlot;
  plot_->setObjectName("measure_plot");
  new PlotExporter(plot_, [this] { return angles_; });
  placeholder_ = new QLabel(
      tr("Open a side-view photo or video of the wearer with ArUco markers on the trunk, the "
         "upper arm and the forearm, each with its printed top toward the shoulder (print them "
         "with <i>Save marker sheet…</i>).<br><br>A photo gives the shoulder and elbow flexion; "
         "a video gives the angles over time, the range of motion and the held task angle."));
  placeholder_->setWordWrap(true);
  placeholder_->setAlignment(Qt::AlignCenter);
  placeholder_->setMargin(40);
  stack_ = new QStackedWidget;
  stack_->addWidget(placeholder_);
  stack_->addWidget(image_);
  stack_->addWidget(plot_);

  auto* right = new QVBoxLayout;
  auto* top = new QHBoxLayout;
  top->addWidget(open_button);
  top->addWidget(file_label_, 1);
  right->addLayout(top);
  long_task_ = new LongTask;
  long_task_->setObjectName("measure_task");
  right->addWidget(long_task_);
  right->addWidget(stack_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(left);
  layout->addLayout(right, 1);

  connect(open_button, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open photo or video"), QFileInfo(path_).absolutePath(),
        tr("Photos and videos (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.avi *.mp4 *.mov *.mkv);;"
           "All files (*)"));
    if (!path.isEmpty()) openMedia(path);
  });
  connect(sheet, &QPushButton::clicked, this, [this] {
    QString path = QFileDialog::getSaveFileName(this, tr("Save marker sheet"), "markers.pdf",
                                                tr("Marker sheet (*.pdf *.png *.svg)"));
    if (!path.isEmpty()) saveMarkerSheet(path);
  });
  connect(setup_form_, &MarkerSetupForm::changed, this, &MeasurePanel::remeasure);
  connect(rectify_, &QCheckBox::toggled, this, &MeasurePanel::remeasure);
  connect(pick_, &QPushButton::toggled, this, [this](bool on) {
    pick_->setText(on ? tr("Picking… (press to stop)") : tr("Pick three points"));
    image_->setPicking(on);
    image_->clearPicked();
    showPicked();
  });
  connect(pick_joint_, &QComboBox::currentIndexChanged, this, &MeasurePanel::showPicked);
  connect(image_, &MeasureImageView::pointPicked, this, &MeasurePanel::showPicked);
  clearResults();
}

void MeasurePanel::setDesign(const rom::RomDesign& design) {
  design_ = design;
  if (rom_->property("rom_rad").isValid())
    rom_->setText(rom_->property("rom_head").toString() +
                  romComparison(rom_->property("rom_rad").toDouble()));
}

bool MeasurePanel::openMedia(const QString& path) {
  path_ = path;
  remeasure();
  if (path_.isEmpty()) showError(tr("No file given: choose a photo or video"));
  return !has_error_;  // the file's own problems come with measured()
}

QString MeasurePanel::message() const {
  return message_->text();
}

void MeasurePanel::clearResults() {
  has_error_ = false;
  angles_.reset();
  const QString none = tr("—");
  shoulder_->setText(tr("Shoulder flexion: %1").arg(none));
  elbow_->setText(tr("Elbow flexion: %1").arg(none));
  rom_->setText(tr("Range of motion: %1").arg(none));
  rom_->setProperty("rom_rad", QVariant());
  task_->setText(tr("Task angle: %1").arg(none));
  task_angle_.reset();
  message_->clear();
  message_->hide();
  image_->setImage(QImage());
  for (const char* id : {"shoulder", "elbow", "rom", "task"}) plot_->removeCurve(id);
  if (task_window_) {
    plot_->chart()->removeSeries(task_window_);
    delete task_window_;
    task_window_ = nullptr;
  }
  stack_->setCurrentWidget(placeholder_);
  pick_->setChecked(false);
  pick_->setEnabled(false);
  pick_result_->setText(tr("Open a photo, then pick three points on it."));
  file_label_->setText(path_.isEmpty() ? tr("No file open") : path_);
}

void MeasurePanel::showError(const QString& text) {
  has_error_ = true;
  setTone(message_, Tone::kError);
  message_->setText(text);
  message_->show();
}

void MeasurePanel::showWarning(const QString& text) {
  setTone(message_, Tone::kCaution);
  message_->setText(text);
  message_->show();
}

void MeasurePanel::remeasure() {
  clearResults();  // docs/decisions.md D-STUDIO-MEASURE-1
  if (path_.isEmpty()) {
    long_task_->cancel();
    return;
  }
  // The setup and the file's kind are checked here, at once; the measuring runs on a worker
  // thread with a progress bar and Cancel (D-TASK-2, which replaced D-STUDIO-MEASURE-7).
  MeasureOptions opt;
  std::string file;
  bool photo = false;
  try {
    opt.setup = setup_form_->setup();
    checkMarkerSetup(opt.setup);
    opt.rectify = rectify_->isChecked();
    file = localPath(path_);
    photo = probeMedia(file) == MediaKind::Photo;
  } catch (const InputError& e) {
    long_task_->cancel();
    showError(QString::fromStdString(e.what()));
    emit measured();
    return;
  }
  auto photo_result = std::make_shared<PhotoMeasurement>();
  auto video_result = std::make_shared<VideoMeasurement>();
  const QString name = QFileInfo(path_).fileName();
  long_task_->start(
      photo ? tr("Measuring the photo %1…").arg(name) : tr("Measuring the video %1…").arg(name),
      [file, opt, photo, photo_result, video_result](const Progress& progress) {
        if (photo)
          *photo_result = measurePhoto(file, opt);
        else
          *video_result = measureVideo(file, opt, progress);
      },
      [this, photo, photo_result, video_result, setup = opt.setup](std::exception_ptr error) {
        try {
          if (error) std::rethrow_exception(error);
          if (photo)
            showPhoto(*photo_result, setup);
          else
            showVideo(*video_result, setup);
        } catch (const Cancelled&) {
          showWarning(
              tr("Measurement cancelled: nothing was measured. Open the file again to "
                 "measure it."));
        } catch (const InputError& e) {
          showError(QString::fromStdString(e.what()));
        } catch (const std::exception& e) {
          showError(tr("Could not measure %1: %2").arg(path_, QString::fromStdString(e.what())));
        }
        emit measured();
      });
}

bool MeasurePanel::busy() const {
  return long_task_->busy();
}

bool MeasurePanel::measureNow(const QString& path) {
  if (!openMedia(path)) return false;
  long_task_->wait();
  return !has_error_;
}

void MeasurePanel::showPhoto(const PhotoMeasurement& m, const MarkerSetup& setup) {
  const FrameMeasurement& fr = m.frame;
  const QImage picture(path_);  // Qt reads the file itself; OpenCV stays inside core/imaging
  image_->setImage(picture);
  stack_->setCurrentWidget(picture.isNull() ? static_cast<QWidget*>(placeholder_) : image_);
  pick_->setEnabled(!picture.isNull());
  showPicked();
  file_label_->setText(tr("%1 — photo, %2 × %3 px").arg(path_).arg(m.width_px).arg(m.height_px));

  MeasureOverlay overlay = makeMeasureOverlay(fr, setup.facing);  // a pure function, tested alone
  image_->setOverlay(std::move(overlay.markers), std::move(overlay.angles));

  const QString not_measured = tr("not measured");
  shoulder_->setText(tr("Shoulder flexion: <b>%1</b>")
                         .arg(fr.shoulder_rad ? deg(*fr.shoulder_rad) : not_measured));
  elbow_->setText(
      tr("Elbow flexion: <b>%1</b>").arg(fr.elbow_rad ? deg(*fr.elbow_rad) : not_measured));
  rom_->setText(tr("Range of motion: from a video"));
  task_->setText(tr("Task angle: from a video"));
  task_angle_ = fr.shoulder_rad;
  const QString missing = QString::fromStdString(describeMissing(fr, setup));
  if (!fr.shoulder_rad && !fr.elbow_rad) {
    QString msg = tr("No angle can be measured in this photo: %1").arg(missing);
    if (!m.other_dictionaries.empty()) {
      QStringList names;
      for (const auto& d : m.other_dictionaries) names << QString::fromStdString(d);
      msg += tr(". Markers of another dictionary are in the picture: %1 (choose it above)")
                 .arg(names.join(", "));
    }
    if (!picture.isNull()) msg += tr(". You can still pick three points on the photo.");
    showError(msg);
  } else if (!missing.isEmpty()) {
    showWarning(missing);
  }
  if (picture.isNull())
    showWarning(message_->text() + (message_->text().isEmpty() ? "" : "\n") +
                tr("This image format cannot be displayed here; the angles above are measured."));
}

// D-STUDIO-MEASURE-6: the design's simulated sagittal ROM and HIT-POSE's measured one.
QString MeasurePanel::romComparison(double measured_rad) const {
  QString s = "<br>";
  try {
    const rom::RomRanges sim = rom::calcRomRanges(design_, {});
    s += sim.valid ? tr("Simulated for the design: %1").arg(deg(sim.sagittal_max.angle_rad))
                   : tr("Simulated for the design: no free pose");
    s += tr(" (%1 %2)")
             .arg(measured_rad <= sim.sagittal_max.angle_rad ? tr("covers") : tr("below"),
                  tr("the measured ROM"));
  } catch (const InputError& e) {
    s += tr("Simulated for the design: %1").arg(QString::fromStdString(e.what()).toHtmlEscaped());
  }
  const auto& hit = rom::measuredRomHitPose().rows.at(0);
  s += "<br>" + tr("Measured with HIT-POSE (seed 001): %1").arg(deg(hit.with_rad));
  return s;
}

void MeasurePanel::showVideo(const VideoMeasurement& v, const MarkerSetup& setup) {
  const QString rule = QString::fromStdString(describeHoldRule("°"));
  const std::size_t n = v.time_s.size();
  file_label_->setText(
      tr("%1 — video, %2 frames at %3 fps").arg(path_).arg(n).arg(v.fps, 0, 'g', 4));
  stack_->setCurrentWidget(plot_);
  angles_ = imaging::makeVideoAngleTable(v);
  const double t_end = n > 0 ? std::max(v.time_s.back(), 1.0) : 1.0;
  plot_->setAxes(tr("Joint angles over time"), tr("Time t (s)"), 0.0, std::ceil(t_end),
                 tr("Flexion (deg)"));
  plot_->setAutoTicks(false);      // whole seconds, below
  if (std::ceil(t_end) <= 15.0) {  // a tick per whole second, so "%.0f" labels are exact
    plot_->axisX()->setTickCount(static_cast<int>(std::ceil(t_end)) + 1);
  } else {
    plot_->axisX()->applyNiceNumbers();
  }
  auto degs = [](const std::vector<double>& rad) {
    std::vector<double> d(rad.size());
    std::transform(rad.begin(), rad.end(), d.begin(), [](double r) { return radToDeg(r); });
    return d;
  };
  plot_->setCurve("shoulder", tr("Shoulder"), v.shoulder.time_s, degs(v.shoulder.angle_rad),
                  QPen(kShoulderColor, 2.5));
  if (!v.elbow.time_s.empty())
    plot_->setCurve("elbow", tr("Elbow"), v.elbow.time_s, degs(v.elbow.angle_rad),
                    QPen(kElbowColor, 2.0));
  const double rom_deg = radToDeg(v.shoulder_max.angle_rad);
  plot_->setMarker("rom", tr("ROM %1").arg(deg(v.shoulder_max.angle_rad)), v.shoulder_max.time_s,
                   rom_deg, kShoulderColor.darker(130));

  if (!v.shoulder.angle_rad.empty()) {
    const auto [lo, hi] =
        std::minmax_element(v.shoulder.angle_rad.begin(), v.shoulder.angle_rad.end());
    shoulder_->setText(tr("Shoulder flexion: %1 to %2 in %3 of %4 frames")
                           .arg(deg(*lo), deg(*hi))
                           .arg(v.shoulder.time_s.size())
                           .arg(n));
  }
  elbow_->setText(v.elbow_max ? tr("Elbow flexion: largest <b>%1</b> at %2 s")
                                    .arg(deg(v.elbow_max->angle_rad))
                                    .arg(v.elbow_max->time_s, 0, 'f', 2)
                              : tr("Elbow flexion: not measured"));
  const QString rom_head = tr("Range of motion (largest shoulder flexion): <b>%1</b> at %2 s")
                               .arg(deg(v.shoulder_max.angle_rad))
                               .arg(v.shoulder_max.time_s, 0, 'f', 2);
  rom_->setProperty("rom_head", rom_head);
  rom_->setProperty("rom_rad", v.shoulder_max.angle_rad);
  rom_->setText(rom_head + romComparison(v.shoulder_max.angle_rad));

  if (v.held) {
    task_angle_ = v.held->mean_rad;
    const double t0 = v.held->start_s, t1 = t0 + kHoldWindowS;  // SPEC 4.3
    plot_->setCurve("task", tr("Task %1").arg(deg(v.held->mean_rad)), {t0, t1},
                    {radToDeg(v.held->mean_rad), radToDeg(v.held->mean_rad)},
                    QPen(kTaskColor, 3.0));
    auto* upper = new QLineSeries;
    auto* lower = new QLineSeries;
    const double y0 = plot_->axisY()->min(), y1 = plot_->axisY()->max();
    upper->append({QPointF(t0, y1), QPointF(t1, y1)});
    lower->append({QPointF(t0, y0), QPointF(t1, y0)});
    task_window_ = new QAreaSeries(upper, lower);
    upper->setParent(task_window_);  // QAreaSeries does not own its edge series
    lower->setParent(task_window_);
    task_window_->setObjectName("task_window");
    task_window_->setName(tr("Held %1").arg(QString::fromStdString(describeHoldWindow())));
    QColor fill = kTaskColor;
    fill.setAlpha(45);
    task_window_->setBrush(fill);
    task_window_->setPen(QPen(kTaskColor, 1.0, Qt::DashLine));
    plot_->chart()->addSeries(task_window_);
    task_window_->attachAxis(plot_->axisX());
    task_window_->attachAxis(plot_->axisY());
    task_->setText(tr("Task angle (first %1): <b>%2</b>, %3–%4 s, spread %5")
                       .arg(rule)
                       .arg(deg(v.held->mean_rad))
                       .arg(t0, 0, 'f', 2)
                       .arg(t1, 0, 'f', 2)
                       .arg(deg(v.held->spread_rad)));
  } else {
    task_->setText(tr("Task angle: none (no %1)").arg(rule));
  }
  if (const std::string missing = describeMissingMarkers(v, setup); !missing.empty())
    showWarning(QString::fromStdString(missing));
}

void MeasurePanel::showPicked() {
  if (!pick_->isChecked()) {
    pick_result_->setText(pick_->isEnabled()
                              ? tr("Press the button, then click three points on the photo.")
                              : tr("Open a photo, then pick three points on it."));
    return;
  }
  const bool shoulder = pick_joint_->currentData().toString() == "shoulder";
  const QStringList names = shoulder ? QStringList{tr("hip"), tr("shoulder"), tr("elbow")}
                                     : QStringList{tr("shoulder"), tr("elbow"), tr("wrist")};
  const auto& pts = image_->pickedPoints();
  if (pts.size() < 3) {
    pick_result_->setText(tr("Click point %1 of 3: the %2.")
                              .arg(pts.size() + 1)
                              .arg(names[static_cast<qsizetype>(pts.size())]));
    return;
  }
  const Vec2 a{pts[0].x(), pts[0].y()}, b{pts[1].x(), pts[1].y()}, c{pts[2].x(), pts[2].y()};
  try {
    const Facing facing = setup_form_->setup().facing;
    const double vertex = calcThreePointAngle(a, b, c);
    const double flexion =
        shoulder ? calcShoulderFromPoints(a, b, c, facing) : calcElbowFromPoints(a, b, c, facing);
    pick_result_->setProperty("vertex_rad", vertex);
    if (shoulder) {
      task_angle_ = flexion;
      emit measured();
    }
    pick_result_->setText(
        tr("Angle at the %1: <b>%2</b><br>%3 flexion: <b>%4</b><br>"
           "<small>Click again to start over.</small>")
            .arg(names[1], deg(vertex), shoulder ? tr("Shoulder") : tr("Elbow"), deg(flexion)));
  } catch (const InputError& e) {
    pick_result_->setText(QString::fromStdString(e.what()).toHtmlEscaped());
  }
}

QString MeasurePanel::saveMarkerSheet(const QString& path) {
  try {
    MarkerSetup setup = setup_form_->setup();
    checkMarkerSetup(setup);
    MarkerSheetSpec spec;
    spec.dictionary = setup.dictionary;
    spec.ids = {setup.ids.begin(), setup.ids.end()};
    spec.marker_m = setup_form_->markerSizeM();
    spec.setup = setup;
    writeMarkerSheet(localPath(path), spec);
    setTone(sheet_label_, std::nullopt);
    sheet_label_->setText(
        tr("Saved %1 (print at 100 %, check the 100 mm bar)").arg(QFileInfo(path).fileName()));
    return {};
  } catch (const std::exception& e) {
    const QString msg = QString::fromStdString(e.what());
    setTone(sheet_label_, Tone::kError);
    sheet_label_->setText(msg);
    return msg;
  }
}

}  // namespace exo::widgets
