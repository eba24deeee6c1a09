// The unit and the format of a mesh file, from its extension, and the plausibility of the size it
// gives an arm-borne part (docs/decisions.md D-MESH-1, -3, -7).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "exo/common/check.hpp"
#include "exo/geometry/mesh_load.hpp"

namespace exo::geometry {
namespace {

struct FormatUnit {
  const char* extension;
  LengthUnit unit;
};
// 3MF is refused: Debian's assimp 5.2.5 aborts the program on a damaged one (D-MESH-10).
constexpr std::array<FormatUnit, 5> kFormats{{{".stl", LengthUnit::kMillimetre},
                                              {".obj", LengthUnit::kMillimetre},
                                              {".ply", LengthUnit::kMillimetre},
                                              {".gltf", LengthUnit::kMetre},
                                              {".glb", LengthUnit::kMetre}}};

// Largest extent of a plausible arm-borne part (a screw to a whole arm link), metres.
constexpr double kSmallestPart_m = 2e-3;
constexpr double kLargestPart_m = 1.0;

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string formatLength(double metres) {
  char buf[64];
  if (metres >= 1.0)
    std::snprintf(buf, sizeof buf, "%.4g m", metres);
  else
    std::snprintf(buf, sizeof buf, "%.4g mm", metres * 1e3);
  return buf;
}

}  // namespace

double metresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre:
      return 1e-3;
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kInch:
      return 0.0254;
  }
  return 1.0;
}

std::string_view toString(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre:
      return "mm";
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kInch:
      return "in";
  }
  return "m";
}

std::string_view unitName(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre:
      return "millimetres";
    case LengthUnit::kMetre:
      return "metres";
    case LengthUnit::kInch:
      return "inches";
  }
  return "metres";
}

LengthUnit parseLengthUnit(std::string_view text) {
  for (LengthUnit u : {LengthUnit::kMillimetre, LengthUnit::kMetre, LengthUnit::kInch})
    if (text == toString(u)) return u;
  throw InputError("unit",
                   "length unit '" + std::string(text) + "' is not accepted: expected mm, m or in");
}

std::string supportedMeshExtensions() {
  std::string s;
  for (const auto& f : kFormats) s += (s.empty() ? "" : ", ") + std::string(f.extension);
  return s;
}

LengthUnit defaultUnitFor(const std::string& path) {
  const std::string ext = lowerExtension(path);
  for (const auto& f : kFormats)
    if (ext == f.extension) return f.unit;
  if (ext == ".3mf")
    throw InputError("mesh", "mesh '" + path +
                                 "': 3MF is not read, because Debian's assimp 5.2.5 stops the "
                                 "whole program on a damaged 3MF file; export the part as STL or "
                                 "glTF (.glb) from the CAD or slicer tool instead");
  if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs")
    throw InputError("mesh",
                     "mesh '" + path +
                         "': STEP and IGES are CAD exchange formats, not meshes, and are not read. "
                         "Export the part as STL (binary, in millimetres) or glTF from the CAD "
                         "tool: in SolidWorks, Fusion 360, Onshape or FreeCAD, File > Export "
                         "(Onshape: right-click the part > Export) and choose STL or glTF");
  throw InputError("mesh", "mesh '" + path + "': the extension '" + ext +
                               "' is not a supported mesh format (supported: " +
                               supportedMeshExtensions() + ")");
}

double largestExtent(const Mesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).maxCoeff();
}

std::vector<std::string> findSizeWarnings(const Mesh& mesh, LengthUnit unit) {
  const double extent = largestExtent(mesh);
  if (extent >= kSmallestPart_m && extent <= kLargestPart_m) return {};
  const double raw = extent / metresPer(unit);  // the number in the file
  // The other unit that gives a plausible size closest (in ratio) to a typical part, 10 cm.
  std::string better;
  double best_distance = 0.0;
  for (LengthUnit u : {LengthUnit::kMillimetre, LengthUnit::kInch, LengthUnit::kMetre}) {
    const double e = raw * metresPer(u);
    const double distance = std::abs(std::log(e / 0.1));
    if (u != unit && e >= kSmallestPart_m && e <= kLargestPart_m &&
        (better.empty() || distance < best_distance)) {
      better = std::string(toString(u));
      best_distance = distance;
    }
  }
  std::string w = "mesh '" + mesh.name + "' is " + formatLength(extent) + " across read in " +
                  std::string(unitName(unit)) + ", implausibly " +
                  (extent < kSmallestPart_m ? "small" : "large") +
                  " for an arm-borne part (expected 2 mm to 1 m)";
  if (!better.empty())
    w += "; read in " + std::string(unitName(parseLengthUnit(better))) + " it would be " +
         formatLength(raw * metresPer(parseLengthUnit(better))) + " (unit " + better + ")";
  return {w};
}

}  // namespace exo::geometry
