// The mission as three real processes over DDS on loopback: ariadne-sensor, ariadne-motor and
// ariadne-mapper on one test-leased domain, small_room at 181x128, time scale 0.
//  - through `ariadne explore` (the user's path): coverage, zero collisions, report schema;
//  - a component killed mid-run: the mapper stops the robot, writes what it has, exits 1 naming it.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "mission/MissionRecord.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

std::filesystem::path FreshDir(const std::string& name) {
    const auto dir = BinaryDir() / "test-data" / CurrentTestName() / name;
    std::filesystem::remove_all(dir);
    return dir;
}

nlohmann::json ReadReport(const std::filesystem::path& out) {
    std::ifstream in(out / "report.json");
    return nlohmann::json::parse(in, nullptr, false);
}

std::size_t CountLines(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
}

// The in-process run of the same command (seed 1, small_room, 181x128) covers 0.925 of the true
// free space (measured 2026-12-13; so does the three-process run); the bar for every
// shipped world is 0.90.
constexpr double kMinCoverage = 0.90;

TEST(MissionLoopback, SmallRoomExploredAsThreeProcessesThroughExplore) {
    DomainLease domain(CurrentTestName());
    const auto out = FreshDir("run");
    Process explore(ProcessSpec{"explore",
                                BinaryDir() / "bin" / "ariadne",
                                {"--domain", std::to_string(domain.id()), "explore", "--world",
                                 "small_room", "--out", out.string(), "--resolution", "181x128",
                                 "--time-scale", "0", "--seed", "1", "--max-scans", "15"},
                                {},
                                TestLogDir()});
    ASSERT_EQ(explore.WaitForExit(150s), 0) << explore.Describe();
    EXPECT_NE(explore.Stdout().find("progress scan=1 "), std::string::npos) << explore.Describe();
    EXPECT_NE(explore.Stdout().find("done scans="), std::string::npos) << explore.Describe();

    const nlohmann::json report = ReadReport(out);
    ASSERT_FALSE(report.is_discarded()) << explore.Describe();
    const auto problems = mission::CheckReportSchema(report);
    EXPECT_TRUE(problems.empty()) << problems.front();
    const nlohmann::json& s = report["summary"];
    for (const char* key : {"scans", "path_length_m", "rotation_rad", "collisions", "terminated",
                            "coverage_area", "coverage_surface", "ate_translation_m",
                            "ate_rotation_deg", "wall_time_s", "sim_time_s",
                            "map_free_area_coverage"}) {
        EXPECT_TRUE(s.contains(key)) << key;
    }
    const std::size_t scans = s["scans"].get<std::size_t>();
    ASSERT_GE(scans, 2u);
    EXPECT_EQ(report["scans"].size(), scans);
    EXPECT_EQ(s["collisions"].get<int>(), 0);
    EXPECT_EQ(report["world"], "small_room");
    const std::string terminated = s["terminated"];
    EXPECT_TRUE(terminated == "no_unseen_edges" || terminated == "gain_below_threshold" ||
                terminated == "no_reachable_view" || terminated == "max_scans")
        << terminated;
    ASSERT_TRUE(s["map_free_area_coverage"].is_number()) << s.dump();
    EXPECT_GE(s["map_free_area_coverage"].get<double>(), kMinCoverage);
    EXPECT_GT(s["path_length_m"].get<double>(), 1.0);
    ASSERT_TRUE(s["ate_translation_m"].is_number());
    EXPECT_LT(s["ate_translation_m"].get<double>(), 0.10);
    std::size_t registered = 0;  // scans after the first that ICP registered into the map
    for (std::size_t i = 0; i < scans; ++i) {
        const nlohmann::json& row = report["scans"][i];
        EXPECT_EQ(row["index"].get<std::size_t>(), i);
        EXPECT_TRUE(row["true_pose"].is_object()) << i;  // ground truth came over DDS
        if (i > 0 && row["icp"]["registered"].get<bool>()) ++registered;
        if (i + 1 < scans) {
            EXPECT_TRUE(row["drive"]["attempted"].get<bool>()) << i;
            EXPECT_GT(row["drive"]["goals"].get<int>(), 0) << i;
        }
        char name[32];
        std::snprintf(name, sizeof(name), "scan%03zu", i);
        EXPECT_TRUE(std::filesystem::exists(out / "scans" / (std::string(name) + ".3d"))) << name;
        EXPECT_TRUE(std::filesystem::exists(out / "scans" / (std::string(name) + ".frames")));
        EXPECT_TRUE(std::filesystem::exists(out / "images" / (std::string(name) + ".png")));
    }
    // Not every scan: the in-process run of the same seed leaves scan 1 unregistered too (poor
    // overlap, a property of the core, not of the transport).
    EXPECT_GE(registered, 1u);
    for (const char* file : {"cloud.ply", "map.geojson", "map.png", "trajectory.csv"}) {
        EXPECT_GT(std::filesystem::file_size(out / file), 100u) << file;
    }
    EXPECT_GT(CountLines(out / "trajectory.csv"), 10u);
    for (const char* log : {"sensor.log", "motor.log", "mapper.log"}) {
        EXPECT_TRUE(std::filesystem::exists(out / "logs" / log)) << log;
    }
}

