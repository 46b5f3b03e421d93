// End extension (docs/algorithms.md, "End extension"): a seen edge ends at its last return, and
// without the extension the unseen chord to what lies behind cuts the wall's end (and a post's
// corner) by up to the rays' spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanMapping.hpp"
#include "mapping/ScanPolygon.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

/// A 12 x 9 m room with a wall stub ending in the open and four square posts (0.4 m).
const std::vector<Vector2d> kPosts{{3.0, 2.5}, {7.5, 3.5}, {6.0, 7.0}, {9.5, 6.5}};

test::Scene RoomWithPosts() {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {12, 0}, {12, 9}, {0, 9}});
    test::AddPillar(scene, {2.0, 5.0}, {2.0, 0.1});  // a stub from the west wall, free end at x 4
    for (const Vector2d& c : kPosts) test::AddPillar(scene, c, {0.2, 0.2});
    return scene;
}

/// Wall samples in view (every 2 cm) that the polygon claims as free by more than tolerance_m.
int CutSamples(const test::InView& truth, const geometry::LabeledPolygon& polygon,
               double tolerance_m) {
    int count = 0;
    const auto& ring = polygon.outer.vertices;
    for (const Vector2d& p : truth.samples_m) {
        if (!geometry::PointInPolygon(polygon, p)) continue;
        double to_boundary = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < ring.size(); ++i) {
            to_boundary = std::min(
                to_boundary, geometry::DistanceToSegment(p, ring[i], ring[(i + 1) % ring.size()]));
        }
        count += to_boundary > tolerance_m ? 1 : 0;
    }
    return count;
}

/// 16 seeded pitched scans from random poses. Without the extension (max_end_extension_m = 0)
/// the chords cut wall ends and post corners; with it the polygons are never larger and cut
/// fewer wall samples in view by more than 2 cm. Measured: 44 with, 72 without. What is left
/// are corners between two short seen faces of a 0.4 m post (4-5 returns a face at 5 m, so one
/// face is often a cluster, not a line), 2-6 cm deep: not the end of a line, so not extended.
TEST(EndExtension, WallEndsAndPostCornersAreNotCut) {
    const test::Scene scene = RoomWithPosts();
    const geometry::ScannerGeometry g;
    const MappingConfig with;
    MappingConfig without = with;
    without.polygon.max_end_extension_m = 0.0;
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> x(1.0, 11.0), y(1.0, 8.0), yaw(-kPi, kPi);
    int cut_with = 0, cut_without = 0;
    double area_with = 0.0, area_without = 0.0;
    for (int trial = 0; trial < 16; ++trial) {
        geometry::Pose2 T;
        bool clear = false;
        while (!clear) {  // the robot stands clear of the posts and the stub
            T = {x(rng), y(rng), yaw(rng)};
            clear = std::abs(T.y_m - 5.0) > 0.6 || T.x_m > 4.6;
            for (const Vector2d& c : kPosts) clear = clear && (c - T.Translation()).norm() > 0.8;
        }
        const auto cloud = test::SimulateScan(scene, T, g, 0.01, rng);
        const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), g);
        ASSERT_NEAR(v.ray_step_rad, geometry::DegToRad(1.0), 1e-12);
        const SliceScanResult a = ProcessSlice(cloud, v, SliceSpec{}, with);
        const SliceScanResult b = ProcessSlice(cloud, v, SliceSpec{}, without);
        ASSERT_TRUE(a.polygon.valid) << a.polygon.reason;
        ASSERT_TRUE(b.polygon.valid) << b.polygon.reason;
        EXPECT_TRUE(IsSimpleExact(a.polygon.polygon.outer.vertices));
        const test::InView truth =
            test::WallsInView(scene, T, g, SliceSpec{}, with.slice.max_range_m, 0.02);
        cut_with += CutSamples(truth, a.polygon.polygon, 0.02);
        cut_without += CutSamples(truth, b.polygon.polygon, 0.02);
        EXPECT_LE(a.polygon.area_m2, b.polygon.area_m2 + 1e-6) << "trial " << trial;
        area_with += a.polygon.area_m2;
        area_without += b.polygon.area_m2;
    }
    std::printf(
        "wall samples cut by more than 2 cm: %d with the extension, %d without; area "
        "%.2f m^2 with, %.2f m^2 without\n",
        cut_with, cut_without, area_with, area_without);
    EXPECT_GT(cut_without, 40) << "the scene no longer shows the cut the extension prevents";
    EXPECT_LT(cut_with, 0.7 * cut_without);
}

/// A single wall seen end to end: its ends are joined to the scanner (apex chords), not to
/// anything behind, so they stay at the last returns.
TEST(EndExtension, ChordsThatComeForwardAreLeftAlone) {
    test::Scene scene;
    scene.walls.push_back({{3, -2}, {3, 2}});
    std::mt19937 rng(15);
    const geometry::ScannerGeometry g;
    const SliceViewpoint v = MakeViewpoint(Eigen::Isometry3d::Identity(), g);
    const auto cloud = test::SimulateScan(scene, {0, 0, 0}, g, 0.005, rng);
    MappingConfig off;
    off.polygon.max_end_extension_m = 0.0;
    const SliceScanResult a = ProcessSlice(cloud, v, SliceSpec{}, MappingConfig{});
    const SliceScanResult b = ProcessSlice(cloud, v, SliceSpec{}, off);
    ASSERT_TRUE(a.polygon.valid && b.polygon.valid);
    EXPECT_EQ(a.polygon.polygon.outer.vertices, b.polygon.polygon.outer.vertices);
}

/// A corridor wall seen at a grazing angle comes in collinear pieces (returns more than
/// max_seen_gap_m apart); the chords between them run along the wall, not behind it, so the
/// pieces' ends are not extended into each other. Before that rule, a 1 m cap folded the ring
/// back on itself and the scan lost its polygon (non-simple).
TEST(EndExtension, PiecesOfOneWallAreNotExtendedIntoEachOther) {
    test::Scene scene;
    scene.walls.push_back({{0.5, 1.25}, {24, 1.25}});
    scene.walls.push_back({{0.5, -1.25}, {24, -1.25}});
    scene.walls.push_back({{24, -1.25}, {24, 1.25}});
    int pieces_seen = 0;
    for (int trial = 0; trial < 40; ++trial) {
        std::mt19937 rng(500 + trial);
        std::uniform_real_distribution<double> along(-0.5, 0.5), across(-0.3, 0.3);
        SliceViewpoint v;
        v.position_m = {along(rng), across(rng)};
        v.ray_step_rad = geometry::DegToRad(1.0);
        const Slice2D slice = test::SimulateSlice(scene, v, 181, 0.01, rng);
        const auto lines = DetectLines(slice, LineDetectionConfig{});
        int wall_pieces = 0;
        for (const DetectedLine& l : lines.lines) {
            wall_pieces += std::abs(l.a_m.y() - 1.25) < 0.05 && std::abs(l.b_m.y() - 1.25) < 0.05;
        }
        pieces_seen += wall_pieces >= 3 ? 1 : 0;
        for (const double cap_m : {0.2, 1.0, 5.0}) {
            PolygonConfig config;
            config.max_end_extension_m = cap_m;
            const ScanPolygonResult r = BuildScanPolygon(lines.lines, v, config);
            ASSERT_TRUE(r.valid) << "trial " << trial << ", cap " << cap_m << ": " << r.reason;
        }
    }
    EXPECT_GE(pieces_seen, 30) << "the grazing wall should come in pieces";
}

}  // namespace
}  // namespace ariadne::mapping
