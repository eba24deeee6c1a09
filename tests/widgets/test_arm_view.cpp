// The 3D view (issue 12): its camera maths, the pose of the arm and the device, and the software
// renderer that stands in for OpenGL under the offscreen platform, asserted on its pixels.
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "exo/common/units.hpp"
#include "exo/rom/kinematics.hpp"
#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/arm_view_panel.hpp"
#include "exo/widgets/orbit_camera.hpp"
#include "exo/widgets/plot_export.hpp"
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

SceneInputs inputs(double s_deg, double h_deg = 0.0, const std::string& mechanism = "pulley") {
  SceneInputs in;
  in.pose = {degToRad(h_deg), degToRad(s_deg)};
  in.mechanism = mechanism;
  return in;
}

bool isColour(QRgb p, const Rgb& c, int tol) {
  // Flat shading scales the colour by 0.35-1: compare the hue by the ratios to the brightest.
  const int r = qRed(p), g = qGreen(p), b = qBlue(p);
  const double k = std::max({r, g, b}) / double(std::max({c[0], c[1], c[2]}));
  if (k < 0.3) return false;
  return std::abs(r - c[0] * k) < tol && std::abs(g - c[1] * k) < tol &&
         std::abs(b - c[2] * k) < tol;
}

/// Centroid and count of the pixels of colour `c`.
struct Blob {
  int count = 0;
  QPointF centre;
};
Blob find(const QImage& img, const Rgb& c, int tol = 12) {
  Blob b;
  double sx = 0, sy = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (isColour(img.pixel(x, y), c, tol)) {
        ++b.count;
        sx += x;
        sy += y;
      }
  if (b.count) b.centre = QPointF(sx / b.count, sy / b.count);
  return b;
}

/// A wearer pose that collides by core/rom's rule (scanned, so the test follows the model).
rom::ShoulderAngles collidingPose(const SceneInputs& in) {
  for (double s = 170.0; s >= 0.0; s -= 5.0)
    for (double h = -90.0; h <= 90.0; h += 5.0) {
      const rom::ShoulderAngles p{degToRad(h), degToRad(s)};
      if (rom::checkWearerPose(in.design, in.limits, p).cell != rom::RomCell::Free) return p;
    }
  return {};
}

}  // namespace

class TestArmView : public QObject {
  Q_OBJECT
 private slots:
  void cameraOrbitKeepsTheDistanceAndClampsThePitch() {
    OrbitCamera c = OrbitCamera::home();
    const Eigen::Vector3d eye0 = c.eye();
    c.orbit(0.5, 0.0);
    QVERIFY((c.eye() - eye0).norm() > 0.1);
    QCOMPARE_LT(std::abs((c.eye() - c.target_m).norm() - c.distance_m), 1e-12);
    c.orbit(0.0, 10.0);  // far over the top: held at the limit, the view never flips
    QCOMPARE(c.pitch_rad, OrbitCamera::kMaxPitch_rad);
    QVERIFY(c.screenUp().dot(OrbitCamera::worldUp()) > 0.0);
    // The target stays at the centre of the picture whatever the orbit.
    const auto p = c.project(c.target_m, 800, 600);
    QVERIFY(p);
    QCOMPARE_LT(std::abs(p->x() - 400.0), 1e-9);
    QCOMPARE_LT(std::abs(p->y() - 300.0), 1e-9);
  }

  void cameraZoomPanAndReset() {
    OrbitCamera c = OrbitCamera::home();
    const double d0 = c.distance_m;
    c.zoom(1.0);
    QCOMPARE_LT(std::abs(c.distance_m - 0.85 * d0), 1e-12);
    c.zoom(100.0);
    QCOMPARE(c.distance_m, OrbitCamera::kMinDistance_m);
    c.zoom(-100.0);
    QCOMPARE(c.distance_m, OrbitCamera::kMaxDistance_m);
    // A pan by 100 px moves the point under the mouse by 100 px on the screen.
    c = OrbitCamera::home();
    const Eigen::Vector3d t0 = c.target_m;
    c.pan(100.0, 0.0, 600);
    const auto p = c.project(t0, 800, 600);
    QVERIFY(p);
    QCOMPARE_LT(std::abs(p->x() - 500.0), 1e-6);
    QCOMPARE_LT(std::abs(p->y() - 300.0), 1e-6);
    // Reset: the view's Home key, double-click and button give the home camera back.
    SceneView view;
    view.resize(400, 300);
    OrbitCamera moved = view.camera();
    moved.orbit(1.0, 0.3);
    moved.zoom(3.0);
    view.setCamera(moved);
    QTest::keyClick(&view, Qt::Key_Home);
    QCOMPARE((view.camera().eye() - OrbitCamera::home().eye()).norm(), 0.0);
    view.setCamera(moved);
    QTest::mouseDClick(&view, Qt::LeftButton, {}, QPoint(200, 150));
    QCOMPARE((view.camera().eye() - OrbitCamera::home().eye()).norm(), 0.0);
  }

