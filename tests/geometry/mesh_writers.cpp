#include "mesh_writers.hpp"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace exo::geometry::test {

const std::vector<FileFormat>& allFormats() {
  static const std::vector<FileFormat> f{
      {"stl", ".stl", LengthUnit::kMillimetre},  {"stlb", ".stl", LengthUnit::kMillimetre},
      {"obj", ".obj", LengthUnit::kMillimetre},  {"ply", ".ply", LengthUnit::kMillimetre},
      {"plyb", ".ply", LengthUnit::kMillimetre}, {"gltf2", ".gltf", LengthUnit::kMetre},
      {"glb2", ".glb", LengthUnit::kMetre}};
  return f;
}

void writeMesh(const Mesh& mesh, const std::string& path, const FileFormat& format) {
  const double scale = 1.0 / metresPer(format.unit);
  aiScene scene;
  scene.mRootNode = new aiNode("root");
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial };
  scene.mNumMeshes = 1;
  auto* m = new aiMesh;
  scene.mMeshes = new aiMesh* [1] { m };
  m->mName = mesh.name;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned i = 0; i < m->mNumVertices; ++i) {
    const auto& v = mesh.vertices[i];
    m->mVertices[i] =
        aiVector3D(static_cast<ai_real>(v.x() * scale), static_cast<ai_real>(v.y() * scale),
                   static_cast<ai_real>(v.z() * scale));
  }
  m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices =
        new unsigned[3]{mesh.triangles[f][0], mesh.triangles[f][1], mesh.triangles[f][2]};
  }
  auto* child = new aiNode(mesh.name.empty() ? "part" : mesh.name);
  child->mNumMeshes = 1;
  child->mMeshes = new unsigned[1]{0};
  scene.mRootNode->addChildren(1, &child);
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, format.exporter_id, path) != AI_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": " + exporter.GetErrorString());
}

void writeBinaryStl(const Mesh& mesh, const std::string& path, double scale) {
  std::ofstream f(path, std::ios::binary);
  const char header[80] = "binary stl written by the tests";
  f.write(header, 80);
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : mesh.triangles) {
    float rec[12] = {};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        rec[3 + 3 * c + k] =
            static_cast<float>(mesh.vertices[t[static_cast<std::size_t>(c)]][k] * scale);
    f.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace exo::geometry::test
