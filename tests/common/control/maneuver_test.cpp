// Maneuvers with turns on the spot (control/Maneuver.hpp) and the drift-grown clearance of the
// rollout (RolloutConfig::drift_per_m), in corridors of known width.
#include "control/Maneuver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "control/RobotSimulator.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::Pose2;
constexpr double kPi = std::numbers::pi;

geometry::LabeledPolygon Rect(double x0, double y0, double x1, double y1) {
    geometry::LabeledPolygon p;
    p.outer.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    p.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    return p;
}

// A corridor along x, 1.3 m wide: the 0.8 x 0.6 m robot turns on the spot in it (its corners
// sweep a 0.5 m radius) but cannot U-turn on the controller's curve.
const CollisionScene& Corridor() {
    static const CollisionScene scene({}, Rect(-8, -0.65, 8, 0.65));
    return scene;
}

TEST(PlanManeuver, AGoalBehindInACorridorIsReachedByTurningFirst) {
    const RolloutConfig rollout;
    const Pose2 from{0, 0, 0}, to{-3, 0, kPi};
    ASSERT_FALSE(Rollout(rollout, Corridor(), from, to).collision_free);
    const Maneuver m = PlanManeuver(rollout, ManeuverConfig{}, Corridor(), from, to);
    ASSERT_TRUE(m.collision_free) << m.reason;
    ASSERT_EQ(m.goals.size(), 2u);
    EXPECT_EQ(m.turns, 1);
    EXPECT_NEAR(m.goals[0].x_m, 0.0, 1e-12);  // turns where it stands ...
    EXPECT_NEAR(std::abs(m.goals[0].yaw_rad), kPi, 1e-12);  // ... to face the goal
    EXPECT_EQ(m.goals[1].x_m, to.x_m);
    EXPECT_NEAR(m.total_rotation_rad, kPi, 0.02);
    EXPECT_NEAR(m.path_length_m, 3.0, 0.05);
}

TEST(PlanManeuver, AViewAcrossTheCorridorIsReachedByTurningAtTheEnd) {
    const RolloutConfig rollout;
    const Pose2 from{0, 0, 0}, to{3, 0, kPi / 2};
    ASSERT_FALSE(Rollout(rollout, Corridor(), from, to).collision_free);
    const Maneuver m = PlanManeuver(rollout, ManeuverConfig{}, Corridor(), from, to);
    ASSERT_TRUE(m.collision_free) << m.reason;
    ASSERT_EQ(m.goals.size(), 2u);  // no turn at the start: it already faces the goal
    EXPECT_EQ(m.turns, 1);
    EXPECT_NEAR(m.goals[0].x_m, 3.0, 1e-12);
    EXPECT_NEAR(m.goals[0].yaw_rad, 0.0, 1e-12);
    EXPECT_EQ(m.goals[1].yaw_rad, to.yaw_rad);
}

TEST(PlanManeuver, AFreeDirectDriveStaysOneGoalAndReverseOrDisabledTurnsAreNotTried) {
    const RolloutConfig rollout;
    const Maneuver straight = PlanManeuver(rollout, {}, Corridor(), {0, 0, 0}, {4, 0, 0});
    ASSERT_TRUE(straight.collision_free);
    EXPECT_EQ(straight.goals.size(), 1u);
    EXPECT_EQ(straight.turns, 0);
    const Maneuver back =
        PlanManeuver(rollout, {}, Corridor(), {0, 0, 0}, {-3, 0, kPi}, DriveDirection::kReverse);
    EXPECT_EQ(back.turns, 0);
    ManeuverConfig off;
    off.turn_first = off.turn_last = false;
    const Maneuver none = PlanManeuver(rollout, off, Corridor(), {0, 0, 0}, {-3, 0, kPi});
    EXPECT_FALSE(none.collision_free);
    EXPECT_TRUE(none.goals.empty());
    EXPECT_NE(none.reason.find("touched"), std::string::npos) << none.reason;
}

TEST(PlanManeuver, EveryFreeManeuverIsFreeGoalByGoalFromManyRandomGoals) {
    const RolloutConfig rollout;
    const CollisionScene room({}, Rect(-3, -2, 3, 2));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-2.3, 2.3), y(-1.3, 1.3), yaw(-kPi, kPi);
    int free = 0, with_turns = 0;
    for (int i = 0; i < 60; ++i) {
        const Pose2 from{x(rng), y(rng), yaw(rng)}, to{x(rng), y(rng), yaw(rng)};
        const Maneuver m = PlanManeuver(rollout, {}, room, from, to);
        if (!m.collision_free) continue;
        ++free;
        with_turns += m.turns > 0;
        ASSERT_FALSE(m.goals.empty());
        EXPECT_EQ(m.goals.back().x_m, to.x_m);
        EXPECT_EQ(m.goals.back().yaw_rad, to.yaw_rad);
        Pose2 at = from;
        for (const Pose2& g : m.goals) {  // what the robot will be sent, goal by goal
            EXPECT_TRUE(Rollout(rollout, room, at, g).collision_free);
            at = g;
        }
    }
    EXPECT_GT(free, 20);
    EXPECT_GT(with_turns, 0);
}