  void dragOrbitsAndWheelZooms() {
    SceneView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const double yaw0 = view.camera().yaw_rad;
    QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(100, 100));
    QMouseEvent move(QEvent::MouseMove, QPointF(160, 100), view.mapToGlobal(QPointF(160, 100)),
                     Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(&view, &move);
    QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(160, 100));
    QCOMPARE_LT(std::abs(view.camera().yaw_rad - (yaw0 - 0.6)), 1e-12);
    const double d0 = view.camera().distance_m;
    QWheelEvent wheel(QPointF(200, 150), view.mapToGlobal(QPointF(200, 150)), {}, QPoint(0, 120),
                      Qt::NoButton, {}, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QCOMPARE_LT(view.camera().distance_m, d0);
  }

  void theArmPointsWhereTheRomModelPutsIt() {
    for (const auto& [h, s] : {std::pair{0.0, 0.0}, {0.0, 90.0}, {30.0, 120.0}, {-40.0, 60.0}}) {
      const rom::ShoulderAngles pose{degToRad(h), degToRad(s)};
      const Eigen::Vector3d want = rom::calcWearerSleeve(1.0, pose).normalized();
      const Eigen::Vector3d got = calcUpperArmRotation(pose) * Eigen::Vector3d::UnitZ();
      QCOMPARE_LT((got - want).norm(), 1e-12);
    }
    // The elbow is at the wearer's own upper-arm length, forward and level at 90 deg.
    SceneInputs in = inputs(90.0);
    in.segment_length_m = {0.30, 0.25, 0.18};
    const ArmScene scene = buildArmScene(meshes(), in);
    QCOMPARE_LT((scene.elbow_m - Eigen::Vector3d(0, 0.30, 0)).norm(), 1e-12);
    QCOMPARE_LT((scene.wrist_m - Eigen::Vector3d(0, 0.55, 0)).norm(), 1e-12);
    // Elbow flexion turns the forearm up from the horizontal arm.
    in.elbow_flexion_rad = degToRad(90.0);
    const ArmScene bent = buildArmScene(meshes(), in);
    QCOMPARE_LT((bent.wrist_m - Eigen::Vector3d(0, 0.30, -0.25)).norm(), 1e-12);
    // Both shoulder centres and both sleeve points are marked; CSE is d_b behind the CSU.
    QCOMPARE(scene.markers.size(), std::size_t(4));
    QCOMPARE_LT((scene.markers[2].p_m - rom::getCse(in.design)).norm(), 1e-15);
  }

