#include "scene_gl_widget.hpp"

#include <QMatrix4x4>
#include <QPainter>
#include <QVector3D>
#include <vector>

#include "exo/widgets/scene_painter.hpp"

namespace exo::widgets {

namespace {
// GLSL 1.10 (OpenGL 2.0), which every Mesa driver offers in a compatibility context; the
// precision line lets the same text build on OpenGL ES.
const char* kVertexShader = R"(
attribute vec3 position;
attribute vec3 normal;
attribute vec3 colour;
uniform mat4 mvp;
varying vec3 v_normal;
varying vec3 v_colour;
void main() {
  v_normal = normal;
  v_colour = colour;
  gl_Position = mvp * vec4(position, 1.0);
})";
const char* kFragmentShader = R"(
#ifdef GL_ES
precision mediump float;
#endif
uniform vec3 light;
varying vec3 v_normal;
varying vec3 v_colour;
void main() {
  float shade = 0.35 + 0.65 * max(0.0, dot(normalize(v_normal), light));
  gl_FragColor = vec4(v_colour * shade, 1.0);
})";

QMatrix4x4 toQt(const Eigen::Matrix4d& m) {
  QMatrix4x4 q;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) q(r, c) = static_cast<float>(m(r, c));
  return q;
}
}  // namespace

SceneGlWidget::SceneGlWidget(const ArmScene* scene, const OrbitCamera* camera, QWidget* parent)
    : QOpenGLWidget(parent), scene_(scene), camera_(camera) {
  QSurfaceFormat format = QSurfaceFormat::defaultFormat();
  format.setDepthBufferSize(24);
  format.setSamples(4);
  setFormat(format);
}

SceneGlWidget::~SceneGlWidget() {
  makeCurrent();
  buffer_.destroy();
  program_.reset();
  doneCurrent();
}

void SceneGlWidget::initializeGL() {
  initializeOpenGLFunctions();
  program_ = std::make_unique<QOpenGLShaderProgram>();
  if (!program_->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) ||
      !program_->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) ||
      !program_->link()) {
    failure_ = tr("OpenGL shaders did not build: %1").arg(program_->log().trimmed());
    program_.reset();
    return;
  }
  if (!buffer_.create()) failure_ = tr("OpenGL could not make a vertex buffer");
  dirty_ = true;
}

void SceneGlWidget::upload() {
  // Flat shading: every triangle gets its own three vertices with the face's normal.
  std::vector<float> floats;
  for (const SceneObject& o : scene_->objects)
    floats.reserve(floats.size() + o.triangles.size() * 27);
  for (const SceneObject& o : scene_->objects)
    for (const auto& t : o.triangles) {
      const Eigen::Vector3d &a = o.vertices[t[0]], &b = o.vertices[t[1]], &c = o.vertices[t[2]];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.squaredNorm() == 0.0) continue;
      const Eigen::Vector3d un = n.normalized();
      for (const Eigen::Vector3d* v : {&a, &b, &c}) {
        for (int k = 0; k < 3; ++k) floats.push_back(static_cast<float>((*v)[k]));
        for (int k = 0; k < 3; ++k) floats.push_back(static_cast<float>(un[k]));
        for (int k = 0; k < 3; ++k)
          floats.push_back(static_cast<float>(o.colour[static_cast<std::size_t>(k)] / 255.0));
      }
    }
  buffer_.bind();
  buffer_.allocate(floats.data(), static_cast<int>(floats.size() * sizeof(float)));
  buffer_.release();
  vertex_count_ = static_cast<int>(floats.size() / 9);
  dirty_ = false;
}

void SceneGlWidget::paintGL() {
  if (!failure_.isEmpty() || !program_) {  // the software picture, with the reason
    QPainter painter(this);
    paintSceneSoftware(painter, *scene_, *camera_, size());
    painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignBottom | Qt::AlignLeft, failure_);
    return;
  }
  if (dirty_) upload();
  const QColor bg = kSceneBackground;
  glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);  // closed, outward meshes: the back faces are never seen
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  const double aspect = height() > 0 ? double(width()) / height() : 1.0;
  program_->bind();
  program_->setUniformValue("mvp", toQt(camera_->projectionMatrix(aspect) * camera_->viewMatrix()));
  const Eigen::Vector3d l = calcLightDirection(*camera_);
  program_->setUniformValue("light", QVector3D(float(l.x()), float(l.y()), float(l.z())));
  buffer_.bind();
  const int stride = static_cast<int>(9 * sizeof(float));
  program_->enableAttributeArray("position");
  program_->enableAttributeArray("normal");
  program_->enableAttributeArray("colour");
  program_->setAttributeBuffer("position", GL_FLOAT, 0, 3, stride);
  program_->setAttributeBuffer("normal", GL_FLOAT, static_cast<int>(3 * sizeof(float)), 3, stride);
  program_->setAttributeBuffer("colour", GL_FLOAT, static_cast<int>(6 * sizeof(float)), 3, stride);
  glDrawArrays(GL_TRIANGLES, 0, vertex_count_);
  program_->disableAttributeArray("position");
  program_->disableAttributeArray("normal");
  program_->disableAttributeArray("colour");
  buffer_.release();
  program_->release();
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace exo::widgets
