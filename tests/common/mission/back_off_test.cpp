// Backing out (mission/BackOff.hpp): trapped robots back up out of what they touch, cornered
// ones make room; nothing behind the robot is ever driven into.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/CollisionScene.hpp"
#include "geometry/Angles.hpp"
#include "mission/BackOff.hpp"

namespace ariadne::mission {
namespace {

using geometry::OrientedBox;
using geometry::Pose2;

OrientedBox Box(double cx, double cy, double sx, double sy, double yaw_rad = 0.0) {
    OrientedBox b;
    b.center_xy = {cx, cy};
    b.half_extent = {0.5 * sx, 0.5 * sy};
    b.yaw_rad = yaw_rad;
    b.z_min_m = 0.0;
    b.z_max_m = 1.0;
    return b;
}

geometry::LabeledPolygon Room(double half_m) {
    geometry::LabeledPolygon p;
    p.outer.vertices = {{-half_m, -half_m}, {half_m, -half_m}, {half_m, half_m}, {-half_m, half_m}};
    p.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    return p;
}

// The box in front of a robot at `robot`, reaching depth_m into its nose.
OrientedBox InFrontOf(const Pose2& robot, double depth_m) {
    const Eigen::Vector2d c = geometry::TransformPoint(robot, Eigen::Vector2d(0.5 - depth_m, 0.0));
    return Box(c.x(), c.y(), 0.2, 0.5, robot.yaw_rad);
}

TEST(BackOffConfig, DefaultsValidAndBadFieldsNamed) {
    EXPECT_TRUE(Validate(BackOffConfig{}).empty());
    BackOffConfig c;
    c.distances_m = {0.8, -0.1, std::nan("")};
    c.max_in_a_row = -1;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_NE(errors[0].find("distances_m[1]"), std::string::npos) << errors[0];
    EXPECT_NE(errors[1].find("distances_m[2]"), std::string::npos) << errors[1];
    EXPECT_NE(errors[2].find("max_in_a_row"), std::string::npos) << errors[2];
}

// Seeded poses and headings, a box 1-3 cm into the nose: the first back-up (0.8 m) is taken,
// and it lies straight behind the robot.
TEST(BackOff, ATrappedRobotBacksUpStraightOut) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> xy(-2.0, 2.0), yaw(-3.14, 3.14), depth(0.01, 0.03);
    const control::RolloutConfig rollout;
    for (int i = 0; i < 30; ++i) {
        const Pose2 robot{xy(rng), xy(rng), yaw(rng)};
        const control::CollisionScene scene({InFrontOf(robot, depth(rng))}, Room(5.0));
        const BackOffPlan plan = PlanBackOff(BackOffConfig{}, rollout, scene, robot);
        EXPECT_TRUE(plan.trapped) << i;
        ASSERT_TRUE(plan.T_map_goal.has_value()) << i << ": " << plan.reason;
        EXPECT_DOUBLE_EQ(plan.distance_m, 0.8);
        const Pose2 rel = geometry::Compose(geometry::Inverse(robot), *plan.T_map_goal);
        EXPECT_NEAR(rel.x_m, -0.8, 1e-9);
        EXPECT_NEAR(rel.y_m, 0.0, 1e-9);
        EXPECT_NEAR(rel.yaw_rad, 0.0, 1e-9);
    }
}

// A wall 0.75 m behind the robot's rear: the 0.8 m back-up would touch it, 0.4 m does not.
TEST(BackOff, AnObstacleBehindShortensTheBackUpOrForbidsIt) {
    const Pose2 robot{0.0, 0.0, geometry::DegToRad(30.0)};
    const Eigen::Vector2d behind = geometry::TransformPoint(robot, Eigen::Vector2d(-1.25, 0.0));
    const OrientedBox wall = Box(behind.x(), behind.y(), 0.2, 2.0, robot.yaw_rad);
    const control::RolloutConfig rollout;
    const control::CollisionScene scene({InFrontOf(robot, 0.02), wall}, Room(5.0));
    const BackOffPlan shorter = PlanBackOff(BackOffConfig{}, rollout, scene, robot);
    ASSERT_TRUE(shorter.T_map_goal.has_value()) << shorter.reason;
    EXPECT_DOUBLE_EQ(shorter.distance_m, 0.4);
    BackOffConfig long_only;
    long_only.distances_m = {0.8};
    const BackOffPlan none = PlanBackOff(long_only, rollout, scene, robot);
    EXPECT_TRUE(none.trapped);
    EXPECT_FALSE(none.T_map_goal.has_value());
    EXPECT_NE(none.reason.find("no back-up is free"), std::string::npos) << none.reason;
    EXPECT_NE(none.reason.find("box 1"), std::string::npos) << none.reason;
}

// Touching nothing: a cornered robot backs up only where that is asked for.
TEST(BackOff, AFreeRobotBacksUpOnlyWhenCorneredBackOffsAreOn) {
    const Pose2 robot{1.0, -1.0, geometry::DegToRad(-100.0)};
    const control::RolloutConfig rollout;
    const control::CollisionScene scene({InFrontOf(robot, -0.2)}, Room(5.0));
    BackOffConfig trapped_only;
    trapped_only.also_when_not_trapped = false;
    const BackOffPlan not_trapped = PlanBackOff(trapped_only, rollout, scene, robot);
    EXPECT_FALSE(not_trapped.trapped);
    EXPECT_FALSE(not_trapped.T_map_goal.has_value());
    const BackOffPlan cornered = PlanBackOff(BackOffConfig{}, rollout, scene, robot);
    EXPECT_FALSE(cornered.trapped);
    ASSERT_TRUE(cornered.T_map_goal.has_value()) << cornered.reason;
    BackOffConfig off;
    off.distances_m.clear();
    EXPECT_FALSE(PlanBackOff(off, rollout, scene, robot).T_map_goal.has_value());
}

}  // namespace
}  // namespace ariadne::mission
