// End to end on synthetic rooms: a pitched 181 x 256 scan, registered (exact pose), sliced at
// 0.5 m +- 0.05 m, lines, polygon; compared with the analytic truth of what the scanner can see.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanMapping.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

struct Outcome {
    SliceScanResult slice;
    test::InView truth;
    double ideal_area_m2 = 0.0;
};

Outcome ScanAndCompare(const test::Scene& scene, const geometry::Pose2& T_map_robot,
                       std::mt19937& rng, const SliceSpec& spec = {}) {
    const geometry::ScannerGeometry g;
    const auto cloud = test::SimulateScan(scene, T_map_robot, g, 0.01, rng);
    const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T_map_robot), g);
    Outcome out;
    out.slice = ProcessSlice(cloud, v, spec, MappingConfig{});
    out.truth = test::WallsInView(scene, T_map_robot, g, spec, MappingConfig{}.slice.max_range_m);
    out.ideal_area_m2 = test::IdealPolygonArea(out.truth, v);
    return out;
}

/// All vertices lie inside the polygon `room` grown by `margin_m` (never beyond the walls).
void ExpectInside(const geometry::LabeledPolygon& polygon, const geometry::Ring2& room,
                  double margin_m) {
    for (const Vector2d& p : polygon.outer.vertices) {
        bool inside = geometry::PointInRing(room, p);
        for (std::size_t i = 0; i < room.size() && !inside; ++i) {
            inside =
                geometry::DistanceToSegment(p, room[i], room[(i + 1) % room.size()]) <= margin_m;
        }
        EXPECT_TRUE(inside) << p.transpose();
    }
}

TEST(RoomMapping, RectangularRoomFromManyPosesMatchesTheTruth) {
    const geometry::Ring2 room{{-3, -2}, {3, -2}, {3, 2}, {-3, 2}};
    test::Scene scene;
    test::AddLoop(scene, room);
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 6; ++trial) {
        const geometry::Pose2 T{1.5 * u(rng), 0.8 * u(rng), kPi * u(rng)};
        const Outcome o = ScanAndCompare(scene, T, rng);
        const ScanPolygonResult& r = o.slice.polygon;
        ASSERT_TRUE(r.valid) << r.reason;
        EXPECT_TRUE(IsSimpleExact(r.polygon.outer.vertices));
        ASSERT_GT(o.truth.length_m, 4.0);
        EXPECT_NEAR(r.area_m2 / o.ideal_area_m2, 1.0, 0.02) << "trial " << trial;
        EXPECT_GT(r.seen_length_m, 0.97 * o.truth.length_m) << "trial " << trial;
        EXPECT_LT(r.seen_length_m, 1.01 * o.truth.length_m) << "trial " << trial;
        ExpectInside(r.polygon, room, 0.05);
    }
}

/// A door to a second room: the polygon reaches through the door; the jambs are unseen edges.
TEST(RoomMapping, DoorOpensOntoTheNextRoomWithUnseenEdges) {
    test::Scene
        scene;  // room x 0..4, y -2..2; door at x = 4, |y| < 0.45; next room x 4..8, |y| < 3
    for (const auto& [a, b] : std::vector<std::pair<Vector2d, Vector2d>>{{{0, -2}, {4, -2}},
                                                                         {{4, 2}, {0, 2}},
                                                                         {{4, -3}, {4, -0.45}},
                                                                         {{4, 0.45}, {4, 3}},
                                                                         {{4, -3}, {8, -3}},
                                                                         {{8, -3}, {8, 3}},
                                                                         {{8, 3}, {4, 3}}}) {
        scene.walls.push_back({a, b});
    }
    std::mt19937 rng(12);
    const Outcome o = ScanAndCompare(scene, {1.0, 0.0, 0.0}, rng);
    const ScanPolygonResult& r = o.slice.polygon;
    ASSERT_TRUE(r.valid) << r.reason;
    double beyond = 0.0;
    for (const Vector2d& p : r.polygon.outer.vertices) beyond = std::max(beyond, p.x());
    EXPECT_GT(beyond, 7.5);  // sees the far wall of the next room through the door
    EXPECT_NEAR(r.area_m2 / o.ideal_area_m2, 1.0, 0.06);
    EXPECT_GT(r.seen_length_m, 0.85 * o.truth.length_m);
    EXPECT_LT(r.seen_length_m, 1.03 * o.truth.length_m);
}

