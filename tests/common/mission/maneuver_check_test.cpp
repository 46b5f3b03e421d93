// Stop-overs of the mission's leg check (mission/ManeuverCheck.hpp): a door at the end of a long
// leg, narrower than the robot plus the drift grown along the leg, is passed after a stop.
#include <gtest/gtest.h>

#include <random>

#include "control/CollisionScene.hpp"
#include "mission/ManeuverCheck.hpp"
#include "mission/MissionConfig.hpp"

namespace ariadne::mission {
namespace {

using geometry::OrientedBox;
using geometry::Pose2;

geometry::LabeledPolygon Rect(double x0, double y0, double x1, double y1) {
    geometry::LabeledPolygon p;
    p.outer.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    p.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    return p;
}

OrientedBox Wall(double x0, double y0, double x1, double y1) {
    OrientedBox b;
    b.center_xy = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
    b.half_extent = {0.5 * (x1 - x0), 0.5 * (y1 - y0)};
    b.z_max_m = 2.5;
    return b;
}

// A 12 x 4 m hall split at x = 6 by a wall with a door of `door_m` centred at y = 2.
std::shared_ptr<const control::CollisionScene> Hall(double door_m) {
    const double lo = 2.0 - 0.5 * door_m, hi = 2.0 + 0.5 * door_m;
    return std::make_shared<const control::CollisionScene>(
        std::vector<OrientedBox>{Wall(6.0, 0.0, 6.2, lo), Wall(6.0, hi, 6.2, 4.0)},
        Rect(0.0, 0.0, 12.0, 4.0));
}

TEST(StopOverConfig, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(StopOverConfig{}).empty());
    StopOverConfig c;
    c.step_m = 0.0;
    c.min_first_leg_m = -1.0;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("stop_over.step_m"), std::string::npos);
    EXPECT_NE(errors[1].find("stop_over.min_first_leg_m"), std::string::npos);
}

// The mission's drift bound grows past the door's 15 cm a side after 5 m: the leg is refused
// without a stop, and with one the robot stops short of the door, from where the rest is free.
TEST(ManeuverCheck, ALegTheDriftAloneBlocksStopsOnTheWay) {
    const MissionConfig mission;
    const auto scene = Hall(0.9);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> y(1.95, 2.05), start_x(0.8, 1.5), end_x(8.0, 9.5);
    for (int trial = 0; trial < 20; ++trial) {
        const Pose2 from{start_x(rng), y(rng), 0.0}, to{end_x(rng), y(rng), 0.0};
        const ManeuverCheck plain(scene, mission.rollout, mission.maneuver);
        EXPECT_FALSE(plain.Plan(from, to).collision_free) << "trial " << trial;
        const ManeuverCheck check(scene, mission.rollout, mission.maneuver, mission.stop_over);
        const control::Maneuver m = check.Plan(from, to);
        ASSERT_TRUE(m.collision_free) << "trial " << trial << " from " << from.x_m << "," << from.y_m << " to " << to.x_m << "," << to.y_m << ": " << m.reason;
        EXPECT_TRUE(m.stop_over);
        const Pose2 stop = m.goals.back();
        EXPECT_LT(stop.x_m, 6.0 - 0.4) << "the stop lies before the door";
        EXPECT_GT((stop.Translation() - from.Translation()).norm(),
                  mission.stop_over.min_first_leg_m);
        // The whole way is scored: the straight line from the start to the goal, up to the
        // controller's goal tolerance.
        EXPECT_GE(m.path_length_m, (to.Translation() - from.Translation()).norm() - 0.05);
        EXPECT_TRUE(plain.Plan(stop, to).collision_free) << "free from the stop, without drift";
    }
}

// A route's second leg enters the door from a point in front of it, after a first leg of
// 4 m or more: the drift gathered on the first leg alone blocks the second from its start,
// and no stop on the second leg helps. With before_a_leg the robot stops where the first leg
// ended, and the second leg is free from a scan taken there.
TEST(ManeuverCheck, ALegTheDriftBeforeItAloneBlocksStopsAtItsStart) {
    const MissionConfig mission;
    const auto scene = Hall(0.9);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> y(1.95, 2.05), start_x(0.8, 1.2), entry_x(5.2, 5.35),
        end_x(8.0, 9.5), entry_y(1.99, 2.01);
    StopOverConfig without = mission.stop_over;
    without.before_a_leg = false;
    for (int trial = 0; trial < 20; ++trial) {
        const Pose2 from{start_x(rng), y(rng), 0.0};
        const Pose2 entry{entry_x(rng), entry_y(rng), 0.0}, to{end_x(rng), entry.y_m, 0.0};
        const ManeuverCheck old(scene, mission.rollout, mission.maneuver, without);
        ASSERT_TRUE(old.Plan(from, entry).collision_free) << "trial " << trial;
        EXPECT_FALSE(old.Plan(entry, to).collision_free) << "trial " << trial;
        const ManeuverCheck check(scene, mission.rollout, mission.maneuver, mission.stop_over);
        const control::Maneuver first = check.Plan(from, entry);
        ASSERT_TRUE(first.collision_free) << "trial " << trial;
        EXPECT_FALSE(first.stop_over);
        const control::Maneuver second = check.Plan(entry, to);
        ASSERT_TRUE(second.collision_free) << "trial " << trial << ": " << second.reason;
        EXPECT_TRUE(second.stop_over);
        EXPECT_TRUE(second.goals.empty()) << "the robot scans where the first leg ended";
        EXPECT_NE(second.reason.find("before the next leg"), std::string::npos) << second.reason;
        const ManeuverCheck fresh(scene, mission.rollout, mission.maneuver);
        EXPECT_TRUE(fresh.Plan(entry, to).collision_free) << "free from a scan at the entry";
    }
}

TEST(ManeuverCheck, NoStopOverWhereTheWayIsBlockedAnywayOrFree) {
    const MissionConfig mission;
    const ManeuverCheck closed(Hall(0.5), mission.rollout, mission.maneuver, mission.stop_over);
    const control::Maneuver blocked = closed.Plan({1.0, 2.0, 0.0}, {9.0, 2.0, 0.0});
    EXPECT_FALSE(blocked.collision_free) << "a 0.5 m door is too narrow for a 0.6 m robot";
    EXPECT_FALSE(blocked.stop_over);
    const ManeuverCheck wide(Hall(2.0), mission.rollout, mission.maneuver, mission.stop_over);
    const control::Maneuver through = wide.Plan({1.0, 2.0, 0.0}, {9.0, 2.0, 0.0});
    EXPECT_TRUE(through.collision_free);
    EXPECT_FALSE(through.stop_over) << "a free leg is driven without a stop";
    EXPECT_NEAR(through.goals.back().x_m, 9.0, 1e-9);
}

}  // namespace
}  // namespace ariadne::mission