  void theDevicesPartsFollowTheMechanism() {
    auto keys = [](const ArmScene& s) {
      QStringList k;
      for (const auto& o : s.objects)
        if (o.device) k << QString::fromStdString(o.key);
      return k;
    };
    QCOMPARE(keys(buildArmScene(meshes(), inputs(90, 0, "spring_cam"))),
             QStringList({"spring_cam/cuff", "spring_cam/arm_link", "spring_cam/shoulder_hinge",
                          "spring_cam/cam"}));
    QVERIFY(keys(buildArmScene(meshes(), inputs(90, 0, "motorised")))
                .contains("motorised/drive_housing"));
    QVERIFY(keys(buildArmScene(meshes(), inputs(90, 0, ""))).isEmpty());
    // The cuff rides on the arm at D_user: its centre moves with the design's sleeve distance.
    SceneInputs in = inputs(0.0);
    in.design.duser_m = 0.20;
    const ArmScene s = buildArmScene(meshes(), in);
    for (const auto& o : s.objects)
      if (o.key == "pulley/cuff") {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const auto& v : o.vertices) c += v;
        c /= double(o.vertices.size());
        QCOMPARE_LT(std::abs(c.z() - 0.20), 1e-3);
      }
  }

  void theCollisionIsTheRomModelsRule() {
    const SceneInputs free_in = inputs(90.0);
    const ArmScene free_scene = buildArmScene(meshes(), free_in);
    QVERIFY(!free_scene.collides);
    QVERIFY(describeCollision(free_scene).isEmpty());
    SceneInputs bad = free_in;
    bad.pose = collidingPose(bad);
    const ArmScene hit = buildArmScene(meshes(), bad);
    QVERIFY(hit.collides);
    QVERIFY(hit.check.cell == rom::checkWearerPose(bad.design, bad.limits, bad.pose).cell);
    QVERIFY(!describeCollision(hit).isEmpty());
    for (const auto& o : hit.objects)
      if (o.device) QCOMPARE(o.colour, kCollideColour);
  }

  void offscreenGetsTheSoftwareRendererNotACrash() {
    QString why;
    QVERIFY(!SceneView::openGlAvailable(&why));
    QVERIFY(why.contains("offscreen"));
    ArmViewPanel panel;
    panel.resize(700, 600);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(!panel.view()->usesOpenGl());
    QVERIFY(panel.note()->text().contains("offscreen"));
    QVERIFY(!panel.grab().isNull());
    // Its picture and its points leave the studio like every view's.
    auto* e = PlotExporter::find(&panel);
    QVERIFY(e);
    QTemporaryDir dir;
    QCOMPARE(e->exportPlotTo(dir.filePath("v.png"), QSize(800, 600)), QString());
    QCOMPARE(QImage(dir.filePath("v.png")).size(), QSize(800, 600));
    QCOMPARE(e->exportDataTo(dir.filePath("v.csv")), QString());
    QFile csv(dir.filePath("v.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QVERIFY(csv.readLine().startsWith("theta_h_deg,theta_s_deg,collides,csu_x_m"));
  }

  void theArmsPixelsMoveWithTheAngle() {
    SceneView view;
    view.setScene(buildArmScene(meshes(), inputs(0.0)));
    const QImage down = view.renderSoftware(QSize(600, 450));
    view.setScene(buildArmScene(meshes(), inputs(150.0)));
    const QImage up = view.renderSoftware(QSize(600, 450));
    const Blob a = find(down, kSkinColour), b = find(up, kSkinColour);
    QVERIFY(a.count > 2000);
    QVERIFY(b.count > 2000);
    // Hanging, the arm is below the shoulder; raised to 150 deg, well above it (y grows down).
    const auto shoulder = view.camera().project(Eigen::Vector3d::Zero(), 600, 450);
    QVERIFY(shoulder);
    QCOMPARE_GT(a.centre.y(), shoulder->y() + 40);
    QCOMPARE_LT(b.centre.y(), shoulder->y() - 40);
    // The device's blue is there, and no collision red.
    QVERIFY(find(up, kDeviceColour).count > 100);
    QCOMPARE(find(up, kCollideColour, 8).count, 0);
  }

  void aCollidingPoseIsHighlighted() {
    ArmViewPanel panel;
    panel.setMeshes(meshes());
    SceneInputs in = inputs(90.0);
    panel.setInputs(in, "HIT-POSE");
    panel.setPose(collidingPose(in), "a test");
    QVERIFY(panel.view()->scene().collides);
    QVERIFY(panel.caption()->text().contains("Collides"));
    const QImage img = panel.view()->renderSoftware(QSize(600, 450));
    QVERIFY(find(img, kCollideColour, 8).count > 100);          // the parts and the banner
    const int blue_colliding = find(img, kDeviceColour).count;  // only the labels' blue edges
    // Back to a free pose from the sliders: the red goes, the parts are blue again.
    panel.sagittalSlider()->setValue(900);
    panel.horizontalSlider()->setValue(0);
    QVERIFY(!panel.view()->scene().collides);
    QVERIFY(panel.caption()->text().contains("the sliders"));
    const QImage free_img = panel.view()->renderSoftware(QSize(600, 450));
    QCOMPARE(find(free_img, kCollideColour, 8).count, 0);
    QCOMPARE_GT(find(free_img, kDeviceColour).count, 5 * blue_colliding);
  }
};

EXO_QTEST_MAIN(TestArmView)
#include "test_arm_view.moc"
