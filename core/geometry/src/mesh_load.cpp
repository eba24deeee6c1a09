#include "exo/geometry/mesh_load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>

#include "exo/common/check.hpp"

namespace exo::geometry {
namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
                Mesh& out) {
  const aiMatrix4x4 world = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[k]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const aiVector3D p = world * m.mVertices[i];
      out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no volume
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    appendNode(scene, *node.mChildren[c], world, scale, out);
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

Mesh loadMesh(const std::string& path, LengthUnit unit) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError("mesh", "cannot read mesh '" + path + "': " + importer.GetErrorString());
  Mesh mesh;
  mesh.name = std::filesystem::path(path).stem().string();
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), metresPer(unit), mesh);
  if (mesh.triangles.empty()) throw InputError("mesh", "mesh '" + path + "' holds no triangles");
  return mesh;
}

}  // namespace exo::geometry
