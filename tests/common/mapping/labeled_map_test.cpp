#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "mapping/LabeledMap.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/MultiSliceMap.hpp"
#include "mapping/ScanPolygon.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
using geometry::EdgeLabel;
constexpr double kPi = std::numbers::pi;

geometry::LabeledPolygon ScanPolygonAt(const test::Scene& scene, const SliceViewpoint& v,
                                       std::mt19937& rng) {
    const auto lines =
        DetectLines(test::SimulateSlice(scene, v, 361, 0.005, rng), LineDetectionConfig{});
    const auto r = BuildScanPolygon(lines.lines, v, PolygonConfig{});
    EXPECT_TRUE(r.valid) << r.reason;
    return r.polygon;
}

/// A corridor 20 m long with side doors, scanned every 2.5 m.
struct Corridor {
    test::Scene scene;
    std::vector<SliceViewpoint> views;
    Corridor() {
        scene.walls.push_back({{0, -1}, {20, -1}});
        scene.walls.push_back({{0, 1}, {6, 1}});
        scene.walls.push_back({{7, 1}, {20, 1}});  // a door at x 6..7
        scene.walls.push_back({{20, -1}, {20, 1}});
        scene.walls.push_back({{0, -1}, {0, 1}});
        for (double x = 1.0; x < 19.0; x += 2.5)
            views.push_back({{x, 0.1}, x < 10 ? 0.0 : kPi, kPi});
    }
};

TEST(LabeledMap, EmptyScanPolygonChangesNothing) {
    LabeledMap map;
    const MergeStats s = map.Merge(geometry::LabeledPolygon{});
    EXPECT_FALSE(s.merged);
    EXPECT_TRUE(map.empty());
    EXPECT_EQ(map.merged_scans(), 0u);
    geometry::LabeledPolygon broken;
    broken.outer.vertices = {{0, 0}, {1, 0}, {std::nan(""), 1}};
    broken.outer.labels.assign(3, EdgeLabel::kSeen);
    EXPECT_FALSE(map.Merge(broken).merged);
    EXPECT_TRUE(map.empty());
}

TEST(LabeledMap, IncrementalMergesEqualOneUnionOfAllScans) {
    Corridor c;
    std::mt19937 rng(3);
    std::vector<geometry::LabeledPolygon> scans;
    LabeledMap map;
    double previous_area = 0.0;
    for (const auto& v : c.views) {
        scans.push_back(ScanPolygonAt(c.scene, v, rng));
        const MergeStats s = map.Merge(scans.back());
        EXPECT_TRUE(s.merged);
        EXPECT_GE(s.area_after_m2, previous_area - 1e-6);  // the union never shrinks
        EXPECT_GE(s.area_after_m2, geometry::Area(scans.back()) - 1e-6);
        previous_area = s.area_after_m2;
    }
    const UnionResult batch = LabeledUnion(scans, UnionConfig{});
    // Equal up to the union's cleaning, which runs after every merge and is not associative:
    // CleanPolygons (1 mm), sliver rings below 1 cm mean width, islands below 25 cm². A sliver
    // of 1 cm along a 1 m door reveal is 0.01 m² (0.025 % of this map). Measured: equal to 1e-4
    // m² for the first seven scans; 0.0027 m² apart after the eighth since wall gaps are bridged
    // by the angle they subtend (LineDetectionConfig::max_gap_angle_rad).
    EXPECT_LE(UnionConfig{}.sliver_width_m, 0.01) << "the bound below assumes slivers of <= 1 cm";
    EXPECT_NEAR(map.area_m2(), batch.area_m2, 0.01);
    EXPECT_NEAR(map.seen_length_m(), batch.seen_length_m, 0.02);
    EXPECT_NEAR(map.area_m2(), 40.0, 1.5);       // the corridor, less what no scan saw
    EXPECT_GT(map.seen_length_m(), 0.9 * 39.0);  // both long walls but the door
    EXPECT_EQ(map.merged_scans(), c.views.size());
}

TEST(LabeledMap, MergingTheSameScanAgainChangesNothing) {
    Corridor c;
    std::mt19937 rng(4);
    LabeledMap map;
    map.Merge(ScanPolygonAt(c.scene, c.views[0], rng));
    map.Merge(ScanPolygonAt(c.scene, c.views[1], rng));
    const auto before = map.polygons();
    const double seen = map.seen_length_m();
    const MergeStats again = map.Merge(before.front());
    // Up to the union's cleaning: walls seen at grazing angles come in collinear pieces
    // (LineDetectionConfig::max_seen_gap_m), and CleanPolygons (1 mm) may take vertices of them
    // on a second pass. Measured: 6.1e-4 m² of 37.8 m² (exactly 0 before the pieces).
    EXPECT_NEAR(again.area_after_m2, again.area_before_m2, 1e-3);
    EXPECT_NEAR(map.seen_length_m(), seen, 1e-6);
}

