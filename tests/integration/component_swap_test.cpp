// Component swapping without a rebuild: the same executables, other flags.
//  - ariadne-sensor --backend replay serves the scans/ folder an earlier run wrote to
//    ariadne-mapper --no-plan, which registers them and builds the map as that run did;
//  - ariadne-motor --backend ideal drives the whole mission: odometry is the true pose.
// Label loopback (three processes on a test-leased domain).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "RunFiles.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

struct PlanarError {
    double translation_m = 0.0;
    double rotation_rad = 0.0;
};

PlanarError Compare(const nlohmann::json& a, const nlohmann::json& b) {
    const double dyaw =
        std::remainder(a["yaw_rad"].get<double>() - b["yaw_rad"].get<double>(), 2.0 * M_PI);
    return {std::hypot(a["x_m"].get<double>() - b["x_m"].get<double>(),
                       a["y_m"].get<double>() - b["y_m"].get<double>()),
            std::abs(dyaw)};
}

// An in-process run of small_room writes scans/ (3DTK uos .3d + .pose = its odometry); the
// replay serves them to a map-only mapper that knows nothing of the run. The registration must
// land where the run's did and the map must cover what the run's covered.
TEST(ComponentSwap, MapperRegistersTheScansOfAnEarlierRunServedByTheReplayBackend) {
    const auto logs = TestLogDir();
    const auto first = TestDataDir("first", false);
    Process run(
        ProcessSpec{"explore-inprocess",
                    BinaryDir() / "bin" / "ariadne",
                    {"explore", "--inprocess", "--world", "small_room", "--out", first.string(),
                     "--resolution", "181x128", "--seed", "1", "--max-scans", "5"},
                    {},
                    logs});
    ASSERT_EQ(run.WaitForExit(180s), 0) << run.Describe();
    const nlohmann::json original = ReadJsonFile(first / "report.json");
    ASSERT_FALSE(original.is_discarded()) << run.Describe();
    const std::size_t n = original["scans"].size();
    ASSERT_GE(n, 3u);

    DomainLease domain(CurrentTestName());
    const auto second = TestDataDir("replayed", false);
    Process sensor(ProcessSpec{"sensor",
                               BinaryDir() / "bin" / "ariadne-sensor",
                               WithDomain({"--backend", "replay", "--dir",
                                           (first / "scans").string(), "--time-scale", "0"},
                                          domain),
                               {},
                               logs});
    Process mapper(ProcessSpec{"mapper",
                               BinaryDir() / "bin" / "ariadne-mapper",
                               WithDomain({"--no-plan", "--out", second.string(), "--resolution",
                                           "181x128", "--world-name", "small_room"},
                                          domain),
                               {},
                               logs});
    const auto status = mapper.WaitForExit(180s);
    ASSERT_TRUE(status) << mapper.Describe();
    ASSERT_EQ(*status, 0) << mapper.Describe() << sensor.Describe();
    EXPECT_TRUE(sensor.WaitForLine("END_OF_RECORDING", 5s)) << sensor.Describe();
    const nlohmann::json replayed = ReadJsonFile(second / "report.json");
    ASSERT_FALSE(replayed.is_discarded()) << mapper.Describe();
    EXPECT_EQ(replayed["summary"]["terminated"], "end_of_recording");
    ASSERT_EQ(replayed["scans"].size(), n);
    for (std::size_t i = 0; i < n; ++i) {
        const nlohmann::json& a = original["scans"][i];
        const nlohmann::json& b = replayed["scans"][i];
        // The recording's odometry (.pose, cm and degrees as text) is what the run had.
        const PlanarError odom = Compare(a["odometry_pose"], b["odometry_pose"]);
        EXPECT_LT(odom.translation_m, 1e-4) << i;
        EXPECT_LT(odom.rotation_rad, 1e-4) << i;
        EXPECT_FALSE(b["drive"]["attempted"].get<bool>()) << i;  // map-only: nothing drove
        EXPECT_TRUE(b["true_pose"].is_null()) << i;              // the replay knows no truth
        const PlanarError reg = Compare(a["registered_pose"], b["registered_pose"]);
        const PlanarError truth_a = Compare(a["registered_pose"], a["true_pose"]);
        const PlanarError truth_b = Compare(b["registered_pose"], a["true_pose"]);
        std::printf(
            "[ replay ] scan %zu: registered %s, vs the run's registration %.1f mm / "
            "%.3f deg; vs truth %.1f mm (the run: %.1f mm)\n",
            i, b["icp"]["registered"].dump().c_str(), reg.translation_m * 1e3,
            reg.rotation_rad * 180.0 / M_PI, truth_b.translation_m * 1e3,
            truth_a.translation_m * 1e3);
        EXPECT_EQ(a["icp"]["registered"], b["icp"]["registered"]) << i;
        EXPECT_LT(reg.translation_m, 0.02) << i;
        EXPECT_LT(reg.rotation_rad, 0.5 * M_PI / 180.0) << i;
        EXPECT_LT(truth_b.translation_m, truth_a.translation_m + 0.02) << i;
    }
    const double area_a = original["scans"][n - 1]["free_area_m2"].get<double>();
    const double area_b = replayed["scans"][n - 1]["free_area_m2"].get<double>();
    std::printf("[ replay ] free area %.2f m2 (the run: %.2f m2)\n", area_b, area_a);
    EXPECT_NEAR(area_b, area_a, 0.05 * area_a);
    for (const char* file : {"cloud.ply", "map.geojson", "map.png"}) {
        EXPECT_GT(std::filesystem::file_size(second / file), 100u) << file;
    }
}

