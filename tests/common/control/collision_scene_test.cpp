#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestWorlds.hpp"
#include "control/CollisionScene.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::LabeledPolygon;
using geometry::LabeledSegment;
using geometry::OrientedBox;

// A star-shaped room around the origin with n vertices at radii 6..10 m, all edges seen.
LabeledPolygon StarRoom(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> r(6.0, 10.0);
    LabeledPolygon poly;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        const double ri = r(rng);
        poly.outer.vertices.emplace_back(ri * std::cos(a), ri * std::sin(a));
        poly.outer.labels.push_back(i % 3 ? geometry::EdgeLabel::kSeen
                                          : geometry::EdgeLabel::kUnseen);
    }
    return poly;
}

// Reference: every box in the height band and every edge, with geometry's own tests.
bool BruteForceHit(const std::vector<OrientedBox>& boxes, const std::vector<LabeledSegment>& edges,
                   const OrientedBox& fp, double height) {
    for (const auto& b : boxes) {
        if (b.z_min_m < height && b.z_max_m > 0.0 && geometry::FootprintsOverlap(fp, b))
            return true;
    }
    for (const auto& e : edges) {
        if (geometry::FootprintIntersectsSegment(fp, e.a, e.b)) return true;
    }
    return false;
}

TEST(CollisionScene, GridAgreesWithBruteForce) {
    for (double cell : {0.25, 0.5, 2.0}) {
        std::mt19937 rng(41);
        std::uniform_real_distribution<double> pos(-10.0, 10.0), size(0.02, 1.5), z(-0.5, 2.0),
            yaw(-std::numbers::pi, std::numbers::pi);
        std::vector<OrientedBox> boxes;
        for (int i = 0; i < 80; ++i) {
            const double z0 = z(rng);
            boxes.push_back(
                test::Box(pos(rng), pos(rng), size(rng), size(rng), z0, z0 + size(rng), yaw(rng)));
        }
        std::vector<LabeledSegment> extra;
        for (int i = 0; i < 30; ++i) {
            const Eigen::Vector2d a(pos(rng), pos(rng));
            extra.push_back({a, a + Eigen::Vector2d(size(rng) - 0.75, size(rng) - 0.75) * 2.0});
        }
        const LabeledPolygon room = StarRoom(rng, 40);
        SceneConfig config;
        config.cell_size_m = cell;
        const CollisionScene scene(boxes, room, extra, config);
        ASSERT_EQ(scene.Edges().size(), 70u);
        int hits = 0;
        for (int i = 0; i < 20000; ++i) {
            const OrientedBox fp =
                test::Box(pos(rng) * 1.1, pos(rng) * 1.1, 0.8, 0.6, 0.0, 0.9, yaw(rng));
            const bool expected = BruteForceHit(boxes, scene.Edges(), fp, 0.9);
            const SceneHit hit = scene.Check(fp);
            ASSERT_EQ(hit.kind != HitKind::kNone, expected)
                << "cell " << cell << " footprint " << i;
            if (hit.kind == HitKind::kBox) {
                EXPECT_TRUE(geometry::FootprintsOverlap(fp, boxes[hit.index]));
            } else if (hit.kind == HitKind::kEdge) {
                const auto& e = scene.Edges()[hit.index];
                EXPECT_TRUE(geometry::FootprintIntersectsSegment(fp, e.a, e.b));
            }
            hits += expected;
        }
        EXPECT_GT(hits, 2000);  // the sample has both outcomes in number
        EXPECT_LT(hits, 18000);
    }
}

TEST(CollisionScene, OnlyBoxesInTheRobotsHeightBandAreObstacles) {
    const std::vector<OrientedBox> boxes{
        test::Box(0, 0, 1, 1, 0.95, 1.2),   // shelf above the robot
        test::Box(3, 0, 1, 1, 0.70, 0.75),  // table top
        test::Box(6, 0, 1, 1, -0.1, 0.0),   // below the floor
        test::Box(9, 0, 1, 1, 0.0, 0.01),   // a mat: low but in the band
    };
    const CollisionScene scene(boxes, std::nullopt);
    EXPECT_EQ(scene.NumObstacleBoxes(), 2u);
    EXPECT_EQ(scene.Check(test::Box(0, 0, 0.8, 0.6, 0, 0.9)).kind, HitKind::kNone);
    const SceneHit top = scene.Check(test::Box(3, 0, 0.8, 0.6, 0, 0.9));
    EXPECT_EQ(top.kind, HitKind::kBox);
    EXPECT_EQ(top.index, 1u);  // index of the input list
    EXPECT_EQ(scene.Check(test::Box(6, 0, 0.8, 0.6, 0, 0.9)).kind, HitKind::kNone);
    EXPECT_EQ(scene.Check(test::Box(9, 0, 0.8, 0.6, 0, 0.9)).index, 3u);
}

