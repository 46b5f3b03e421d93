// ATE of trajectories with known offsets; collisions of the true trajectory swept through a box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "EvaluationFixtures.hpp"
#include "evaluation/TrajectoryMetrics.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::evaluation::test {
namespace {

TEST(Ate, KnownOffsetGivesItsLength) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<PosePair> pairs;
    for (int i = 0; i < 20; ++i) {
        const geometry::Pose2 truth{u(rng), u(rng), geometry::WrapToPi(u(rng))};
        pairs.push_back({{truth.x_m + 0.03, truth.y_m - 0.04,
                          geometry::WrapToPi(truth.yaw_rad + geometry::DegToRad(2.0))},
                         truth});
    }
    const AteResult a = ComputeAte(pairs);
    EXPECT_EQ(a.poses, 20u);
    EXPECT_NEAR(a.translation_m, 0.05, 1e-12);
    EXPECT_NEAR(a.rotation_deg, 2.0, 1e-9);
    EXPECT_NEAR(a.max_translation_m, 0.05, 1e-12);
}

TEST(Ate, RmsOverMixedErrorsAndWrappedHeadings) {
    const std::vector<PosePair> pairs = {
        {{0.0, 0.0, geometry::DegToRad(179.0)}, {0.0, 0.0, geometry::DegToRad(-179.0)}},
        {{1.1, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
    const AteResult a = ComputeAte(pairs);
    EXPECT_NEAR(a.translation_m, std::sqrt(0.01 / 2.0), 1e-12);
    EXPECT_NEAR(a.rotation_deg, std::sqrt(4.0 / 2.0), 1e-9);  // 2 deg across +-180, not 358
    EXPECT_NEAR(a.max_rotation_deg, 2.0, 1e-9);
    EXPECT_EQ(ComputeAte({}).poses, 0u);
}

std::vector<TrajectoryRow> Line(double x0, double x1, double y, double yaw, int rows) {
    std::vector<TrajectoryRow> t;
    for (int i = 0; i < rows; ++i) {
        const double f = rows == 1 ? 0.0 : static_cast<double>(i) / (rows - 1);
        TrajectoryRow row;
        row.stamp_s = 10.0 * f;
        row.T_world_robot = {x0 + f * (x1 - x0), y, yaw};
        row.T_map_robot = row.T_odom_robot = row.T_world_robot;
        t.push_back(row);
    }
    return t;
}

class Sweep : public ::testing::Test {
  protected:
    // A 1 x 1 x 1 m crate at (5, 4) and a standing table whose 1.05 m top clears the robot.
    world::World world_ = LoadOrDie(TwoRoomWorld(
        "  - box: {name: crate, center: [5, 4, 0.5], size: [1, 1, 1]}\n"
        "  - table: {name: high_table, center: [5, 6.5], size: [1.6, 1.4], height: 1.05,\n"
        "            top_thickness: 0.04, leg_radius: 0.03, leg_inset: 0.05, yaw: 0}\n"));
};

TEST_F(Sweep, DrivingThroughTheCrateIsOneCollision) {
    const CollisionSweepResult r = SweepCollisions(world_, Line(2.0, 8.0, 4.0, 0.0, 61));
    ASSERT_EQ(r.collisions.size(), 1u);
    EXPECT_EQ(r.collisions[0].object_name, "crate");
    // Contact begins when the front (x + 0.4) reaches the crate's face at 4.5: x = 4.1, t = 3.5 s.
    EXPECT_NEAR(r.collisions[0].T_world_robot.x_m, 4.1, 0.021);
    EXPECT_NEAR(r.collisions[0].stamp_s, 3.5, 0.05);
    EXPECT_NEAR(r.collisions[0].duration_s, 1.8 / 0.6, 0.05);  // until the back leaves x = 5.5
}

TEST_F(Sweep, ContactBetweenTwoClearRowsIsFoundByInterpolation) {
    // Rows only at x = 3 and x = 7, both clear; the crate lies between them.
    const CollisionSweepResult r = SweepCollisions(world_, Line(3.0, 7.0, 4.0, 0.0, 2));
    ASSERT_EQ(r.collisions.size(), 1u);
    EXPECT_EQ(r.collisions[0].object_name, "crate");
    EXPECT_GE(r.poses_checked, 200u);  // 4 m in 2 cm steps
}

TEST_F(Sweep, PassingBesideTheCrateAndUnderTheTableTopIsClear) {
    // y = 5.0: the body's side (y - 0.3 = 4.7) keeps 0.2 m from the crate (y <= 4.5); turning on
    // the spot there sweeps a 0.5 m radius, still clear.
    std::vector<TrajectoryRow> t = Line(2.0, 8.0, 5.0, 0.0, 31);
    TrajectoryRow turn = t.back();
    turn.stamp_s += 5.0;
    turn.T_world_robot.yaw_rad = geometry::DegToRad(90.0);
    t.push_back(turn);
    EXPECT_TRUE(SweepCollisions(world_, t).collisions.empty());
    // Under the table top (legs at x 4.25 and 5.75, y 5.85 and 7.15): the body spans y 6.2..6.8.
    EXPECT_TRUE(SweepCollisions(world_, Line(4.6, 5.4, 6.5, 0.0, 5)).collisions.empty());
}

TEST_F(Sweep, ThereAndBackAreTwoCollisions) {
    std::vector<TrajectoryRow> t = Line(2.0, 8.0, 4.0, 0.0, 31);
    std::vector<TrajectoryRow> back = Line(8.0, 2.0, 4.0, 0.0, 31);
    for (TrajectoryRow& row : back) {
        row.stamp_s += 20.0;
        t.push_back(row);
    }
    EXPECT_EQ(SweepCollisions(world_, t).collisions.size(), 2u);
}

}  // namespace
}  // namespace ariadne::evaluation::test
