// Map building on the 3DTK indoor scans (pitched SICK scanner, 81 360 points each; see
// ../shared/data/real-scans/README.md). The files are read here with a few lines: the readers
// module (common/io) is built elsewhere.
//
// 3DTK's frame is left-handed: x right, y up, z forward, centimetres. Ours: x forward, y left,
// z up, metres: (x, y, z)_ours = (z, -x, y)_3dtk / 100. Returns at range <= 48 cm or >= 3270 cm are
// invalid (3DTK's own min/max) and are not points.
//
// The floor: the scans carry no floor height. Below the scanner, the densest 1 cm z bin within
// 1.5 m of it lies 0.375 m below the scanner in scan000; farther away the floor descends (about
// 4-5 %, and the robot's own poses drop 9 cm over 1.57 m to scan001): a ramp, not a tilted
// scanner. The map frame is scan000's frame shifted so that this floor is z = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "geometry/Polygon2.hpp"
#include "mapping/LabeledMap.hpp"
#include "mapping/MapPicture.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanMapping.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector3d;

/// Points of scanNNN.3d moved by the 3DTK pose M (column-major .frames matrix, cm), in our frame.
geometry::PointCloud ReadScan(const std::filesystem::path& file, const Matrix4d& M) {
    geometry::PointCloud cloud;
    std::ifstream in(file);
    double x = 0, y = 0, z = 0;
    while (in >> x >> y >> z) {
        const double range_cm = std::sqrt(x * x + y * y + z * z);
        if (range_cm <= 48.0 || range_cm >= 3270.0) continue;
        const Vector3d p = (M * Eigen::Vector4d(x, y, z, 1.0)).head<3>();
        cloud.points.emplace_back(p.z() / 100.0, -p.x() / 100.0, p.y() / 100.0);
    }
    return cloud;
}

/// The last (final) pose of a slam6d .frames file: 16 numbers column-major and a tag per line.
Matrix4d ReadLastFrame(const std::filesystem::path& file) {
    std::ifstream in(file);
    Matrix4d M = Matrix4d::Identity();
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        Matrix4d m;
        for (int k = 0; k < 16; ++k) s >> m(k % 4, k / 4);
        if (s) M = m;
    }
    return M;
}

SliceViewpoint ViewpointOf(const Matrix4d& M) {
    const Vector3d t = M.block<3, 1>(0, 3), forward = M.block<3, 1>(0, 2);
    return {Vector2d(t.z(), -t.x()) / 100.0, std::atan2(-forward.x(), forward.z()),
            std::acos(-1.0)};
}

