#pragma once
// The 3D view's canvas: the scene drawn through OpenGL (a QOpenGLWidget with Qt's QOpenGL*
// classes), or, where OpenGL is not available, by the software renderer of scene_painter.hpp
// with the same camera and colours: under the offscreen platform (Qt 6.4's QOpenGLWidget crashes
// there), when no OpenGL context can be created, or when EXOSTUDIO_SOFTWARE_3D=1 asks for it
// (docs/decisions.md D-3D-3). Drag to orbit, Shift+drag or the middle button to pan, the wheel to
// zoom, Home or a double-click to reset the camera.

#include <QImage>
#include <QWidget>

#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/orbit_camera.hpp"

namespace exo::widgets {

class SceneView : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);

  /// Whether this platform gets the OpenGL renderer, and if not why (for the note under the view).
  static bool openGlAvailable(QString* why = nullptr);

  /// Whether the view draws through OpenGL. The QOpenGLWidget itself is made when the view is
  /// first shown: once a window holds one, Qt composes every repaint of that window through
  /// OpenGL, which on Mesa's llvmpipe made every edit of the torque view wait for a frame
  /// (docs/decisions.md D-3D-5).
  bool usesOpenGl() const { return use_gl_; }
  /// Empty with OpenGL; otherwise why the picture is software-rendered.
  QString fallbackReason() const { return fallback_reason_; }

  void setScene(ArmScene scene);
  const ArmScene& scene() const { return scene_; }

  const OrbitCamera& camera() const { return camera_; }
  void setCamera(const OrbitCamera& camera);
  /// Back to OrbitCamera::home().
  void resetCamera();

  /// The scene drawn by the software renderer, overlay included, at `size` (tests, exports).
  QImage renderSoftware(QSize size) const;

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {240, 180}; }

 signals:
  void cameraChanged();

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void redraw();

  ArmScene scene_;
  OrbitCamera camera_;
  QWidget* canvas_ = nullptr;  ///< the renderer: gl_, the software canvas, or a blank until shown
  QWidget* gl_ = nullptr;
  bool use_gl_ = false;
  QWidget* overlay_ = nullptr;  ///< the labels, over the canvas
  QString fallback_reason_;
  QPoint last_;
  enum class Drag { None, Orbit, Pan } drag_ = Drag::None;
};

}  // namespace exo::widgets
