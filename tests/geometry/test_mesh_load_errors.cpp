// Bad mesh files give an InputError (field "mesh") naming the file and the problem, never a
// crash: missing, a directory, over the size limit (refused before reading), empty, unreadable,
// an empty scene, NaN and infinite vertices, STEP/IGES, an unsupported extension; the same
// through the in-memory entry point.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "exo/common/check.hpp"
#include "exo/geometry/mesh_load.hpp"
#include "exo/testing/scratch_dir.hpp"
#include "mesh_writers.hpp"
#include "shapes.hpp"

namespace exo::geometry::test {
namespace {

// The message of loadMesh's error; fails the test when there is none.
std::string errorOf(const std::string& path) {
  try {
    loadMesh(path, LengthUnit::kMillimetre);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "mesh") << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << path << " was read";
  return "";
}

std::string write(const std::string& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

TEST(MeshLoadErrors, AMissingFile) {
  const std::string dir = exo::testing::scratchDir("missing");
  EXPECT_NE(errorOf(dir + "/nothing.stl").find("the file does not exist"), std::string::npos);
}

TEST(MeshLoadErrors, ADirectory) {
  const std::string dir = exo::testing::scratchDir("dir");
  std::filesystem::create_directory(dir + "/part.stl");
  EXPECT_NE(errorOf(dir + "/part.stl").find("not a regular file"), std::string::npos);
}

TEST(MeshLoadErrors, AFileOverTheSizeLimitIsRefusedBeforeReading) {
  const std::string dir = exo::testing::scratchDir("big");
  const std::string path = dir + "/huge.stl";
  write(path, "solid x\n");
  std::filesystem::resize_file(path, kMaxMeshFileBytes + 1);  // sparse: nothing to read
  const std::string e = errorOf(path);
  EXPECT_NE(e.find("over the limit of 200 MB"), std::string::npos) << e;
  std::filesystem::remove(path);
  // At the limit it is read (and refused for what it holds, not for its size).
  write(path, "solid x\n");
  std::filesystem::resize_file(path, 1000);
  EXPECT_EQ(errorOf(path).find("over the limit"), std::string::npos);
}

TEST(MeshLoadErrors, AnEmptyFile) {
  const std::string dir = exo::testing::scratchDir("empty");
  EXPECT_NE(errorOf(write(dir + "/empty.obj", "")).find("the file is empty"), std::string::npos);
}

TEST(MeshLoadErrors, FilesAssimpCannotRead) {
  const std::string dir = exo::testing::scratchDir("garbage");
  for (const char* name : {"/junk.stl", "/junk.ply", "/junk.glb", "/junk.gltf"}) {
    const std::string e = errorOf(write(dir + name, "this is not a mesh at all \x01\x02\x03"));
    EXPECT_NE(e.find("assimp cannot read it"), std::string::npos) << e;
  }
  // A binary STL that claims more triangles than it holds.
  std::string stl(84, '\0');
  stl[80] = '\x10';
  stl[81] = '\x27';
  EXPECT_NE(errorOf(write(dir + "/short.stl", stl)).find("assimp cannot read it"),
            std::string::npos);
}

// tools/fuzz.sh found it (2026-12-23): a PLY whose face lines are garbage left assimp's
// Triangulate asserting (numOut != mNumFaces) and the process aborted. Read or refused now, in
// every format the fuzzer offers it as (D-MESH-11).
TEST(MeshLoadErrors, ADamagedPlyDoesNotAbortThePostProcessing) {
  const std::string ply =
      "ply\nformat ascii 1\xac"
      "0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n10 0 0\n0 10 0\n0 0 10\n3at x\nproperty float y\nprop 2 3\n";
  for (const char* hint : {"ply", "stl", "obj"}) {
    try {
      (void)exo::geometry::loadMeshFromMemory(ply, hint, exo::geometry::LengthUnit::kMillimetre);
    } catch (const exo::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mesh '<memory>."), std::string::npos) << e.what();
    }
  }
}

TEST(MeshLoadErrors, AnEmptyScene) {
  const std::string dir = exo::testing::scratchDir("scene");
  const std::string e = errorOf(write(dir + "/points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  EXPECT_TRUE(e.find("empty") != std::string::npos || e.find("no triangles") != std::string::npos ||
              e.find("assimp cannot read it") != std::string::npos)
      << e;
  const std::string lines = errorOf(write(dir + "/lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
  EXPECT_TRUE(lines.find("no triangles") != std::string::npos ||
              lines.find("assimp cannot read it") != std::string::npos)
      << lines;
}

TEST(MeshLoadErrors, NanAndInfiniteVertices) {
  const std::string dir = exo::testing::scratchDir("nan");
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Mesh m = makeBox(10, 10, 10);
    m.vertices[5].y() = bad;
    const std::string path = dir + (std::isnan(bad) ? "/nan.stl" : "/inf.stl");
    writeBinaryStl(m, path, 1.0);
    const std::string e = errorOf(path);
    EXPECT_NE(e.find("not a finite number (NaN or infinite)"), std::string::npos) << e;
  }
  const std::string e = errorOf(write(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(e.find("not a finite number") != std::string::npos ||
              e.find("assimp cannot read it") != std::string::npos)
      << e;
}

// Found by fuzz_mesh_loader: assimp 5.2.5 loops for ever on a PLY header line it does not know.
TEST(MeshLoadErrors, APlyHeaderWithAStrayLineIsRefusedBeforeAssimpSeesIt) {
  const std::string dir = exo::testing::scratchDir("ply");
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "0 0 0\n10 0 0\n0 10 0\n3 0 1 2\n";
  const std::string stray = header +
                            "\x9b\x91\x9b\xa0"
                            "er\nend_header\n" +
                            body;
  const std::string e = errorOf(write(dir + "/stray.ply", stray));
  EXPECT_NE(e.find("header line 9 does not start with a PLY keyword"), std::string::npos) << e;
  // Whatever the extension: assimp would pick its PLY reader by the content.
  EXPECT_THROW(loadMeshFromMemory(stray, "obj", LengthUnit::kMillimetre), InputError);
  EXPECT_NE(errorOf(write(dir + "/open.ply", header)).find("no end_header"), std::string::npos);
  // The same header with its end line and a comment is read.
  const Mesh m = loadMesh(write(dir + "/ok.ply", header + "comment fine\r\nend_header\n" + body),
                          LengthUnit::kMillimetre);
  EXPECT_EQ(m.triangles.size(), 1u);
}

// Found by fuzz_mesh_loader (this stop's CI rehearsal): the magic in another case ("Ply") went
// past the header check, and assimp, which matches it in any case, hung on the header.
TEST(MeshLoadErrors, APlyMagicInAnyCaseIsCheckedToo) {
  const std::string hung =
      "Ply\nformat ascii 1\xac"
      "0\nelement vertexL 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
      "end_headsly0 0 0\n10 0 0\n0 10 0\n0 0 _indices\nend_hrty float y\nprop 2 3\n";
  for (const char* hint : {"ply", "stl", "obj", "gltf", "glb"})
    EXPECT_THROW(loadMeshFromMemory(hung, hint, LengthUnit::kMillimetre), InputError) << hint;
  try {
    (void)loadMeshFromMemory(hung, "ply", LengthUnit::kMillimetre);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("header line 1"), std::string::npos) << e.what();
  }
}

// Issue 23: a 320-byte PLY claiming 10^9 vertices made assimp reserve 11.8 GB. A header whose
// elements add up to more rows than the bytes after it is refused first.
TEST(MeshLoadErrors, APlyClaimingMoreRowsThanItsBytesIsRefusedFirst) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const std::string data = header + std::string(200, '\0');
  try {
    (void)loadMeshFromMemory(data, "ply", LengthUnit::kMillimetre);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1000000001 element rows, more than the 200 bytes"),
              std::string::npos)
        << e.what();
  }
  // The shipped seeds still load (rows within their bytes).
  const std::string ok =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n10 0 0\n0 10 0\n3 0 1 2\n";
  EXPECT_EQ(loadMeshFromMemory(ok, "ply", LengthUnit::kMillimetre).triangles.size(), 1u);
}

TEST(MeshLoadErrors, StepAndIgesSayHowToExportAMesh) {
  for (const char* ext : {".step", ".STP", ".iges", ".igs"}) {
    const std::string path = std::string("/some/where/cuff") + ext;
    try {
      loadMesh(path, LengthUnit::kMillimetre);
      ADD_FAILURE() << ext;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find("Export the part as STL"), std::string::npos) << m;
      EXPECT_NE(m.find("glTF"), std::string::npos) << m;
    }
  }
}

TEST(MeshLoadErrors, AnUnsupportedExtensionListsTheSupportedOnes) {
  const std::string dir = exo::testing::scratchDir("ext");
  const std::string e = errorOf(write(dir + "/part.fbx", "x"));
  EXPECT_NE(e.find("'.fbx' is not a supported mesh format (supported: .stl, .obj, .ply, "
                   ".gltf, .glb)"),
            std::string::npos)
      << e;
  EXPECT_NE(errorOf(write(dir + "/noext", "x")).find("is not a supported"), std::string::npos);
  EXPECT_NE(errorOf(write(dir + "/part.3mf", "PK")).find("3MF is not read"), std::string::npos);
}

TEST(MeshLoadFromMemory, ReadsWhatAFileHoldsAndRefusesTheSameBadInput) {
  const std::string dir = exo::testing::scratchDir("memory");
  const Mesh box = makeBox(0.01, 0.02, 0.03);
  for (const FileFormat& f : allFormats()) {
    if (f.extension == ".gltf") continue;  // its buffer is a separate file
    const std::string path = dir + "/box" + f.extension;
    writeMesh(box, path, f);
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Mesh m = loadMeshFromMemory(bytes, f.extension, f.unit);
    EXPECT_EQ(m.triangles.size(), 12u) << f.exporter_id;
    EXPECT_EQ(m.vertices.size(), 8u) << f.exporter_id;
  }
  EXPECT_THROW(loadMeshFromMemory("", "stl", LengthUnit::kMillimetre), InputError);
  EXPECT_THROW(loadMeshFromMemory("not a mesh", "glb", LengthUnit::kMetre), InputError);
  try {
    loadMeshFromMemory("x", "step", LengthUnit::kMillimetre);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("<memory>.step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace exo::geometry::test
