// Maneuvers with turns on the spot (control/Maneuver.hpp) and the drift-grown clearance of the
// rollout (RolloutConfig::drift_per_m), in corridors of known width.
#include "control/Maneuver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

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

}  // namespace
}  // namespace ariadne::control
