#include "exo/anthropometry/device_part.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

namespace exo {

std::string toString(ArmSegment segment) {
  return segment == ArmSegment::kForearm ? "forearm" : "upper_arm";
}

ArmSegment parseArmSegment(std::string_view text) {
  if (text == "upper_arm") return ArmSegment::kUpperArm;
  if (text == "forearm") return ArmSegment::kForearm;
  throw InputError("segment", "segment '" + std::string(text) +
                                  "' is not accepted: expected upper_arm or forearm");
}

const std::vector<ParamMeta>& devicePartParams() {
  static const std::vector<ParamMeta> params{
      {"device_rotation_rad", "Part rotation", "R_d", units::degree(), 0.0, degToRad(-180.0),
       degToRad(180.0), degToRad(5.0), 0,
       "Rotation of a mesh part from its file's axes to the segment's (x along the segment)"},
      {"device_normal_m", "Part COM off the segment axis", "n_d", units::metre(), 0.0, -0.2, 0.2,
       0.005, 3, "Centre of mass of a part off the segment's axis, in the sagittal plane"},
  };
  return params;
}

namespace {
using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// R = Rz(c) Ry(b) Rx(a): turned about x first, then y, then z (fixed axes).
Mat3 rotationOf(const std::array<double, 3>& r) {
  const double ca = std::cos(r[0]), sa = std::sin(r[0]);
  const double cb = std::cos(r[1]), sb = std::sin(r[1]);
  const double cc = std::cos(r[2]), sc = std::sin(r[2]);
  const Mat3 rx{{{1, 0, 0}, {0, ca, -sa}, {0, sa, ca}}};
  const Mat3 ry{{{cb, 0, sb}, {0, 1, 0}, {-sb, 0, cb}}};
  const Mat3 rz{{{cc, -sc, 0}, {sc, cc, 0}, {0, 0, 1}}};
  return multiply(rz, multiply(ry, rx));
}
}  // namespace

PartLoad resolvePart(const DevicePart& part) {
  PartLoad out{part.segment, part.mass_kg, part.distance_m, 0.0, 0.0};
  if (!part.mesh || !(part.mesh->volume_m3 > 0.0)) return out;
  const PartMesh& m = *part.mesh;
  const Mat3 r = rotationOf(m.rotation_rad);
  // COM in segment axes: R c + (offset, 0, 0); only x and y matter in the sagittal plane.
  const auto& c = m.com_m;
  out.along_m += r[0][0] * c[0] + r[0][1] * c[1] + r[0][2] * c[2];
  out.normal_m = r[1][0] * c[0] + r[1][1] * c[1] + r[1][2] * c[2];
  // I_seg = rho R I R^T with rho = mass / volume; the zz entry is row z of R against I.
  const auto& i = m.inertia_m5;
  const Mat3 inertia{{{i[0], i[3], i[5]}, {i[3], i[1], i[4]}, {i[5], i[4], i[2]}}};
  const auto& rz = r[2];
  double izz = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) izz += rz[a] * inertia[a][b] * rz[b];
  out.inertia_kgm2 = part.mass_kg / m.volume_m3 * izz;
  return out;
}

}  // namespace exo