/// A seen wall stays seen when a later scan covers it only with an unseen edge.
TEST(LabeledMap, EdgeSeenInAnyScanStaysSeen) {
    LabeledMap map;
    geometry::LabeledPolygon first;  // sees the wall y = 2 from x 0 to 4
    first.outer.vertices = {{0, 0}, {4, 0}, {4, 2}, {0, 2}};
    first.outer.labels = {EdgeLabel::kUnseen, EdgeLabel::kUnseen, EdgeLabel::kSeen,
                          EdgeLabel::kUnseen};
    geometry::LabeledPolygon second;  // its unseen chord runs along the same wall
    second.outer.vertices = {{2, -1}, {6, -1}, {6, 2}, {2, 2}};
    second.outer.labels.assign(4, EdgeLabel::kUnseen);
    map.Merge(first);
    map.Merge(second);
    double seen_on_wall = 0.0;
    for (const auto& e : map.edges()) {
        if (e.label == EdgeLabel::kSeen && std::abs(e.a.y() - 2) < 1e-9 &&
            std::abs(e.b.y() - 2) < 1e-9) {
            seen_on_wall += (e.b - e.a).norm();
        }
    }
    EXPECT_NEAR(seen_on_wall, 4.0, 1e-9);
    EXPECT_NEAR(map.seen_length_m(), 4.0, 1e-9);
}

TEST(LabeledMap, PolygonsFarFromTheScanStayBitIdentical) {
    std::mt19937 rng(5);
    Corridor c;
    LabeledMap map;
    map.Merge(ScanPolygonAt(c.scene, c.views[0], rng));
    geometry::LabeledPolygon far;
    far.outer.vertices = {{100, 100}, {101, 100}, {101, 101}, {100, 101}};
    far.outer.labels.assign(4, EdgeLabel::kSeen);
    map.Merge(far);
    const auto far_before = map.polygons();
    const MergeStats s = map.Merge(ScanPolygonAt(c.scene, c.views[1], rng));
    EXPECT_EQ(s.polygons_reunited, 1u);
    bool found = false;
    for (const auto& p : map.polygons()) {
        if (p.outer.vertices.front().x() >= 100.0) {
            for (const auto& q : far_before) {
                if (q.outer.vertices.front().x() >= 100.0)
                    found = q.outer.vertices == p.outer.vertices;
            }
        }
    }
    EXPECT_TRUE(found);
}

TEST(MultiSliceMap, MergesEachSliceIntoItsOwnMapAndRecordsViewpoints) {
    MappingConfig config;
    config.slice.slices = {{0.5, 0.05}, {1.2, 0.05}};
    MultiSliceMap maps(config);
    ASSERT_EQ(maps.slices().size(), 2u);
    test::Scene scene;
    test::AddLoop(scene, {{-1, -3}, {6, -3}, {6, 3}, {-1, 3}});
    std::mt19937 rng(6);
    const geometry::ScannerGeometry g;
    for (const geometry::Pose2& T : {geometry::Pose2{0, 0, 0}, geometry::Pose2{4, 1, 2.5}}) {
        const auto cloud = test::SimulateScan(scene, T, g, 0.005, rng);
        const auto scan = ProcessScan(cloud, MakeViewpoint(geometry::ToIsometry3(T), g), config);
        const auto stats = maps.MergeScan(scan);
        ASSERT_EQ(stats.size(), 2u);
        EXPECT_TRUE(stats[0].merged && stats[1].merged);
    }
    EXPECT_EQ(maps.viewpoints().size(), 2u);
    ASSERT_NE(maps.Find(1.2), nullptr);
    EXPECT_EQ(maps.Find(0.7), nullptr);
    EXPECT_GT(maps.Find(0.5)->area_m2(), 20.0);
    EXPECT_EQ(maps.Find(1.2)->merged_scans(), 2u);
    const MapSnapshot snapshot = maps.Snapshot();
    ASSERT_EQ(snapshot.slices.size(), 2u);
    EXPECT_EQ(snapshot.slices[1].spec.height_m, 1.2);
    const MultiSliceMap again(snapshot, config.merge);
    EXPECT_NEAR(again.Find(0.5)->area_m2(), maps.Find(0.5)->area_m2(), 1e-12);
}

}  // namespace
}  // namespace ariadne::mapping
