// The Explorer's first cycle on the office world: the robot stands at the west end of the
// corridor facing east, and its first scan's 180 deg fan starts at the scanner.
#include "mission/Explorer.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "laser_sim/LaserSimulator.hpp"
#include "mission/SimulatedMission.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::mission {
namespace {

// Views near the start face back (the region behind the start is what is unseen): reaching
// one 2 m ahead, turned by 90 deg, needs a turn at once.
planning::Reachability TurnCheck(bool turning_disc) {
    const auto loaded =
        world::LoadWorldFile(test::SourceDir() / "deploy" / "worlds" / "office_floor.yaml");
    EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config;
    config.laser.geometry.slices = 128;
    config.laser.threads = 0;
    config.mission.standing_turning_disc = turning_disc;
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
    const planning::Reachability disc = TurnCheck(true);
    EXPECT_TRUE(disc.collision_free) << disc.reason;
    // With only the footprint united, the rear sits in a 5 cm pocket behind the fan.
    EXPECT_FALSE(TurnCheck(false).collision_free);
}

// A robot whose drives leave it where it stands (each failed at its start, e.g. a collision the
// map does not explain) ends the mission as "stuck" after max_stalled_drives such drives, rather
// than colliding at the same spot until max_scans; a drive that moves resets the count.
TEST(Explorer, DrivesThatDoNotMoveTheRobotEndTheMissionAsStuck) {
    const auto loaded =
        world::LoadWorldFile(test::SourceDir() / "deploy" / "worlds" / "office_floor.yaml");
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config;
    config.laser.geometry.slices = 128;
    config.laser.threads = 0;
    ASSERT_EQ(config.mission.max_stalled_drives, 2);
    auto laser = laser_sim::LaserSimulator::Create(*loaded.world, config.laser);
    ASSERT_TRUE(laser.simulator);
    const geometry::Pose2 start = loaded.world->robot_start;
    const geometry::Pose2 moved{start.x_m + 0.3, start.y_m, start.yaw_rad};
    const auto run = [&](const std::vector<geometry::Pose2>& poses) {
        Explorer explorer(config.mission);
        std::vector<ScanCycleResult> cycles;
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const auto shot = laser.simulator->Simulate(poses[i], poses[i], i, 0.0);
            cycles.push_back(explorer.OnScan(shot.scan));
            EXPECT_TRUE(cycles.back().ok) << cycles.back().error;
        }
        return cycles;
    };
    const auto stalled = run({start, start, start});
    EXPECT_FALSE(stalled[0].finished) << stalled[0].termination;
    EXPECT_FALSE(stalled[1].finished) << stalled[1].termination;  // one stalled drive: retry
    EXPECT_TRUE(stalled[2].finished);
    EXPECT_EQ(stalled[2].termination, "stuck");
    const auto moving = run({start, start, moved, moved});
    EXPECT_FALSE(moving[2].finished) << moving[2].termination;
    EXPECT_FALSE(moving[3].finished) << moving[3].termination;
}

}  // namespace
}  // namespace ariadne::mission