// Starts sensor, motor and mapper by hand, kills `victim` once the mapper has planned its first
// drive, and checks how the mapper ends.
void KillMidRun(const std::string& victim, const std::string& lost_kind) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const auto out = FreshDir("run");
    const std::vector<std::string> dds = {"--domain", std::to_string(domain.id())};
    auto args = [&](std::vector<std::string> a) {
        a.insert(a.end(), dds.begin(), dds.end());
        return a;
    };
    Process sensor(ProcessSpec{"sensor", BinaryDir() / "bin" / "ariadne-sensor",
                               args({"--backend", "sim", "--world", "small_room", "--time-scale", "0"}),
                               {}, logs});
    // The motor at sim speed x1: the drive lasts seconds, so the kill lands while it drives.
    Process motor(ProcessSpec{"motor", BinaryDir() / "bin" / "ariadne-motor",
                              args({"--backend", "sim", "--world", "small_room", "--time-scale",
                                    victim == "motor" ? "1" : "0"}),
                              {}, logs});
    Process mapper(ProcessSpec{"mapper", BinaryDir() / "bin" / "ariadne-mapper",
                               args({"--out", out.string(), "--resolution", "181x128",
                                     "--world-name", "small_room"}),
                               {}, logs});
    ASSERT_TRUE(mapper.WaitForLine("doing=driving", 60s)) << mapper.Describe();
    Process& dead = victim == "sensor" ? sensor : motor;
    dead.Kill();
    const auto status = mapper.WaitForExit(30s);
    ASSERT_TRUE(status) << mapper.Describe();
    EXPECT_EQ(*status, 1) << mapper.Describe();
    EXPECT_NE(mapper.Stderr().find("ariadne-" + victim), std::string::npos) << mapper.Describe();
    EXPECT_NE(mapper.Stderr().find(lost_kind), std::string::npos) << mapper.Describe();
    const nlohmann::json report = ReadReport(out);
    ASSERT_FALSE(report.is_discarded()) << mapper.Describe();
    EXPECT_TRUE(mission::CheckReportSchema(report).empty());
    EXPECT_EQ(report["summary"]["terminated"].get<std::string>().rfind(lost_kind, 0), 0u)
        << report["summary"].dump();
    EXPECT_GE(report["scans"].size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(out / "cloud.ply"));
    EXPECT_TRUE(std::filesystem::exists(out / "scans" / "scan000.3d"));
    if (victim == "sensor") {
        // The robot was told to stop: the motor logs the stop with the mapper's reason.
        EXPECT_TRUE(motor.WaitForLine("stop (sensor_lost", 5s)) << motor.Describe();
    }
}

TEST(MissionLoopback, MapperStopsTheRobotAndWritesItsRunWhenTheSensorDies) {
    KillMidRun("sensor", "sensor_lost");
}

TEST(MissionLoopback, MapperWritesItsRunAndFailsWhenTheMotorDies) {
    KillMidRun("motor", "motor_lost");
}

}  // namespace
}  // namespace ariadne::test
