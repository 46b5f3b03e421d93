// The Explorer's first cycle on the office world: the robot stands at the west end of the
// corridor facing east, and its first scan's 180 deg fan starts at the scanner.
#include "mission/Explorer.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "laser_sim/LaserSimulator.hpp"
#include "mission/MissionRecord.hpp"
#include "mission/SimulatedMission.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::mission {
namespace {

// The office world the tests run in, loaded once.
const world::WorldLoadResult& Office() {
    static const world::WorldLoadResult loaded =
        world::LoadWorldFile(test::SourceDir() / "deploy" / "worlds" / "office_floor.yaml");
    return loaded;
}

// A simulated mission's configuration with a single-threaded laser of `slices` slices.
SimulatedMissionConfig FastConfig(int slices) {
    SimulatedMissionConfig config;
    config.laser.geometry.slices = slices;
    config.laser.threads = 0;
    return config;
}

// Views near the start face back (the region behind the start is what is unseen): reaching
// one 2 m ahead, turned by 90 deg, on the controller's curve needs a turn at once.
planning::Reachability TurnCheck(bool turning_disc, bool turns_on_the_spot) {
    const auto& loaded = Office();
    EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config = FastConfig(128);
    config.mission.standing_turning_disc = turning_disc;
    config.mission.maneuver.turn_first = config.mission.maneuver.turn_last = turns_on_the_spot;
    // The pocket is what this checks, not the drift: with the heading's drift per metre and
    // walk the grown body touches the first fan's edge 0.56 m along the straight drive out.
    config.mission.rollout.heading_drift_per_m = 0.0;
    config.mission.rollout.heading_walk_per_sqrt_m = 0.0;
    auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
    Explorer explorer(config.mission);
    const geometry::Pose2 start = loaded.world->robot_start;
    const auto shot = laser.simulator->Simulate(start, start, 0, 0.0);
    const ScanCycleResult cycle = explorer.OnScan(shot.scan);
    EXPECT_TRUE(cycle.ok) << cycle.error;
    const geometry::Pose2 view{start.x_m + 2.0, start.y_m, 0.5 * std::numbers::pi};
    return explorer.MakeCheck(cycle.T_map_robot)(cycle.T_map_robot, view);
}

TEST(Explorer, TheRobotCanTurnWhereItStands) {
    const planning::Reachability disc = TurnCheck(true, false);
    EXPECT_TRUE(disc.collision_free) << disc.reason;
    // With only the footprint united, the rear sits in a 5 cm pocket behind the fan.
    EXPECT_FALSE(TurnCheck(false, false).collision_free);
    // Driving straight out first and turning on the spot at the view avoids the pocket.
    const planning::Reachability straight_then_turn = TurnCheck(false, true);
    EXPECT_TRUE(straight_then_turn.collision_free) << straight_then_turn.reason;
}

// A robot whose drives leave it where it stands (each failed at its start, e.g. a collision the
// map does not explain) ends the mission as "stuck" after max_stalled_drives such drives, rather
// than colliding at the same spot until max_scans; so does one whose drives move it but end
// far (> max_arrival_error_m) from the view they were sent to (stopped on the way); a drive
// that arrives resets the count.
TEST(Explorer, DrivesThatDoNotMoveTheRobotEndTheMissionAsStuck) {
    const auto& loaded = Office();
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config = FastConfig(128);
    ASSERT_EQ(config.mission.max_stalled_drives, 2);
    auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
    ASSERT_TRUE(laser.simulator);
    const geometry::Pose2 start = loaded.world->robot_start;
    // next(i, last cycle): where scan i is taken.
    using Next = std::function<geometry::Pose2(std::size_t, const ScanCycleResult*)>;
    const auto run = [&](std::size_t scans, const Next& next) {
        Explorer explorer(config.mission);
        std::vector<ScanCycleResult> cycles;
        for (std::size_t i = 0; i < scans; ++i) {
            const geometry::Pose2 pose = next(i, cycles.empty() ? nullptr : &cycles.back());
            const auto shot = laser.simulator->Simulate(pose, pose, i, 0.0);
            cycles.push_back(explorer.OnScan(shot.scan));
            EXPECT_TRUE(cycles.back().ok) << cycles.back().error;
        }
        return cycles;
    };
    const auto stalled = run(3, [&](std::size_t, const ScanCycleResult*) { return start; });
    EXPECT_FALSE(stalled[0].finished) << stalled[0].termination;
    EXPECT_FALSE(stalled[1].finished) << stalled[1].termination;  // one stalled drive: retry
    EXPECT_TRUE(stalled[2].finished);
    EXPECT_EQ(stalled[2].termination, "stuck");
    // Each drive ends 0.3 m from its start, away from its view (a tolerance of 0.25 m, so that
    // the view cannot count as reached however near it was planned).
    config.mission.max_arrival_error_m = 0.25;
    geometry::Pose2 here = start;
    const auto stopped = run(3, [&](std::size_t i, const ScanCycleResult* last) {
        if (i == 0) return here;
        const Eigen::Vector2d away =
            (here.Translation() - last->choice.T_map_view.Translation()).normalized();
        here = {here.x_m + 0.3 * away.x(), here.y_m + 0.3 * away.y(), here.yaw_rad};
        return here;
    });
    EXPECT_FALSE(stopped[1].finished) << stopped[1].termination;
    EXPECT_TRUE(stopped[2].finished);
    EXPECT_EQ(stopped[2].termination, "stuck");
    // One stalled drive, then drives that arrive at their views: the count is reset.
    config.mission.max_arrival_error_m = 1.0;
    const auto arriving = run(4, [&](std::size_t i, const ScanCycleResult* last) {
        return i < 2 ? start : last->choice.T_map_view;
    });
    EXPECT_FALSE(arriving[2].finished) << arriving[2].termination;
    EXPECT_FALSE(arriving[3].finished) << arriving[3].termination;
}

// Map only (MissionConfig::plan_views = false, ariadne-mapper --no-plan): every scan is mapped,
// nothing is planned, a robot that never moves is not "stuck", and only max_scans ends it.
TEST(Explorer, MapOnlyPlansNothingAndEndsAtTheScanLimit) {
    const auto& loaded = Office();
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config = FastConfig(128);
    config.mission.plan_views = false;
    config.mission.max_scans = 4;
    ASSERT_LT(config.mission.max_stalled_drives, 4);
    auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
    ASSERT_TRUE(laser.simulator);
    Explorer explorer(config.mission);
    const geometry::Pose2 start = loaded.world->robot_start;
    for (std::size_t i = 0; i < 4; ++i) {
        const auto shot = laser.simulator->Simulate(start, start, i, 0.0);
        const ScanCycleResult cycle = explorer.OnScan(shot.scan);
        ASSERT_TRUE(cycle.ok) << cycle.error;
        EXPECT_FALSE(cycle.planned);
        EXPECT_FALSE(cycle.choice.has_view);
        EXPECT_EQ(cycle.times.planning_ms, 0.0);
        EXPECT_GT(cycle.free_area_m2, 1.0) << "mapped";
        EXPECT_EQ(cycle.finished, i == 3) << cycle.termination;
        if (i == 3) {
            EXPECT_EQ(cycle.termination, "max_scans");
        }
        EXPECT_TRUE(MakeScanRecord(cycle, 0.0, 1.0).plan.is_null());
    }
    EXPECT_EQ(explorer.scans(), 4u);
}

// A scan whose registration fails stays out of the 2D map as it stays out of the 3D one: the
// second scan is taken in the south-east office while the odometry still says the corridor's
// west end (a guess 19 m off, with no overlap), and the map gains only the region the robot
// stands on; mapped anyway (map_unregistered_scans), it gains the office, in the wrong place.
TEST(Explorer, AScanThatDoesNotRegisterIsNotMapped) {
    const auto& loaded = Office();
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    const geometry::Pose2 start = loaded.world->robot_start;
    const geometry::Pose2 office{20.0, 3.0, 0.5 * std::numbers::pi};
    double gained_m2[2] = {0.0, 0.0};
    for (const bool mapped : {false, true}) {
        SimulatedMissionConfig config = FastConfig(128);
        config.mission.map_unregistered_scans = mapped;
        config.mission.plan_views = false;
        auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
        ASSERT_TRUE(laser.simulator);
        Explorer explorer(config.mission);
        const ScanCycleResult first =
            explorer.OnScan(laser.simulator->Simulate(start, start, 0, 0.0).scan);
        ASSERT_TRUE(first.ok) << first.error;
        const ScanCycleResult second =
            explorer.OnScan(laser.simulator->Simulate(office, start, 1, 5.0).scan);
        ASSERT_TRUE(second.ok) << second.error;
        ASSERT_FALSE(second.registration.registered) << second.registration.message;
        gained_m2[mapped] = second.free_area_m2 - first.free_area_m2;
    }
    // The standing region: the disc the robot sweeps turning, 0.55 m with the margin.
    EXPECT_LT(gained_m2[0], std::numbers::pi * 0.55 * 0.55 + 0.05);
    EXPECT_GT(gained_m2[1], 5.0);
}

// Scans 0-4 of office_floor seed 9 (their true poses): from the corridor, then from inside the
// north-west office, the last looking at the door (x 3-4 m, y 8.5 m) from 3.4 m. That scan sees
// the wall's end at the door's west jamb as a patch the wall rules cannot judge (74 returns,
// z 0.82-0.85 m) and makes an object of it whose box is grown across the door. Its returns lie
// on the seen edges the corridor scans mapped there, so it is the map's wall and stays out.
TEST(Explorer, AJambOnTheMapsWallsIsNoObject) {
    const auto& loaded = Office();
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config = FastConfig(256);
    auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
    ASSERT_TRUE(laser.simulator);
    const std::vector<geometry::Pose2> poses = {{2.0, 7.25, 0.0},
                                                {3.31, 7.35, 2.351},
                                                {3.62, 9.05, 3.059},
                                                {4.0, 9.81, -0.647},
                                                {0.96, 11.24, 0.62}};
    // The boxes reaching into the door's opening (x 3.0-4.0 m at the wall, y 8.425-8.575 m).
    const auto boxes_in_door = [](const Explorer& explorer) {
        int in_door = 0;
        for (const geometry::OrientedBox& box : explorer.objects().Boxes()) {
            // The box's reach along the wall: its extent projected on the x axis.
            const double reach_x = std::abs(std::cos(box.yaw_rad)) * box.half_extent.x() +
                                   std::abs(std::sin(box.yaw_rad)) * box.half_extent.y();
            const bool near_wall = std::abs(box.center_xy.y() - 8.5) < 0.5;
            const bool into_opening = box.center_xy.x() + reach_x > 3.05 &&
                                      box.center_xy.x() - reach_x < 3.95;
            in_door += near_wall && into_opening ? 1 : 0;
        }
        return in_door;
    };
    const auto run = [&](double tolerance_m, std::size_t& on_walls) {
        config.mission.mapped_structure.tolerance_m = tolerance_m;
        Explorer explorer(config.mission);
        on_walls = 0;
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const auto shot = laser.simulator->Simulate(poses[i], poses[i], i, 0.0);
            const ScanCycleResult cycle = explorer.OnScan(shot.scan);
            EXPECT_TRUE(cycle.ok) << cycle.error;
            on_walls += cycle.objects_on_walls;
        }
        return boxes_in_door(explorer);
    };
    std::size_t on_walls = 0;
    EXPECT_EQ(run(0.05, on_walls), 0);
    EXPECT_GE(on_walls, 1u);
    EXPECT_GE(run(-1.0, on_walls), 1) << "without the rule the jamb's box narrows the door";
    EXPECT_EQ(on_walls, 0u);
}

}  // namespace
}  // namespace ariadne::mission
