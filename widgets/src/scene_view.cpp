#include "exo/widgets/scene_view.hpp"

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "exo/widgets/scene_painter.hpp"
#include "scene_gl_widget.hpp"

namespace exo::widgets {

namespace {
// The software renderer's canvas: paints what SceneView holds.
class SoftwareCanvas : public QWidget {
 public:
  SoftwareCanvas(const ArmScene* scene, const OrbitCamera* camera, QWidget* parent)
      : QWidget(parent), scene_(scene), camera_(camera) {}

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    paintSceneSoftware(painter, *scene_, *camera_, size());
  }

 private:
  const ArmScene* scene_;
  const OrbitCamera* camera_;
};

// The labels, in a transparent child over either renderer (a QPainter inside paintGL lost them
// on Mesa under Xvfb; a child widget is composited over the OpenGL picture by Qt).
class Overlay : public QWidget {
 public:
  Overlay(const ArmScene* scene, const OrbitCamera* camera, QWidget* parent)
      : QWidget(parent), scene_(scene), camera_(camera) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setAttribute(Qt::WA_TranslucentBackground);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    paintSceneOverlay(painter, *scene_, *camera_, size());
  }

 private:
  const ArmScene* scene_;
  const OrbitCamera* camera_;
};

constexpr double kOrbitPerPx_rad = 0.01;  // 100 px turn the view by about 57 deg
}  // namespace

bool SceneView::openGlAvailable(QString* why) {
  auto no = [why](const QString& reason) {
    if (why) *why = reason;
    return false;
  };
  if (qEnvironmentVariable("EXOSTUDIO_SOFTWARE_3D") == "1")
    return no(tr("Software rendering, as EXOSTUDIO_SOFTWARE_3D=1 asks"));
  const QString platform = QGuiApplication::platformName();
  if (platform == "offscreen" || platform == "minimal")  // D-3D-3: QOpenGLWidget aborts there
    return no(tr("Software rendering: the %1 platform has no OpenGL").arg(platform));
  static const bool context_ok = [] {  // once per run: a context that can be made current
    QOpenGLContext context;
    if (!context.create()) return false;
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    const bool ok = surface.isValid() && context.makeCurrent(&surface);
    if (ok) context.doneCurrent();
    return ok;
  }();
  if (!context_ok) return no(tr("Software rendering: no OpenGL context could be created"));
  if (why) why->clear();
  return true;
}

SceneView::SceneView(QWidget* parent) : QWidget(parent) {
  setObjectName("scene_view");
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  use_gl_ = openGlAvailable(&fallback_reason_);
  // With OpenGL, a blank stands in until the view is first shown (showEvent, D-3D-5).
  canvas_ = use_gl_ ? new QWidget(this) : new SoftwareCanvas(&scene_, &camera_, this);
  canvas_->setObjectName("scene_canvas");
  canvas_->setAttribute(Qt::WA_TransparentForMouseEvents);  // this widget takes the mouse
  layout->addWidget(canvas_);
  overlay_ = new Overlay(&scene_, &camera_, canvas_);
  overlay_->setObjectName("scene_overlay");
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == canvas_ && event->type() == QEvent::Resize) overlay_->setGeometry(canvas_->rect());
  return QWidget::eventFilter(watched, event);
}

void SceneView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (!use_gl_ || gl_) return;
  auto* gl = new SceneGlWidget(&scene_, &camera_, this);
  gl->setObjectName("scene_canvas");
  gl->setAttribute(Qt::WA_TransparentForMouseEvents);
  overlay_->setParent(gl);
  delete layout()->replaceWidget(canvas_, gl);
  delete canvas_;
  gl_ = canvas_ = gl;
  gl->installEventFilter(this);  // the labels follow the canvas's size
  overlay_->show();
  redraw();
}

void SceneView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  overlay_->setGeometry(canvas_->rect());
}

void SceneView::setScene(ArmScene scene) {
  scene_ = std::move(scene);
  if (gl_) static_cast<SceneGlWidget*>(gl_)->sceneChanged();
  redraw();
}

void SceneView::setCamera(const OrbitCamera& camera) {
  camera_ = camera;
  redraw();
  emit cameraChanged();
}

void SceneView::resetCamera() {
  setCamera(OrbitCamera::home());
}

QImage SceneView::renderSoftware(QSize size) const {
  QImage image(size, QImage::Format_RGB32);
  QPainter painter(&image);
  paintSceneSoftware(painter, scene_, camera_, size);
  paintSceneOverlay(painter, scene_, camera_, size);
  return image;
}

void SceneView::redraw() {
  canvas_->update();
  overlay_->setGeometry(canvas_->rect());
  overlay_->update();
}

void SceneView::mousePressEvent(QMouseEvent* event) {
  last_ = event->position().toPoint();
  if (event->button() == Qt::MiddleButton ||
      (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier)))
    drag_ = Drag::Pan;
  else if (event->button() == Qt::LeftButton)
    drag_ = Drag::Orbit;
  setCursor(drag_ == Drag::Pan ? Qt::SizeAllCursor : Qt::ClosedHandCursor);
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return;
  const QPoint pos = event->position().toPoint(), d = pos - last_;
  last_ = pos;
  OrbitCamera c = camera_;
  if (drag_ == Drag::Orbit)
    c.orbit(-kOrbitPerPx_rad * d.x(), kOrbitPerPx_rad * d.y());
  else
    c.pan(d.x(), d.y(), height());
  setCamera(c);
}

void SceneView::mouseReleaseEvent(QMouseEvent*) {
  drag_ = Drag::None;
  unsetCursor();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent*) {
  resetCamera();
}

void SceneView::wheelEvent(QWheelEvent* event) {
  OrbitCamera c = camera_;
  c.zoom(event->angleDelta().y() / 120.0);
  setCamera(c);
  event->accept();
}

void SceneView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Home) {
    resetCamera();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace exo::widgets
