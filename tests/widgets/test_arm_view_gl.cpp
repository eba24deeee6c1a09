// The 3D view's OpenGL renderer under Xvfb (Mesa llvmpipe): it is chosen where OpenGL works,
// draws the arm where the software renderer does, and follows the angle (issue 12).
#include <QOpenGLWidget>
#include <QTest>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/scene_painter.hpp"
#include "exo/widgets/scene_view.hpp"
#include "qt_test_main.hpp"

using namespace exo;
using namespace exo::widgets;

namespace {
const SceneMeshes& meshes() {
  static const SceneMeshes m = loadSceneMeshes(std::string(EXOSTUDIO_ASSET_DIR) + "/meshes");
  return m;
}

ArmScene sceneAt(double s_deg) {
  SceneInputs in;
  in.pose = {0.0, degToRad(s_deg)};
  in.mechanism = "pulley";
  return buildArmScene(meshes(), in);
}

// Pixels of the skin colour (any shade of it) and their mean row.
std::pair<int, double> skin(const QImage& img) {
  int n = 0;
  double sy = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      const double k = qRed(p) / double(kSkinColour[0]);
      if (k > 0.3 && std::abs(qGreen(p) - kSkinColour[1] * k) < 14 &&
          std::abs(qBlue(p) - kSkinColour[2] * k) < 14) {
        ++n;
        sy += y;
      }
    }
  return {n, n ? sy / n : 0.0};
}
}  // namespace

class TestArmViewGl : public QObject {
  Q_OBJECT
 private slots:
  void openGlIsUsedUnderXvfb() {
    QString why;
    QVERIFY2(SceneView::openGlAvailable(&why), qPrintable(why));
    SceneView view;
    QVERIFY(view.usesOpenGl());
    QVERIFY(view.fallbackReason().isEmpty());
  }

  // D-3D-5: the QOpenGLWidget is made when the view is first shown, so a window whose 3D view
  // was never opened keeps raster composition; the labels then cover the whole picture.
  void theGlWidgetIsMadeWhenTheViewIsFirstShown() {
    SceneView view;
    QVERIFY(view.usesOpenGl());
    QVERIFY(view.findChild<QOpenGLWidget*>() == nullptr);
    view.resize(600, 450);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    auto* gl = view.findChild<QOpenGLWidget*>();
    QVERIFY(gl != nullptr);
    QTRY_COMPARE(gl->size(), view.size());
    auto* overlay = view.findChild<QWidget*>("scene_overlay");
    QVERIFY(overlay != nullptr);
    QCOMPARE(overlay->parentWidget(), gl);
    QTRY_COMPARE(overlay->geometry(), gl->rect());
  }

  void theGlPictureShowsTheArmAndFollowsTheAngle() {
    SceneView view;
    view.resize(600, 450);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setScene(sceneAt(0.0));
    const QImage down = view.grab().toImage();
    view.setScene(sceneAt(150.0));
    const QImage up = view.grab().toImage();
    const auto [n_down, y_down] = skin(down);
    const auto [n_up, y_up] = skin(up);
    QVERIFY2(n_down > 2000, qPrintable(QString::number(n_down)));
    QVERIFY2(n_up > 2000, qPrintable(QString::number(n_up)));
    QCOMPARE_GT(y_down, y_up + 80);  // the raised arm is far higher in the picture
    // The same scene and camera as the software renderer: the arm's pixels agree in number
    // within a fifth (antialiasing and rasterisation rules differ).
    const auto [n_soft, y_soft] = skin(view.renderSoftware(up.size() / up.devicePixelRatio()));
    QCOMPARE_LT(std::abs(n_soft - n_up), n_up / 5);
    QCOMPARE_LT(std::abs(y_soft - y_up), 10.0);
  }
};

EXO_QTEST_MAIN(TestArmViewGl)
#include "test_arm_view_gl.moc"
