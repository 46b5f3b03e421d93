// The standing region and the driven route as free floor (mission/StandingRegion.hpp).
#include "mission/StandingRegion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/Polygon2.hpp"
#include "mission/ObjectMap.hpp"

namespace ariadne::mission {
namespace {

TEST(PointsAlong, KeepTheVerticesAndNoGapWiderThanTheStepFromManyRandomRoutes) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (int round = 0; round < 100; ++round) {
        std::vector<Eigen::Vector2d> route;
        for (int i = 0; i < 1 + round % 6; ++i) route.push_back({u(rng), u(rng)});
        const std::vector<Eigen::Vector2d> points = PointsAlong(route, 0.2);
        ASSERT_FALSE(points.empty());
        EXPECT_EQ(points.front(), route.front());
        EXPECT_EQ(points.back(), route.back());
        for (std::size_t i = 0; i + 1 < points.size(); ++i) {
            EXPECT_LE((points[i + 1] - points[i]).norm(), 0.2 + 1e-12);
        }
        for (const Eigen::Vector2d& v : route) {  // every vertex is one of the points
            double nearest = 1e9;
            for (const Eigen::Vector2d& p : points) nearest = std::min(nearest, (p - v).norm());
            EXPECT_LT(nearest, 1e-12);
        }
    }
    EXPECT_TRUE(PointsAlong({}, 0.2).empty());
    EXPECT_EQ(PointsAlong({{1, 2}}, 0.2).size(), 1u);
    EXPECT_EQ(PointsAlong({{0, 0}, {1, 0}}, 0.2).size(), 6u);  // 0, 0.2, ..., 1
}

// A jamb's box grown 0.3 m into a 1 m door the robot then drove through (discs of 0.27 m every
// 0.2 m along its route through the door's middle): the box is cut back to 0.27 m from the
// route, its measured returns (the jamb's face) kept.
TEST(PointsAlong, DiscsAlongADrivenRouteCutAJambBoxOutOfTheDoor) {
    geometry::OrientedBox bound;  // jamb at x 2.8 .. 3.0 (the door's west side at x = 3.0) ...
    bound.center_xy = {3.05, 8.5};
    bound.half_extent = {0.25, 0.1};  // ... grown to x = 3.3
    bound.z_max_m = 0.9;
    geometry::OrientedBox face = bound;  // the returns: the jamb's end face
    face.center_xy = {2.95, 8.5};
    face.half_extent = {0.05, 0.1};
    ObjectMap map;
    map.AddScanObjects({{bound, face, {}, false}});
    for (const Eigen::Vector2d& p : PointsAlong({{3.5, 7.0}, {3.5, 10.0}}, 0.2)) {
        map.AddFreeDisc(p, 0.27);
    }
    const geometry::OrientedBox& box = map.objects()[0].box;
    EXPECT_NEAR(box.center_xy.x() + box.half_extent.x(), 3.5 - 0.27, 1e-9);
    EXPECT_NEAR(box.center_xy.x() - box.half_extent.x(), 2.8, 1e-9);
}

// The farthest vertex of the polygons from `centre`, m.
double Reach(const std::vector<geometry::LabeledPolygon>& region, const Eigen::Vector2d& centre) {
    double reach = 0.0;
    for (const auto& polygon : region) {
        for (const Eigen::Vector2d& v : polygon.outer.vertices)
            reach = std::max(reach, (v - centre).norm());
    }
    return reach;
}

TEST(StandingRegion, TheTurningDiscStopsShortOfTheScansNearestReturn) {
    const control::RobotFootprint f;  // 0.8 x 0.6 m
    const double margin = 0.05, turning = TurningRadius(f, margin);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> xy(-3.0, 3.0), yaw(-3.14, 3.14), range(0.2, 1.5);
    for (int round = 0; round < 100; ++round) {
        const geometry::Pose2 T_map_robot{xy(rng), xy(rng), yaw(rng)};
        const Eigen::Vector2d centre = T_map_robot.Translation();
        // A jamb at a random distance and bearing: two returns in the robot's height band,
        // one on the floor nearer still, one above the robot.
        const double d = range(rng), bearing = yaw(rng);
        const Eigen::Vector2d dir(std::cos(bearing), std::sin(bearing));
        geometry::PointCloud cloud;
        cloud.points = {{centre.x() + d * dir.x(), centre.y() + d * dir.y(), 0.5},
                        {centre.x() + (d + 0.3) * dir.x(), centre.y() + (d + 0.3) * dir.y(), 0.8},
                        {centre.x() + 0.1 * dir.x(), centre.y() + 0.1 * dir.y(), 0.01},
                        {centre.x() - 0.1 * dir.x(), centre.y() - 0.1 * dir.y(), 1.5}};
        const double nearest = NearestInBand(cloud, centre, 0.05, 0.9);
        ASSERT_NEAR(nearest, d, 1e-9) << "the floor return and the one above do not count";
        const auto region = StandingRegion(f, T_map_robot, margin, nearest);
        if (d - margin >= turning) {
            ASSERT_EQ(region.size(), 1u);
            EXPECT_NEAR(Reach(region, centre), turning / std::cos(std::numbers::pi / 16), 1e-9);
            continue;
        }
        // The footprint always, and a disc no farther than the return less the margin.
        const auto footprint = StandingFootprint(f, T_map_robot, margin);
        ASSERT_GE(region.size(), 1u);
        EXPECT_EQ(region[0].outer.vertices, footprint.outer.vertices);
        if (region.size() == 2) {
            EXPECT_LE(Reach({region[1]}, centre), d - margin + 1e-9);
        }
        EXPECT_EQ(region.size() == 2, d > margin);
    }
    const geometry::PointCloud none;
    EXPECT_TRUE(std::isinf(NearestInBand(none, Eigen::Vector2d::Zero(), 0.05, 0.9)));
}

}  // namespace
}  // namespace ariadne::mission