// The ideal drive: the body does exactly what it is told and odometry is the true pose, so
// every scan's odometry equals its true pose; what remains of the ATE is the registration's.
TEST(ComponentSwap, IdealMotorDrivesTheMissionWithoutOdometryError) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const auto out = TestDataDir("run", false);
    Process sensor(ProcessSpec{
        "sensor",
        BinaryDir() / "bin" / "ariadne-sensor",
        WithDomain({"--backend", "sim", "--world", "small_room", "--time-scale", "0"}, domain),
        {},
        logs});
    Process motor(ProcessSpec{
        "motor",
        BinaryDir() / "bin" / "ariadne-motor",
        WithDomain({"--backend", "ideal", "--world", "small_room", "--time-scale", "0"}, domain),
        {},
        logs});
    Process mapper(ProcessSpec{"mapper",
                               BinaryDir() / "bin" / "ariadne-mapper",
                               WithDomain({"--out", out.string(), "--resolution", "181x128",
                                           "--world-name", "small_room", "--max-scans", "8"},
                                          domain),
                               {},
                               logs});
    const auto status = mapper.WaitForExit(180s);
    ASSERT_TRUE(status) << mapper.Describe();
    ASSERT_EQ(*status, 0) << mapper.Describe() << motor.Describe();
    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded()) << mapper.Describe();
    const nlohmann::json& scans = report["scans"];
    ASSERT_GE(scans.size(), 3u);
    double path_m = 0.0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        ASSERT_TRUE(scans[i]["true_pose"].is_object()) << i;
        const PlanarError odom = Compare(scans[i]["odometry_pose"], scans[i]["true_pose"]);
        EXPECT_LT(odom.translation_m, 1e-6) << i;
        EXPECT_LT(odom.rotation_rad, 1e-6) << i;
        path_m += scans[i]["drive"]["path_length_m"].get<double>();
    }
    EXPECT_GT(path_m, 1.0);  // it really drove
    const RunEvaluation evaluation = EvaluateRun("small_room", out, logs);
    ASSERT_EQ(evaluation.status, 0) << evaluation.describe;
    const nlohmann::json& e = evaluation.json;
    ASSERT_FALSE(e.is_discarded()) << evaluation.describe;
    ASSERT_TRUE(e["ate_translation_m"].is_number()) << e.dump();
    std::printf("[ ideal motor ] %zu scans, %.1f m driven; ATE %.4f m / %.3f deg, coverage %.3f\n",
                scans.size(), path_m, e["ate_translation_m"].get<double>(),
                e["ate_rotation_deg"].get<double>(), e["coverage_area"].get<double>());
    EXPECT_LT(e["ate_translation_m"].get<double>(), 0.02) << e.dump();
    EXPECT_LT(e["ate_rotation_deg"].get<double>(), 0.5) << e.dump();
    EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
}

}  // namespace
}  // namespace ariadne::test