/// The densest 1 cm z bin below the scanner within 1.5 m of it (see the top of the file).
double FloorBelowScanner(const geometry::PointCloud& cloud) {
    std::map<long, int> bins;
    for (const Vector3d& p : cloud.points) {
        if (p.head<2>().norm() < 1.5 && p.z() < -0.1)
            ++bins[std::lround(std::floor(p.z() * 100.0))];
    }
    const auto best = std::max_element(
        bins.begin(), bins.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return (static_cast<double>(best->first) + 0.5) / 100.0;
}

void ShiftZ(geometry::PointCloud& cloud, double dz) {
    for (Vector3d& p : cloud.points) p.z() += dz;
}

/// Points of the slice strictly inside the free space (farther than `margin_m` from its edges).
double FractionInside(const Slice2D& slice, const geometry::LabeledPolygon& polygon,
                      double margin_m) {
    std::size_t inside = 0;
    const auto edges = geometry::Edges(polygon);
    for (const Vector2d& p : slice.points_m) {
        if (!geometry::PointInPolygon(polygon, p)) continue;
        double d = 1e9;
        for (const auto& e : edges) d = std::min(d, geometry::DistanceToSegment(p, e.a, e.b));
        inside += d > margin_m;
    }
    return static_cast<double>(inside) /
           static_cast<double>(std::max<std::size_t>(1, slice.size()));
}

TEST(RealDataMapping, Scan000GivesAValidLabelledPolygon) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    geometry::PointCloud cloud = ReadScan(dir / "3dtk-dat/scan000.3d", Matrix4d::Identity());
    ASSERT_GT(cloud.size(), 77000u);
    const double floor = FloorBelowScanner(cloud);
    EXPECT_NEAR(floor, -0.375, 0.03);
    ShiftZ(cloud, -floor);

    const SliceScanResult r =
        ProcessSlice(cloud, ViewpointOf(Matrix4d::Identity()), SliceSpec{}, MappingConfig{});
    ASSERT_TRUE(r.polygon.valid) << r.polygon.reason;
    EXPECT_TRUE(IsSimpleExact(r.polygon.polygon.outer.vertices));
    EXPECT_GT(r.slice.size(), 1000u);
    EXPECT_GE(r.lines.lines.size(), 8u);
    // Clutter at 0.5 m (a row of chairs or table edges) makes many lines of length 0 joined by
    // unseen edges, so only a modest share of the boundary is seen.
    EXPECT_GT(r.polygon.seen_length_m, 5.0);
    EXPECT_GT(r.polygon.area_m2, 10.0);
    const double inside = FractionInside(r.slice, r.polygon.polygon, 0.1);
    EXPECT_LT(inside, 0.02);  // the free space holds (almost) no returns
    RecordProperty("returns_inside_free_space", std::to_string(inside));
    RecordProperty("slice_points", static_cast<int>(r.slice.size()));
    RecordProperty("lines", static_cast<int>(r.lines.lines.size()));
    RecordProperty("area_m2", std::to_string(r.polygon.area_m2));
    RecordProperty("seen_m", std::to_string(r.polygon.seen_length_m));
    RecordProperty("unseen_m", std::to_string(r.polygon.unseen_length_m));

    const auto out = test::BinaryDir() / "test-output";
    std::filesystem::create_directories(out);
    SliceMap map{SliceSpec{}, {r.polygon.polygon}};
    const PictureOverlay overlay{r.slice.points_m, r.lines.lines};
    EXPECT_EQ(WritePng(out / "mapping_realdata_scan000.png",
                       RenderImage(map, {r.slice.viewpoint}, {}, overlay)),
              "");
}

TEST(RealDataMapping, ThreeRegisteredScansUnite) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto frames = dir / "3dtk-dat/frames-history/4cc29d4c";
    double floor = 0.0;
    LabeledMap map;
    for (int i = 0; i < 3; ++i) {
        const std::string name = "scan00" + std::to_string(i);
        const Matrix4d M = ReadLastFrame(frames / (name + ".frames"));
        geometry::PointCloud cloud = ReadScan(dir / "3dtk-dat" / (name + ".3d"), M);
        if (i == 0) floor = FloorBelowScanner(cloud);
        ShiftZ(cloud, -floor);
        const SliceScanResult r = ProcessSlice(cloud, ViewpointOf(M), SliceSpec{}, MappingConfig{});
        ASSERT_TRUE(r.polygon.valid) << name << ": " << r.polygon.reason;
        const double before = map.area_m2();
        const MergeStats s = map.Merge(r.polygon.polygon);
        // CleanPolygons may shave a few cm^2 off a jagged boundary.
        EXPECT_GE(s.area_after_m2, std::max(before, r.polygon.area_m2) * (1.0 - 1e-4)) << name;
    }
    for (const auto& p : map.polygons()) {
        EXPECT_TRUE(IsSimpleExact(p.outer.vertices));
        for (const auto& h : p.holes) EXPECT_TRUE(IsSimpleExact(h.vertices));
    }
    EXPECT_GT(map.seen_length_m(), 10.0);
    RecordProperty("union_area_m2", std::to_string(map.area_m2()));
    RecordProperty("union_seen_m", std::to_string(map.seen_length_m()));
    const auto out = test::BinaryDir() / "test-output";
    std::filesystem::create_directories(out);
    EXPECT_EQ(WriteTextFile(out / "mapping_realdata_union.svg", RenderSvg(map.data(), {})), "");
    EXPECT_EQ(WritePng(out / "mapping_realdata_union.png", RenderImage(map.data(), {})), "");
}

}  // namespace
}  // namespace ariadne::mapping
