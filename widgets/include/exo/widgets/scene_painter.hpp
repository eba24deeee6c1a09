#pragma once
// Drawing the 3D view's scene with QPainter: the software renderer used where OpenGL is not
// available (the offscreen platform, a failed context), flat-shaded triangles sorted by depth
// and drawn far to near with back faces culled; and the overlay both renderers draw on top (the
// shoulder centres and sleeve points with their labels, a collision's message). The light and
// the shading are the OpenGL renderer's too, so both pictures agree.

#include <Eigen/Core>
#include <QColor>
#include <QSize>
#include <QString>

#include "exo/widgets/arm_scene.hpp"
#include "exo/widgets/orbit_camera.hpp"

class QPainter;

namespace exo::widgets {

/// The view's background.
inline const QColor kSceneBackground(238, 241, 245);

/// A light over the viewer's right shoulder, in frame 0 (unit).
Eigen::Vector3d calcLightDirection(const OrbitCamera& camera);

/// Brightness of a face with unit `normal` (0.35 ambient + 0.65 diffuse).
double calcShade(const Eigen::Vector3d& normal, const Eigen::Vector3d& light);

/// Paints the scene's triangles into a `size` viewport (background included).
void paintSceneSoftware(QPainter& painter, const ArmScene& scene, const OrbitCamera& camera,
                        QSize size);

/// Paints the markers, their labels and, when the pose collides, the reason.
void paintSceneOverlay(QPainter& painter, const ArmScene& scene, const OrbitCamera& camera,
                       QSize size);

/// Why the pose collides, in words ("the exoskeleton's sagittal joint is past its stop"), or
/// empty when it does not.
QString describeCollision(const ArmScene& scene);

}  // namespace exo::widgets