/// From inside a niche 1 m wide: its side walls lie beside the scanner, where a pitched scanner
/// never reaches the 0.5 m band; the polygon stays valid and opens onto the room.
TEST(RoomMapping, ScanFromInsideAnAlcove) {
    const geometry::Ring2 room{{0, -0.5}, {1.2, -0.5}, {1.2, -3},  {6, -3},
                               {6, 3},    {1.2, 3},    {1.2, 0.5}, {0, 0.5}};
    test::Scene scene;
    test::AddLoop(scene, room);
    std::mt19937 rng(13);
    for (double yaw : {0.0, 0.3, -0.4}) {
        const Outcome o = ScanAndCompare(scene, {0.35, 0.0, yaw}, rng);
        const ScanPolygonResult& r = o.slice.polygon;
        ASSERT_TRUE(r.valid) << r.reason;
        EXPECT_TRUE(IsSimpleExact(r.polygon.outer.vertices));
        EXPECT_NEAR(r.area_m2 / o.ideal_area_m2, 1.0, 0.08) << yaw;
        EXPECT_GT(r.seen_length_m, 0.85 * o.truth.length_m) << yaw;
        ExpectInside(r.polygon, room, 0.05);
    }
}

/// A cabinet 0.75 m high shows in the 0.5 m slice and not in the 1.0 m one; the 1.0 m slice sees
/// the wall behind it. No point of another height leaks into a slice.
TEST(RoomMapping, SlicesAtSeveralHeights) {
    test::Scene scene;
    test::AddLoop(scene, {{-1, -3}, {6, -3}, {6, 3}, {-1, 3}});
    const std::vector<Vector2d> cabinet{{3, -0.5}, {3.5, -0.5}, {3.5, 0.5}, {3, 0.5}};
    for (std::size_t i = 0; i < 4; ++i)
        scene.walls.push_back({cabinet[i], cabinet[(i + 1) % 4], 0.0, 0.75});
    std::mt19937 rng(14);
    const geometry::Pose2 T{0.0, 0.0, 0.0};
    const geometry::ScannerGeometry g;
    const auto cloud = test::SimulateScan(scene, T, g, 0.005, rng);
    MappingConfig config;
    config.slice.slices = {{0.5, 0.05}, {1.0, 0.05}};
    ASSERT_TRUE(Validate(config).empty());
    const ScanMapResult scan =
        ProcessScan(cloud, MakeViewpoint(geometry::ToIsometry3(T), g), config);
    ASSERT_EQ(scan.slices.size(), 2u);
    for (const auto& s : scan.slices) ASSERT_TRUE(s.polygon.valid) << s.polygon.reason;
    const auto on_cabinet = [&](const Slice2D& slice) {
        int n = 0;
        for (const Vector2d& p : slice.points_m)
            n += p.x() > 2.97 && p.x() < 3.53 && std::abs(p.y()) < 0.53;
        return n;
    };
    EXPECT_GT(on_cabinet(scan.slices[0].slice), 10);
    EXPECT_EQ(on_cabinet(scan.slices[1].slice), 0);
    const auto& low = scan.slices[0].polygon.polygon;
    const auto& high = scan.slices[1].polygon.polygon;
    EXPECT_TRUE(geometry::PointInPolygon(low, {2.9, 0.0}));
    EXPECT_FALSE(geometry::PointInPolygon(low, {3.1, 0.0}));  // the cabinet
    EXPECT_FALSE(geometry::PointInPolygon(low, {5.5, 0.0}));  // its shadow
    EXPECT_TRUE(geometry::PointInPolygon(high, {3.1, 0.0}));
    EXPECT_TRUE(geometry::PointInPolygon(high, {5.9, 0.0}));  // over it to the wall
}

/// Degenerate scans through the whole pipeline: nothing in range, and a single wall.
TEST(RoomMapping, EmptyAndSingleWallScans) {
    const geometry::ScannerGeometry g;
    const SliceViewpoint v = MakeViewpoint(Eigen::Isometry3d::Identity(), g);
    const SliceScanResult none =
        ProcessSlice(geometry::PointCloud{}, v, SliceSpec{}, MappingConfig{});
    EXPECT_FALSE(none.polygon.valid);
    EXPECT_FALSE(none.polygon.reason.empty());

    test::Scene scene;  // one wall ahead, nothing else (no floor returns reach the band)
    scene.walls.push_back({{3, -2}, {3, 2}});
    std::mt19937 rng(15);
    const auto cloud = test::SimulateScan(scene, {0, 0, 0}, g, 0.005, rng);
    const SliceScanResult one = ProcessSlice(cloud, v, SliceSpec{}, MappingConfig{});
    ASSERT_TRUE(one.polygon.valid) << one.polygon.reason;
    ASSERT_EQ(one.polygon.polygon.outer.vertices.size(), 3u);  // the scanner and the wall's ends
    const test::InView truth = test::WallsInView(scene, {0, 0, 0}, g, SliceSpec{}, 30.0);
    // A free end is found at its last return: short by up to one sample spacing (7.6 cm at the
    // ends here, 1 degree at 3.6 m and 33 degrees incidence).
    EXPECT_LE(one.polygon.seen_length_m, truth.length_m + 0.01);
    EXPECT_GE(one.polygon.seen_length_m, truth.length_m - 2 * 0.076);
}

}  // namespace
}  // namespace ariadne::mapping
