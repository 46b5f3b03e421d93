// The whole mission in one process on the small shipped world: scanner and drive simulated
// (with odometry error), the Explorer as the mapper. Asserts what the issue asks of every world.
#include "mission/SimulatedMission.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mission/OutputWriters.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::mission {
namespace {

TEST(SimulatedMission, SmallRoomIsCoveredWithoutCollisionAndWritesEveryOutput) {
    const auto loaded =
        world::LoadWorldFile(test::SourceDir() / "deploy" / "worlds" / "small_room.yaml");
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    SimulatedMissionConfig config;
    config.laser.geometry.slices = 128;  // keeps the test short; castle_hall runs at 256
    config.laser.threads = 0;
    config.mission.max_scans = 25;
    const std::filesystem::path out = test::BinaryDir() / "test-output" / "mission_small_room";
    std::filesystem::remove_all(out);
    ASSERT_EQ(PrepareOutputDir(out), "");
    std::vector<std::string> errors;
    const MissionRecord record =
        RunSimulatedMission(*loaded.world, config, out, {}, {}, &errors);
    EXPECT_TRUE(errors.empty()) << errors.front();
    EXPECT_NE(record.terminated, "max_scans");
    EXPECT_EQ(record.collisions, 0U);
    ASSERT_TRUE(record.map_free_area_coverage);
    EXPECT_GE(*record.map_free_area_coverage, 0.90);
    const auto ate = ComputeAte(record.scans);
    ASSERT_TRUE(ate);
    EXPECT_LE(ate->translation_m, 0.05);

    std::ifstream in(out / "report.json");
    const nlohmann::json report = nlohmann::json::parse(in);
    EXPECT_TRUE(CheckReportSchema(report).empty());
    for (const char* f : {"cloud.ply", "map.geojson", "map.png", "trajectory.csv",
                          "scans/scan000.3d", "scans/scan000.pose", "scans/scan000.frames",
                          "images/scan000.png"}) {
        EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    }
}

}  // namespace
}  // namespace ariadne::mission