TEST(CollisionScene, ThinEdgeCrossingWithoutEndpointsInsideIsAHitAndContactCounts) {
    const CollisionScene scene({}, std::nullopt, {{{-5.0, 0.0}, {5.0, 0.0}}});
    EXPECT_EQ(scene.Check(test::Box(0.0, 0.0, 0.8, 0.6, 0, 0.9, 0.3)).kind, HitKind::kEdge);
    EXPECT_EQ(scene.Check(test::Box(0.0, 0.3, 0.8, 0.6, 0, 0.9)).kind, HitKind::kEdge);  // touching
    EXPECT_EQ(scene.Check(test::Box(0.0, 0.3 + 1e-9, 0.8, 0.6, 0, 0.9)).kind, HitKind::kNone);
    EXPECT_EQ(scene.Check(test::Box(8.0, 0.0, 0.8, 0.6, 0, 0.9)).kind, HitKind::kNone);  // beyond
}

TEST(CollisionScene, FreeSpaceContainmentAndACoarsenedGrid) {
    std::mt19937 rng(3);
    SceneConfig config;
    config.max_cells = 16;  // forces coarser cells
    const CollisionScene scene({}, StarRoom(rng, 12), {}, config);
    EXPECT_GT(scene.CellSizeM(), 4.0);
    EXPECT_TRUE(scene.InsideFreeSpace({0.0, 0.0}));
    EXPECT_FALSE(scene.InsideFreeSpace({12.0, 0.0}));
    EXPECT_EQ(scene.Check(test::Box(0.0, 0.0, 0.8, 0.6, 0, 0.9)).kind, HitKind::kNone);
    EXPECT_EQ(scene.Check(test::Box(10.0, 0.0, 9.0, 0.6, 0, 0.9)).kind, HitKind::kEdge);
    EXPECT_TRUE(CollisionScene({}, std::nullopt).InsideFreeSpace({1e6, 0.0}));
}

// Every contact once, and depths as the least translation that separates (analytic here).
TEST(CollisionScene, CheckAllAndPenetrationDepth) {
    LabeledPolygon room;
    room.outer.vertices = {{-5, -5}, {0.3, -5}, {0.3, 5}, {-5, 5}};  // east wall at x = 0.3
    room.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    const std::vector<OrientedBox> boxes = {test::Box(0.0, 0.6, 2.0, 0.2, 0.0, 1.0),  // y 0.5..0.7
                                            test::Box(-3.0, 0.0, 0.5, 0.5, 0.0, 1.0),
                                            test::Box(0.0, -0.35, 0.4, 0.2, 1.5, 2.0)};  // high
    const CollisionScene scene(boxes, room, {}, SceneConfig{0.25});
    // A body 0.8 x 0.6 at the origin, grown to reach y = 0.55: 5 cm into box 0, 10 cm over x = 0.3.
    const OrientedBox body = test::Box(0.0, 0.0, 0.8, 1.1, 0.0, 0.9);
    const std::vector<SceneHit> hits = scene.CheckAll(body);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0].kind, HitKind::kBox);
    EXPECT_EQ(hits[0].index, 0u);
    EXPECT_EQ(hits[1].kind, HitKind::kEdge);
    EXPECT_EQ(hits[1].index, 1u);
    EXPECT_NEAR(scene.Penetration(body, hits[0]), 0.05, 1e-12);
    EXPECT_NEAR(scene.Penetration(body, hits[1]), 0.10, 1e-12);
    EXPECT_EQ(scene.Penetration(body, {HitKind::kBox, 1}), 0.0);  // apart
    // Turned by 30 deg: the corner that reaches farthest sets the depth across the wall.
    OrientedBox turned = body;
    turned.yaw_rad = geometry::DegToRad(30.0);
    const double reach = 0.4 * std::cos(turned.yaw_rad) + 0.55 * std::sin(turned.yaw_rad);
    EXPECT_NEAR(scene.Penetration(turned, {HitKind::kEdge, 1}), reach - 0.3, 1e-12);
    EXPECT_TRUE(scene.CheckAll(test::Box(-2.0, -2.0, 0.8, 0.6, 0.0, 0.9)).empty());
}

}  // namespace
}  // namespace ariadne::control