TEST(PlanManeuver, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(ManeuverConfig{}).empty());
    ManeuverConfig c;
    c.min_turn_rad = -1.0;
    ASSERT_EQ(Validate(c).size(), 1u);
    EXPECT_NE(Validate(c)[0].find("min_turn_rad"), std::string::npos);
}

TEST(RolloutDrift, TheClearanceGrowsWithTheDistanceAndTheTurnsDriven) {
    // 0.6 m wide robot in a 0.74 m corridor: 7 cm each side, 3 cm of clearance asked.
    const CollisionScene narrow({}, Rect(-1, -0.37, 9, 0.37));
    RolloutConfig rollout;
    rollout.clearance_m = 0.03;
    ASSERT_TRUE(Rollout(rollout, narrow, {0, 0, 0}, {7, 0, 0}).collision_free);
    rollout.drift_per_m = 0.01;  // 1 cm per metre: 6 cm after 6 m, more than is left
    const RolloutResult drifting = Rollout(rollout, narrow, {0, 0, 0}, {7, 0, 0});
    ASSERT_FALSE(drifting.collision_free);
    ASSERT_TRUE(drifting.hit.has_value());
    // 7 cm - 3 cm - half the 2 cm sweep step = 3 cm of drift margin: after about 3 m.
    EXPECT_NEAR(drifting.hit->distance_m, 3.0, 0.1);
    EXPECT_TRUE(Rollout(rollout, narrow, {0, 0, 0}, {2.5, 0, 0}).collision_free);
    // A heading error of 1 % per radian turned adds that angle per metre afterwards.
    RolloutConfig turning;
    turning.heading_drift_per_rad = 0.01;
    const CollisionScene open({}, Rect(-5, -5, 5, 5));
    const RolloutResult turn = Rollout(turning, open, {0, 0, 0}, {0, 0, kPi / 2});
    ASSERT_TRUE(turn.collision_free);
    EXPECT_NEAR(turn.drift.heading_rad, 0.01 * kPi / 2, 1e-3);
    EXPECT_NEAR(turn.drift.margin_m, 0.0, 1e-12);  // turning on the spot moves nothing
    const RolloutResult after = Rollout(turning, open, {0, 0, kPi / 2}, {0, 3, kPi / 2},
                                        DriveDirection::kForward, turn.drift);
    EXPECT_NEAR(after.drift.margin_m, 0.01 * kPi / 2 * 3.0, 2e-3);
}

TEST(RolloutDrift, TheHeadingErrorAlsoGrowsWithTheDistanceDriven) {
    // Along a straight drive of s metres the heading error is a s + w sqrt(s), so the clearance
    // grows by a s^2 / 2 + (2/3) w s^1.5. The 0.74 m corridor leaves 3 cm of drift margin
    // (7 cm - 3 cm - half the 2 cm sweep step).
    const CollisionScene narrow({}, Rect(-1, -0.37, 9, 0.37));
    RolloutConfig rollout;
    rollout.clearance_m = 0.03;
    ASSERT_TRUE(Rollout(rollout, narrow, {0, 0, 0}, {7, 0, 0}).collision_free);
    RolloutConfig systematic = rollout;
    systematic.heading_drift_per_m = 0.01;  // 0.005 s^2 = 0.03: s = sqrt(6) = 2.45 m
    const RolloutResult a = Rollout(systematic, narrow, {0, 0, 0}, {7, 0, 0});
    ASSERT_TRUE(a.hit.has_value());
    EXPECT_NEAR(a.hit->distance_m, std::sqrt(6.0), 0.05);
    const RolloutResult a2 = Rollout(systematic, narrow, {0, 0, 0}, {2.0, 0, 0});
    ASSERT_TRUE(a2.collision_free);
    EXPECT_NEAR(a2.drift.heading_rad, 0.02, 1e-3);
    EXPECT_NEAR(a2.drift.margin_m, 0.005 * 4.0, 1e-3);
    EXPECT_NEAR(a2.drift.distance_m, 2.0, 1e-2);
    RolloutConfig walk = rollout;
    walk.heading_walk_per_sqrt_m = 0.03;  // 0.02 s^1.5 = 0.03: s = 1.5^(2/3) = 1.31 m
    const RolloutResult w = Rollout(walk, narrow, {0, 0, 0}, {7, 0, 0});
    ASSERT_TRUE(w.hit.has_value());
    EXPECT_NEAR(w.hit->distance_m, std::pow(1.5, 2.0 / 3.0), 0.05);
    // Carried from goal to goal: the second metre adds w (sqrt(2) - 1), not w again.
    const CollisionScene open({}, Rect(-5, -5, 5, 5));
    const RolloutResult first = Rollout(walk, open, {0, 0, 0}, {1, 0, 0});
    const RolloutResult second =
        Rollout(walk, open, {1, 0, 0}, {2, 0, 0}, DriveDirection::kForward, first.drift);
    ASSERT_TRUE(second.collision_free) << second.reason;
    EXPECT_NEAR(second.drift.heading_rad, 0.03 * std::sqrt(2.0), 2e-3);
    EXPECT_NEAR(second.drift.margin_m, 0.02 * std::pow(2.0, 1.5), 2e-3);
}

