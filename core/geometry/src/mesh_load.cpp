#include "exo/geometry/mesh_load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "exo/common/check.hpp"

namespace exo::geometry {
namespace {

// Read and check the scene's indices and counts (ValidateDataStructure); then, once each mesh's
// primitive types say what its faces really are (D-MESH-11), triangulate polygons and drop
// points and lines into meshes of their own (SortByPType). Vertices are welded by position
// below, not by assimp (JoinIdenticalVertices keeps vertices apart that differ only in their
// normal, which in an STL file splits every edge).
constexpr unsigned kReadFlags = aiProcess_ValidateDataStructure;
constexpr unsigned kPostFlags = aiProcess_Triangulate | aiProcess_SortByPType;

[[noreturn]] void fail(const std::string& file, const std::string& problem);

// A damaged PLY can leave faces without a vertex, or a mesh marked as holding polygons whose
// faces are all triangles or less; assimp's Triangulate then aborts the process on an
// assertion (D-MESH-11). A face without vertices is refused; the marks are set again from the
// faces; only then is the scene post-processed.
const aiScene* postProcess(Assimp::Importer& importer, const aiScene* read,
                           const std::string& file) {
  if (read == nullptr) return nullptr;
  for (unsigned m = 0; m < read->mNumMeshes; ++m) {
    aiMesh* mesh = read->mMeshes[m];  // the importer's own scene, which post-processing edits
    unsigned types = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const unsigned n = mesh->mFaces[f].mNumIndices;
      if (n == 0 || mesh->mFaces[f].mIndices == nullptr)
        fail(file, "face " + std::to_string(f + 1) + " of mesh " + std::to_string(m + 1) +
                       " has no vertices (a damaged file)");
      types |= n == 1   ? aiPrimitiveType_POINT
               : n == 2 ? aiPrimitiveType_LINE
               : n == 3 ? aiPrimitiveType_TRIANGLE
                        : aiPrimitiveType_POLYGON;
    }
    mesh->mPrimitiveTypes = types;
  }
  return importer.ApplyPostProcessing(kPostFlags);
}

[[noreturn]] void fail(const std::string& file, const std::string& problem) {
  throw InputError("mesh", "mesh '" + file + "': " + problem);
}

// One welded vertex per distinct position (bit pattern, with -0 taken as +0).
struct PositionKey {
  double x, y, z;
  bool operator==(const PositionKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    auto bits = [](double v) {
      std::uint64_t b = 0;
      std::memcpy(&b, &v, sizeof b);
      return b;
    };
    std::uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= bits(k.y) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= bits(k.z) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

struct SceneWalk {
  const aiScene& scene;
  const std::string& file;
  double scale;
  Mesh& out;
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index_of;
  std::size_t depth_limit = 1000;  // a cyclic or absurdly deep node graph is refused

  std::uint32_t weld(const aiVector3D& p) {
    const PositionKey key{scale * p.x + 0.0, scale * p.y + 0.0, scale * p.z + 0.0};
    const auto [it, inserted] =
        index_of.emplace(key, static_cast<std::uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.emplace_back(key.x, key.y, key.z);
    return it->second;
  }

  void node(const aiNode& n, const aiMatrix4x4& parent, std::size_t depth) {
    if (depth > depth_limit) fail(file, "its node tree is deeper than 1000 levels");
    const aiMatrix4x4 world = parent * n.mTransformation;
    for (unsigned k = 0; k < n.mNumMeshes; ++k) {
      if (n.mMeshes[k] >= scene.mNumMeshes) fail(file, "a node refers to a mesh that is not there");
      const aiMesh& m = *scene.mMeshes[n.mMeshes[k]];
      std::vector<std::uint32_t> welded(m.mNumVertices);
      for (unsigned i = 0; i < m.mNumVertices; ++i) {
        const aiVector3D p = world * m.mVertices[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          fail(file, "vertex " + std::to_string(i) + " of mesh '" + m.mName.C_Str() +
                         "' has a coordinate that is not a finite number (NaN or infinite)");
        welded[i] = weld(p);
      }
      for (unsigned f = 0; f < m.mNumFaces; ++f) {
        const aiFace& face = m.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no volume
        std::array<std::uint32_t, 3> t{};
        for (int c = 0; c < 3; ++c) {
          if (face.mIndices[c] >= m.mNumVertices)
            fail(file, "face " + std::to_string(f) + " refers to a vertex that is not there");
          t[static_cast<std::size_t>(c)] = welded[face.mIndices[c]];
        }
        out.triangles.push_back(t);
      }
    }
    for (unsigned c = 0; c < n.mNumChildren; ++c)
      if (n.mChildren[c] != nullptr) node(*n.mChildren[c], world, depth + 1);
  }
};

// Debian's assimp 5.2.5 loops for ever on an ASCII PLY header with a line it does not know (found
// by fuzz_mesh_loader), so a PLY header is checked here first: every line up to end_header must
// start with a PLY keyword. Applied to any data that starts with the PLY magic, whatever the
// extension (assimp picks its reader by content as well). `head` is the data's first bytes. The
// magic is matched in any case, as assimp does: "Ply" reached its reader unchecked and hung it
// (found by fuzz_mesh_loader); the first line itself must then be "ply" or "PLY".
constexpr std::size_t kPlyHeaderLimit = 1'000'000;
bool startsWithPlyMagic(std::string_view head) {
  if (head.size() < 3) return false;
  for (std::size_t i = 0; i < 3; ++i)
    if (std::tolower(static_cast<unsigned char>(head[i])) != "ply"[i]) return false;
  return true;
}
// Every element row takes at least one byte, whatever the format: a header whose elements add
// up to more rows than the bytes after it is refused before assimp reserves room for them (a
// 320-byte PLY claiming 10^9 vertices took 11.8 GB; issue 23, D-MESH-12).
void checkPlyHeader(std::string_view head, std::uint64_t total_size, const std::string& file) {
  if (!startsWithPlyMagic(head)) return;
  std::size_t line_no = 0;
  std::uint64_t rows = 0;
  for (std::size_t pos = 0; pos < head.size();) {
    std::size_t end = head.find('\n', pos);
    if (end == std::string_view::npos) break;
    std::string_view line = head.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    const std::string_view word = line.substr(0, line.find_first_of(" \t"));
    if (word == "end_header") {
      const std::uint64_t after = total_size > pos ? total_size - pos : 0;
      if (rows > after)
        fail(file, "it is not a valid PLY file: its header declares " + std::to_string(rows) +
                       " element rows, more than the " + std::to_string(after) +
                       " bytes after it can hold");
      return;
    }
    if (word == "element") {  // "element NAME COUNT": a count that is no number is assimp's
      const std::size_t last = line.find_last_of(" \t");
      std::uint64_t count = 0;
      bool digits = last != std::string_view::npos && last + 1 < line.size();
      for (std::size_t i = last + 1; digits && i < line.size(); ++i) {
        const char c = line[i];
        digits = c >= '0' && c <= '9';
        count = std::min<std::uint64_t>(count * 10 + static_cast<std::uint64_t>(c - '0'),
                                        std::uint64_t{1} << 62);  // saturates: refused below
      }
      if (digits) rows = std::min<std::uint64_t>(rows + count, std::uint64_t{1} << 62);
    }
    if (line_no == 1 ? (word != "ply" && word != "PLY")
                     : (word != "format" && word != "comment" && word != "obj_info" &&
                        word != "element" && word != "property" && !word.empty()))
      fail(file, "it is not a valid PLY file: header line " + std::to_string(line_no) +
                     " does not start with a PLY keyword (format, comment, element, property)");
  }
  fail(file, "it is not a valid PLY file: no end_header line in its first 1 MB");
}

Mesh fromScene(const aiScene* scene, const Assimp::Importer& importer, const std::string& file,
               const std::string& name, LengthUnit unit) {
  if (scene == nullptr)
    fail(file, std::string("assimp cannot read it: ") + importer.GetErrorString());
  if (scene->mRootNode == nullptr || scene->mNumMeshes == 0)
    fail(file, "the scene is empty (no meshes)");
  Mesh mesh;
  mesh.name = name;
  SceneWalk walk{*scene, file, metresPer(unit), mesh, {}};
  walk.node(*scene->mRootNode, aiMatrix4x4(), 0);
  if (mesh.triangles.empty())
    fail(file, "the scene holds no triangles (only points or lines, or meshes no node places)");
  return mesh;
}

}  // namespace

Mesh loadMesh(const std::string& path, LengthUnit unit) {
  (void)defaultUnitFor(path);  // refuses STEP, IGES and unsupported extensions with the reason
  std::error_code ec;
  const std::filesystem::path p(path);
  if (!std::filesystem::exists(p, ec)) fail(path, "the file does not exist");
  if (!std::filesystem::is_regular_file(p, ec)) fail(path, "it is not a regular file");
  const auto size = std::filesystem::file_size(p, ec);
  if (ec) fail(path, "its size cannot be read: " + ec.message());
  if (size > kMaxMeshFileBytes)
    fail(path, "the file is " + std::to_string(size / 1'000'000) +
                   " MB, over the limit of 200 MB (simplify or split the part in the CAD tool)");
  if (size == 0) fail(path, "the file is empty");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "the file cannot be opened");
  std::string head(std::min<std::size_t>(size, kPlyHeaderLimit), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  checkPlyHeader(head, size, path);
  Assimp::Importer importer;
  try {
    const aiScene* scene = postProcess(importer, importer.ReadFile(path, kReadFlags), path);
    return fromScene(scene, importer, path, p.stem().string(), unit);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // assimp's own exceptions, std::bad_alloc
    fail(path, std::string("assimp failed reading it: ") + e.what());
  }
}

Mesh loadMeshFromMemory(std::string_view bytes, std::string_view hint_extension, LengthUnit unit) {
  std::string hint(hint_extension);
  if (!hint.empty() && hint.front() == '.') hint.erase(0, 1);
  const std::string file = "<memory>." + hint;
  (void)defaultUnitFor(file);
  if (bytes.size() > kMaxMeshFileBytes)
    fail(file, "the data is " + std::to_string(bytes.size() / 1'000'000) +
                   " MB, over the limit of 200 MB");
  if (bytes.empty()) fail(file, "the data is empty");
  checkPlyHeader(bytes.substr(0, kPlyHeaderLimit), bytes.size(), file);
  Assimp::Importer importer;
  try {
    const aiScene* scene = postProcess(
        importer, importer.ReadFileFromMemory(bytes.data(), bytes.size(), kReadFlags, hint.c_str()),
        file);
    return fromScene(scene, importer, file, "memory", unit);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    fail(file, std::string("assimp failed reading it: ") + e.what());
  }
}

}  // namespace exo::geometry
