#include <gtest/gtest.h>

#include "WorldTestUtil.hpp"
#include "world/Importers.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::RoomHeader;
using test::TempDir;

// A unit cube [0, 1]^3 written with quads (assimp must triangulate them).
const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

const char* kTetraPly =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
    "z\n"
    "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

const char* kTriangleStl =
    "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 "
    "0\n"
    "  endloop\n endfacet\nendsolid t\n";

const char* kTriangleDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="tri" name="tri"><mesh>
    <source id="pos"><float_array id="pos-a" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#pos-a" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

// One triangle (0,0,0) (1,0,0) (0,1,0) as float32 positions, base64 in a data URI.
const char* kTriangleGltf = R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4}]}],
  "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
)";

std::string MeshObject(const std::string& file, const std::string& extra = "") {
    return "  - mesh: {file: " + file + ", scale: 0.5, position: [4, 4, 0], yaw: 90" + extra +
           "}\n";
}

TEST(MeshImport, ReadsEveryFormat) {
    const TempDir dir;
    const std::vector<std::pair<std::string, std::size_t>> files = {
        {"cube.obj", 12}, {"tetra.ply", 4}, {"tri.stl", 1}, {"tri.dae", 1}, {"tri.gltf", 1}};
    dir.Write("cube.obj", kCubeObj);
    dir.Write("tetra.ply", kTetraPly);
    dir.Write("tri.stl", kTriangleStl);
    dir.Write("tri.dae", kTriangleDae);
    dir.Write("tri.gltf", kTriangleGltf);
    for (const auto& [name, triangles] : files) {
        const MeshImportResult mesh = ImportMesh(dir.path() / name);
        EXPECT_TRUE(mesh.error.empty()) << name << ": " << mesh.error;
        EXPECT_EQ(mesh.triangles.size(), triangles) << name;
        double max_coordinate = 0.0;
        for (const auto& v : mesh.vertices)
            max_coordinate = std::max(max_coordinate, v.cwiseAbs().maxCoeff());
        EXPECT_NEAR(max_coordinate, 1.0, 1e-6) << name;  // units and frame left as in the file
    }
}

TEST(MeshImport, PlacesTheMeshWithScaleYawAndPosition) {
    const TempDir dir;
    dir.Write("cube.obj", kCubeObj);
    const WorldLoadResult result =
        Load(RoomHeader(MeshObject("cube.obj", ", name: cube")), dir.path());
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    const WorldObject& cube = w.objects[1];
    EXPECT_EQ(cube.kind, ObjectKind::kMesh);
    EXPECT_TRUE(cube.surface_only);
    EXPECT_EQ(cube.triangle_count, 12u);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (std::uint32_t t = cube.first_triangle; t < cube.first_triangle + cube.triangle_count;
         ++t) {
        EXPECT_EQ(w.mesh.triangle_object[t], 1);
        for (const auto v : w.mesh.triangles[t]) {
            lo = lo.cwiseMin(w.mesh.vertices[v]);
            hi = hi.cwiseMax(w.mesh.vertices[v]);
        }
    }
    // [0, 0.5]^2 turned by 90 deg: x in [-0.5, 0], y in [0, 0.5]; then moved by (4, 4).
    EXPECT_NEAR(lo.x(), 3.5, 1e-9);
    EXPECT_NEAR(hi.x(), 4.0, 1e-9);
    EXPECT_NEAR(lo.y(), 4.0, 1e-9);
    EXPECT_NEAR(hi.y(), 4.5, 1e-9);
    EXPECT_NEAR(hi.z(), 0.5, 1e-9);
    EXPECT_NEAR(cube.bounding_box.half_extent.x(), 0.25, 1e-9);
    EXPECT_NEAR(cube.bounding_box.center_xy.x(), 3.75, 1e-9);
    EXPECT_NEAR(cube.bounding_box.z_max_m, 0.5, 1e-9);
}

TEST(MeshImport, TurnsYUpFilesUpright) {
    const TempDir dir;
    dir.Write("tri.stl", kTriangleStl);  // triangle in the file's x-y plane
    const WorldLoadResult result = Load(
        RoomHeader("  - mesh: {file: tri.stl, scale: 2, position: [5, 5, 0], yaw: 0, up: y}\n"),
        dir.path());
    ASSERT_TRUE(result.ok()) << result.ErrorText();
    const World& w = *result.world;
    double z_max = 0.0;
    for (const auto v : w.mesh.triangles[w.objects[1].first_triangle]) {
        z_max = std::max(z_max, w.mesh.vertices[v].z());
        EXPECT_NEAR(w.mesh.vertices[v].y(), 5.0, 1e-9);  // file z = 0 -> world y = position y
    }
    EXPECT_NEAR(z_max, 2.0, 1e-9);  // file y = 1 -> world z = 2 (scale 2)
}

TEST(MeshImport, RefusesAMissingMeshFile) {
    const TempDir dir;
    const WorldLoadResult result = Load(RoomHeader(MeshObject("missing.obj")), dir.path());
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].key_path, "objects[1].mesh.file");
    EXPECT_EQ(
        result.errors[0].ToString().rfind("test.yaml:12:18: objects[1].mesh.file: mesh file '", 0),
        0u)
        << result.ErrorText();
    EXPECT_NE(result.errors[0].message.find("missing.obj' does not exist"), std::string::npos);
}

TEST(MeshImport, RefusesAnUnreadableMeshFile) {
    const TempDir dir;
    dir.Write("broken.ply", "ply\nthis is not a mesh\n\x01\x02");
    const WorldLoadResult result = Load(RoomHeader(MeshObject("broken.ply")), dir.path());
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].key_path, "objects[1].mesh.file");
    EXPECT_NE(result.errors[0].message.find("cannot read mesh file"), std::string::npos)
        << result.ErrorText();
}

TEST(MeshImport, RefusesAMeshWithoutTriangles) {
    const TempDir dir;
    dir.Write("lines.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2\nl 2 3\n");
    const WorldLoadResult result = Load(RoomHeader(MeshObject("lines.obj")), dir.path());
    ASSERT_EQ(result.errors.size(), 1u) << result.ErrorText();
    EXPECT_EQ(result.errors[0].key_path, "objects[1].mesh.file");
    EXPECT_NE(result.errors[0].ToString().find("holds no triangles"), std::string::npos)
        << result.ErrorText();
}

}  // namespace
}  // namespace ariadne::world
