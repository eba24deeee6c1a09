#pragma once
// The OpenGL renderer of SceneView: the scene's triangles flat-shaded (one normal per face,
// the light and shade of scene_painter.hpp) with a depth buffer; SceneView lays the labels over
// it in a child widget. Private to widgets/.

#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>
#include <functional>
#include <memory>

#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/orbit_camera.hpp"

namespace exo::widgets {

class SceneGlWidget : public QOpenGLWidget, protected QOpenGLFunctions {
 public:
  /// `scene` and `camera` are read at every paint (SceneView owns them).
  SceneGlWidget(const ArmScene* scene, const OrbitCamera* camera, QWidget* parent);
  ~SceneGlWidget() override;
  /// The scene's triangles changed: upload them at the next paint.
  void sceneChanged() { dirty_ = true; }
  /// Why OpenGL failed in initializeGL (the view then paints the software picture), or empty.
  QString failure() const { return failure_; }

 protected:
  void initializeGL() override;
  void paintGL() override;

 private:
  void upload();

  const ArmScene* scene_;
  const OrbitCamera* camera_;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  QOpenGLBuffer buffer_{QOpenGLBuffer::VertexBuffer};
  int vertex_count_ = 0;
  bool dirty_ = true;
  QString failure_;
};

}  // namespace exo::widgets
