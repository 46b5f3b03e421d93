// Registered returns as obstacles (mission/ReturnObstacles.hpp).
#include <gtest/gtest.h>

#include <random>

#include "control/Rollout.hpp"
#include "mission/Explorer.hpp"
#include "mission/ReturnObstacles.hpp"

namespace ariadne::mission {
namespace {

using geometry::Pose2;

geometry::PointCloud Cloud(const std::vector<Eigen::Vector3d>& points) {
    geometry::PointCloud c;
    c.points = points;
    return c;
}

TEST(ReturnObstacleConfig, DefaultsValidAndBadFieldsNamed) {
    EXPECT_TRUE(Validate(ReturnObstacleConfig{}).empty());
    ReturnObstacleConfig c;
    c.cell_m = 0.0;
    c.z_min_m = 1.0;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("cell_m"), std::string::npos);
    EXPECT_NE(errors[1].find("z_min_m"), std::string::npos);
}

// Only returns in the robot's height band and within range count; a cell's segment sits at the
// mean of its returns.
TEST(ReturnObstacles, KeepsReturnsInTheBandPooledPerCell) {
    ReturnObstacles returns;
    returns.AddScan(Cloud({{1.01, 2.01, 0.5},
                           {1.03, 2.03, 0.7},    // same 5 cm cell
                           {1.01, 2.01, 0.02},   // floor
                           {1.01, 2.01, 1.5},    // above the robot
                           {12.0, 0.0, 0.5}}),   // beyond 8 m of the scanner
                    Eigen::Vector2d(0.0, 0.0));
    ASSERT_EQ(returns.NumCells(), 1u);
    const auto segments = returns.Segments();
    ASSERT_EQ(segments.size(), 1u);
    const Eigen::Vector2d mid = 0.5 * (segments[0].a + segments[0].b);
    EXPECT_NEAR(mid.x(), 1.02, 1e-12);
    EXPECT_NEAR(mid.y(), 2.02, 1e-12);
    EXPECT_NEAR((segments[0].a - segments[0].b).norm(), 0.01, 1e-12);
    ReturnObstacleConfig off;
    off.enabled = false;
    ReturnObstacles none(off);
    none.AddScan(Cloud({{1.0, 2.0, 0.5}}), Eigen::Vector2d::Zero());
    EXPECT_EQ(none.NumCells(), 0u);
}

// A jamb corner the map polygon left free but a scan measured: the drive past it, free on the
// polygon alone, touches the returns (jittered by 1 cm, seeded).
TEST(ReturnObstacles, ARolloutKeepsClearOfReturnsThePolygonLeftFree) {
    mapping::SliceMap map;
    geometry::LabeledPolygon room;
    room.outer.vertices = {{-1, -2}, {6, -2}, {6, 2}, {-1, 2}};
    room.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    map.polygons = {room};
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<Eigen::Vector3d> corner;
    for (int i = 0; i < 20; ++i) corner.push_back({2.5 + noise(rng), 0.25 + 0.01 * i, 0.5});  // 5 cm into the body
    ReturnObstacles returns;
    returns.AddScan(Cloud(corner), Eigen::Vector2d(0.0, 0.0));
    const control::RolloutConfig rollout;
    const Pose2 from{0, 0, 0}, to{5, 0, 0};
    const auto bare = MakeCollisionScene(&map, {}, from, control::SceneConfig{});
    EXPECT_TRUE(control::Rollout(rollout, *bare, from, to).collision_free);
    const auto with = MakeCollisionScene(&map, {}, from, control::SceneConfig{}, returns.Segments());
    const control::RolloutResult r = control::Rollout(rollout, *with, from, to);
    EXPECT_FALSE(r.collision_free);
    ASSERT_TRUE(r.hit.has_value());
    EXPECT_EQ(r.hit->kind, control::HitKind::kEdge);
    EXPECT_GE(r.hit->index, 4u);  // past the polygon's own edges
}

}  // namespace
}  // namespace ariadne::mission
