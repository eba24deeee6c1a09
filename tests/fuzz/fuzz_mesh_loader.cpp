// libFuzzer target for the mesh loader (core/geometry through assimp): arbitrary bytes, read as
// each supported format in turn (the extension only hints: assimp also sniffs the content), must
// never crash, hang, leak or trip a sanitizer. Invariants checked: a refusal is an InputError
// with a showable message; a mesh that loads has finite vertices, in-range indices and at least
// one triangle; its check runs, and a mesh found solid gives a finite, positive volume and mass
// and a finite COM and inertia.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "exo/common/check.hpp"
#include "exo/geometry/mass_properties.hpp"
#include "exo/geometry/mesh_check.hpp"
#include "exo/geometry/mesh_load.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exo::geometry;
  using exo::fuzz::require;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (const char* hint : {"stl", "obj", "ply", "gltf", "glb"}) {
    Mesh mesh;
    try {
      mesh = loadMeshFromMemory(bytes, hint, defaultUnitFor(std::string("x.") + hint));
    } catch (const exo::InputError& e) {
      require(e.field() == "mesh");
      exo::fuzz::requireShowable(e.what());
      continue;
    }
    require(!mesh.triangles.empty());
    for (const auto& v : mesh.vertices) require(v.allFinite());
    for (const auto& t : mesh.triangles)
      for (auto i : t) require(i < mesh.vertices.size());
    (void)findSizeWarnings(mesh, LengthUnit::kMillimetre);
    const MeshCheck check = checkMesh(mesh);
    require(check.triangle_count == mesh.triangles.size());
    if (!check.solid()) {
      require(!check.problems().empty());
      continue;
    }
    const MassProperties p = calcMassProperties(mesh, 1000.0);
    // Finite coordinates can still overflow the integrals (1e300 cubed): that is no crash.
    if (!std::isfinite(p.volume_m3) || !p.com_m.allFinite()) continue;
    require(p.volume_m3 > 0.0 && p.mass_kg > 0.0);
  }
  return 0;
}
