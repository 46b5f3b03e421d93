// The mission as three real processes over DDS on loopback: ariadne-sensor, ariadne-motor and
// ariadne-mapper on one test-leased domain, small_room at 181x128, time scale 0.
//  - through `ariadne explore` (the user's path): coverage, zero collisions, report schema;
//  - a component killed mid-run and not restarted: the mapper stops the robot, waits its
//    reconnect timeout, writes what it has, exits 1 naming it;
//  - the sensor killed mid-scan and started again: the mission goes on, each scan once.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "mission/MissionRecord.hpp"
#include "RunFiles.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

/// Waits until the process's stderr (the components' spdlog log) contains `text`.
bool WaitForStderr(const Process& p, const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (p.Stderr().find(text) == std::string::npos) {
        if (std::chrono::steady_clock::now() >= deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

/// Waits until a line of the process's stdout contains both `a` and `b`.
bool WaitForStdoutLine(const Process& p, const std::string& a, const std::string& b,
                       std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        std::istringstream in(p.Stdout());
        for (std::string line; std::getline(in, line);) {
            if (line.find(a) != std::string::npos && line.find(b) != std::string::npos) return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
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
    const auto out = TestDataDir("run", false);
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

    const nlohmann::json report = ReadJsonFile(out / "report.json");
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
    const auto out = TestDataDir("run", false);
    auto args = [&](std::vector<std::string> a) { return WithDomain(std::move(a), domain); };
    Process sensor(ProcessSpec{"sensor", BinaryDir() / "bin" / "ariadne-sensor",
                               args({"--backend", "sim", "--world", "small_room", "--time-scale", "0"}),
                               {}, logs});
    // The motor at sim speed x1: the drive lasts seconds, so the kill lands while it drives.
    Process motor(ProcessSpec{"motor", BinaryDir() / "bin" / "ariadne-motor",
                              args({"--backend", "sim", "--world", "small_room", "--time-scale",
                                    victim == "motor" ? "1" : "0"}),
                              {}, logs});
    // A short reconnect timeout: the component does not come back.
    Process mapper(ProcessSpec{"mapper",
                               BinaryDir() / "bin" / "ariadne-mapper",
                               args({"--out", out.string(), "--resolution", "181x128",
                                     "--world-name", "small_room", "--reconnect-timeout-s", "3"}),
                               {},
                               logs});
    ASSERT_TRUE(mapper.WaitForLine("doing=driving", 60s)) << mapper.Describe();
    Process& dead = victim == "sensor" ? sensor : motor;
    dead.Kill();
    const auto status = mapper.WaitForExit(30s);
    ASSERT_TRUE(status) << mapper.Describe();
    EXPECT_EQ(*status, 1) << mapper.Describe();
    EXPECT_NE(mapper.Stderr().find("ariadne-" + victim), std::string::npos) << mapper.Describe();
    EXPECT_NE(mapper.Stderr().find(lost_kind), std::string::npos) << mapper.Describe();
    EXPECT_NE(mapper.Stderr().find("not back within the reconnect timeout of 3.0 s"),
              std::string::npos)
        << mapper.Describe();
    const nlohmann::json report = ReadJsonFile(out / "report.json");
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

std::size_t CountIn(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
}

// The sensor is SIGKILLed while it takes the third scan and started again with the same
// arguments once the mapper has declared the outage. The mapper stops the robot, waits, writes
// the request again; the new sensor serves it (the request it never answered) and the mission
// goes on to its normal end. Every scan the sensors served is registered once, or, had the old
// one answered before dying, ignored by request id.
TEST(MissionLoopback, MissionGoesOnWhenTheSensorIsKilledMidScanAndRestarted) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const auto out = TestDataDir("run", false);
    auto args = [&](std::vector<std::string> a) { return WithDomain(std::move(a), domain); };
    // The sensor at time scale 1: a 181x128 scan takes ~1.7 s of wall time, so the kill lands
    // inside one.
    const std::vector<std::string> sensor_args =
        args({"--backend", "sim", "--world", "small_room", "--time-scale", "1"});
    auto sensor = std::make_unique<Process>(
        ProcessSpec{"sensor", BinaryDir() / "bin" / "ariadne-sensor", sensor_args, {}, logs});
    Process motor(
        ProcessSpec{"motor",
                    BinaryDir() / "bin" / "ariadne-motor",
                    args({"--backend", "sim", "--world", "small_room", "--time-scale", "0"}),
                    {},
                    logs});
    Process mapper(ProcessSpec{"mapper",
                               BinaryDir() / "bin" / "ariadne-mapper",
                               args({"--out", out.string(), "--resolution", "181x128",
                                     "--world-name", "small_room", "--max-scans", "15"}),
                               {},
                               logs});
    ASSERT_TRUE(WaitForStdoutLine(mapper, "progress scan=2 ", "doing=scanning", 120s))
        << mapper.Describe();
    std::this_thread::sleep_for(500ms);  // mid-scan
    const std::size_t old_served = CountIn(sensor->Stdout(), "SCAN request=");
    sensor->Kill();
    const auto t_kill = std::chrono::steady_clock::now();
    ASSERT_TRUE(WaitForStderr(mapper, "OUTAGE sensor_lost", 15s)) << mapper.Describe();
    const double noticed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_kill).count();
    Process restarted(ProcessSpec{
        "sensor-restarted", BinaryDir() / "bin" / "ariadne-sensor", sensor_args, {}, logs});
    const auto status = mapper.WaitForExit(180s);
    ASSERT_TRUE(status) << mapper.Describe();
    ASSERT_EQ(*status, 0) << mapper.Describe() << restarted.Describe();
    EXPECT_EQ(CountIn(mapper.Stderr(), "RESUMED after "), 1u) << mapper.Describe();
    EXPECT_TRUE(motor.WaitForLine("stop (sensor_lost", 5s)) << motor.Describe();

    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded()) << mapper.Describe();
    EXPECT_TRUE(mission::CheckReportSchema(report).empty());
    const std::string terminated = report["summary"]["terminated"];
    EXPECT_TRUE(terminated == "no_unseen_edges" || terminated == "gain_below_threshold" ||
                terminated == "no_reachable_view" || terminated == "max_scans")
        << terminated;
    const nlohmann::json& scans = report["scans"];
    const std::size_t new_served = CountIn(restarted.Stdout(), "SCAN request=");
    const std::size_t ignored = CountIn(mapper.Stderr(), "ignored a scan for request");
    std::printf(
        "[ sensor restart ] outage noticed %.2f s after the kill; old sensor served %zu, "
        "new %zu, registered %zu, ignored %zu; terminated %s\n",
        noticed_s, old_served, new_served, scans.size(), ignored, terminated.c_str());
    EXPECT_GT(scans.size(), 3u);
    EXPECT_EQ(scans.size() + ignored, old_served + new_served);
    for (std::size_t i = 0; i < scans.size(); ++i) {
        EXPECT_EQ(scans[i]["index"].get<std::size_t>(), i);
        if (i > 0) {
            EXPECT_GE(scans[i]["stamp_start_s"].get<double>(),
                      scans[i - 1]["stamp_end_s"].get<double>() - 1e-9)
                << i;
        }
    }
    const RunEvaluation evaluation = EvaluateRun("small_room", out, logs);
    ASSERT_EQ(evaluation.status, 0) << evaluation.describe;
    const nlohmann::json& e = evaluation.json;
    ASSERT_TRUE(!e.is_discarded() && e["coverage_area"].is_number()) << evaluation.describe;
    std::printf("[ sensor restart ] coverage_area=%.3f\n", e["coverage_area"].get<double>());
    EXPECT_GE(e["coverage_area"].get<double>(), kMinCoverage) << e.dump();
    EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
}

}  // namespace
}  // namespace ariadne::test