// The drift terms taken from an odometry error model (RobotSimulator's defaults: wheel radii
// +-0.1 %, wheel base 1 %, slip 0.5 cm per sqrt(m), wheel base 0.5 m) bound how far the simulated
// robot strays sideways from its odometry: 200 seeded straight drives of 4 m, checked every
// metre. Measured (2000 drives): 1-4 % stray farther; with drift_per_m alone 23-58 %.
TEST(RolloutDrift, TermsFromTheOdometryErrorModelBoundTheSimulatedSidewaysError) {
    const RobotSimConfig sim;
    const OdometryErrorModel& e = sim.odometry_error;
    RolloutConfig rollout;
    rollout.drift_per_m = 0.01;
    rollout.heading_drift_per_rad = std::abs(e.wheel_base_error);
    rollout.heading_drift_per_m =
        std::abs(e.wheel_radius_error_left - e.wheel_radius_error_right) / sim.wheel_base_m;
    rollout.heading_walk_per_sqrt_m = std::sqrt(2.0) * e.slip_sigma_sqrt_m / sim.wheel_base_m;
    RolloutConfig scale_only;
    scale_only.drift_per_m = rollout.drift_per_m;
    const CollisionScene open({}, Rect(-2, -5, 10, 5));
    constexpr int kRuns = 200, kMetres = 4;
    std::vector<double> margin(kMetres + 1), scale_margin(kMetres + 1);
    for (int m = 1; m <= kMetres; ++m) {
        const Pose2 goal{static_cast<double>(m), 0, 0};
        const RolloutResult r = Rollout(rollout, open, {0, 0, 0}, goal);
        ASSERT_TRUE(r.collision_free) << r.reason;
        margin[m] = r.drift.margin_m;
        scale_margin[m] = Rollout(scale_only, open, {0, 0, 0}, goal).drift.margin_m;
    }
    std::vector<int> exceeded(kMetres + 1, 0), scale_exceeded(kMetres + 1, 0);
    for (int seed = 1; seed <= kRuns; ++seed) {
        RobotSimConfig config;
        config.seed = static_cast<std::uint64_t>(seed);
        RobotSimulator robot(config, {0, 0, 0});
        robot.SetCommand({0.5, 0.0});
        for (int m = 1; m <= kMetres; ++m) {
            robot.Advance(2.0);  // 1 m at 0.5 m/s
            const Pose2& t = robot.TruePose();
            const Pose2& o = robot.OdometryPose();
            const double sideways = std::abs(-std::sin(o.yaw_rad) * (t.x_m - o.x_m) +
                                             std::cos(o.yaw_rad) * (t.y_m - o.y_m));
            if (sideways > margin[m]) ++exceeded[m];
            if (sideways > scale_margin[m]) ++scale_exceeded[m];
        }
    }
    for (int m = 1; m <= kMetres; ++m) {
        // One sigma of the heading walk, integrated as a bound: 10 % allowed for 200 drives.
        EXPECT_LE(exceeded[m], kRuns / 10) << "after " << m << " m (grown by " << margin[m] << ")";
        // 1 cm per metre alone is no bound: a fifth of the drives and more stray farther.
        EXPECT_GT(scale_exceeded[m], kRuns / 5) << "after " << m << " m";
    }
}

}  // namespace
}  // namespace ariadne::control
