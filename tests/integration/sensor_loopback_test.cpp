// The real ariadne-sensor (sim backend, small_room) as a separate process; this test plays the
// motor (true pose, odometry) and the mapper (scan requests). Checks the scans bit for bit
// against the simulator, their stamps (sim-time rule), sequence numbers and statuses; and the
// swap to the replay backend on the scans `ariadne scan --uos` wrote (same executable, a flag).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "SensorHarness.hpp"
#include "geometry/Angles.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::test {
namespace {

using ::testing::HasSubstr;

constexpr double kScanTimeS = 256 * 0.013 + 0.072;  // 181 x 256: 3.4 s

laser_sim::SimulatedScan Reference(const geometry::Pose2& truth, const geometry::Pose2& odom,
                                   std::uint64_t sequence, std::uint64_t seed) {
    const auto loaded = world::LoadWorldFile(SourceDir() / "deploy/worlds/small_room.yaml");
    EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
    laser_sim::LaserSimConfig config;
    config.seed = seed;
    auto sim = laser_sim::LaserSimulator::Create(*loaded.world, config);
    return sim.simulator->Simulate(truth, odom, sequence, 0.0);
}

void ExpectCompleted(const std::vector<idl::ScanStatus>& statuses, double start_s, double end_s,
                     const Process& sensor) {
    ASSERT_EQ(statuses.size(), 2u) << sensor.Describe();
    EXPECT_EQ(statuses[0].state(), idl::SCAN_ACCEPTED);
    EXPECT_DOUBLE_EQ(statuses[0].stamp().sec(), start_s);
    EXPECT_EQ(statuses[1].state(), idl::SCAN_COMPLETED) << statuses[1].reason();
    EXPECT_DOUBLE_EQ(statuses[1].stamp().sec(), end_s);
}

TEST(SensorLoopback, SimBackendServesFullScansFromTheTruePoseWithSimTimeStamps) {
    DomainLease domain(CurrentTestName());
    auto sensor = StartSensor(
        {"--backend", "sim", "--world", "small_room", "--time-scale", "0", "--seed", "9"}, domain);
    SensorTestSide side(domain);
    ASSERT_TRUE(side.WaitForSensor(true)) << sensor->Describe();
    const geometry::Pose2 truth{2.0, 2.5, geometry::DegToRad(30.0)};
    const geometry::Pose2 odom{2.04, 2.46, geometry::DegToRad(31.0)};
    side.PublishTruth(truth, 12.0);
    side.PublishOdometry(odom, 12.0);

    // 1: the request's stamp (10 s) is older than the motor's (12 s): start at the clock.
    side.Request(7, 10.0);
    ExpectCompleted(side.StatusesUntilFinal(7, 60s), 12.0, 12.0 + kScanTimeS, *sensor);
    auto scan = side.NextScan(10s);
    ASSERT_TRUE(scan) << sensor->Describe();
    EXPECT_EQ(scan->request_id, 7u);
    EXPECT_EQ(scan->sensor_id, "ariadne/scanner");
    EXPECT_EQ(scan->scan.sequence, 0u);
    EXPECT_DOUBLE_EQ(scan->scan.stamp_start_s, 12.0);
    EXPECT_DOUBLE_EQ(scan->scan.stamp_end_s, 12.0 + kScanTimeS);
    EXPECT_EQ(scan->scan.geometry.points_per_slice, 181);
    EXPECT_EQ(scan->scan.geometry.slices, 256);
    EXPECT_TRUE(scan->scan.cell_points_robot.empty());
    EXPECT_EQ(scan->scan.T_odom_robot.x_m, odom.x_m);
    EXPECT_EQ(scan->scan.T_odom_robot.yaw_rad, odom.yaw_rad);
    // A closed room with a ceiling: every one of the 46336 rays returns.
    EXPECT_EQ(std::count(scan->scan.valid.begin(), scan->scan.valid.end(), 1), 181 * 256);
    // Cast from the TRUE pose with seed 9 and sequence 0: the same scan, bit for bit.
    const auto expected = Reference(truth, odom, 0, 9);
    EXPECT_EQ(scan->scan.range_m, expected.scan.range_m);
    EXPECT_EQ(scan->scan.reflectance, expected.scan.reflectance);

    // 2: a request from the future (20 s) moves the clock; 3: an old one starts at the clock.
    side.Request(8, 20.0);
    ExpectCompleted(side.StatusesUntilFinal(8, 60s), 20.0, 20.0 + kScanTimeS, *sensor);
    side.Request(9, 1.0);
    ExpectCompleted(side.StatusesUntilFinal(9, 60s), 20.0 + kScanTimeS, 20.0 + 2 * kScanTimeS,
                    *sensor);
    for (std::uint64_t sequence : {1u, 2u}) {
        scan = side.NextScan(10s);
        ASSERT_TRUE(scan);
        EXPECT_EQ(scan->scan.sequence, sequence);
        EXPECT_EQ(scan->request_id, 7 + sequence);
    }
    EXPECT_DOUBLE_EQ(scan->scan.stamp_start_s, 20.0 + kScanTimeS);
    EXPECT_EQ(scan->scan.range_m, Reference(truth, odom, 2, 9).scan.range_m);

    // A request the scanner cannot serve is rejected with the reason; a repeated id is ignored.
    side.Request(10, 30.0, 100, 256);
    const auto rejected = side.StatusesUntilFinal(10, 20s);
    ASSERT_EQ(rejected.size(), 1u);
    EXPECT_EQ(rejected[0].state(), idl::SCAN_REJECTED);
    EXPECT_THAT(rejected[0].reason(), HasSubstr("points_per_slice 100 is not 181, 361 or 721"));
    side.Request(9, 40.0);
    EXPECT_EQ(side.ArrivalsWithin(1500ms), 0u) << "request 9 was served twice";
    EXPECT_TRUE(sensor->WaitForLine("SCAN request=9 sequence=2", 1s));
}

TEST(SensorLoopback, SimBackendWithoutATruePoseRejectsClearlyAfterTheTimeout) {
    DomainLease domain(CurrentTestName());
    auto sensor = StartSensor({"--backend", "sim", "--world", "small_room", "--time-scale", "0",
                               "--input-timeout-s", "1"},
                              domain);
    SensorTestSide side(domain);
    ASSERT_TRUE(side.WaitForSensor(true)) << sensor->Describe();
    side.PublishOdometry({1.2, 1.5, 0.0}, 0.0);
    side.Request(1, 0.0);
    const auto statuses = side.StatusesUntilFinal(1, 20s);
    ASSERT_EQ(statuses.size(), 1u) << sensor->Describe();
    EXPECT_EQ(statuses[0].state(), idl::SCAN_REJECTED);
    EXPECT_THAT(statuses[0].reason(), HasSubstr("no true pose on ariadne/ground_truth_pose"));
    EXPECT_THAT(statuses[0].reason(), HasSubstr("within 1.0 s"));
    // Once the motor publishes it, the next request is served.
    side.PublishTruth({1.2, 1.5, 0.0}, 0.5);
    side.Request(2, 0.0);
    const auto served = side.StatusesUntilFinal(2, 60s);
    ASSERT_FALSE(served.empty());
    EXPECT_EQ(served.back().state(), idl::SCAN_COMPLETED) << served.back().reason();
}

TEST(SensorLoopback, TimeScalePacesTheAcquisition) {
    DomainLease domain(CurrentTestName());
    // 3.4 s of scanner time at 4x: at least 0.85 s of wall time from ACCEPTED to the scan.
    auto sensor =
        StartSensor({"--backend", "sim", "--world", "small_room", "--time-scale", "4"}, domain);
    SensorTestSide side(domain);
    ASSERT_TRUE(side.WaitForSensor(true)) << sensor->Describe();
    side.PublishTruth({1.2, 1.5, 0.0}, 0.0);
    side.PublishOdometry({1.2, 1.5, 0.0}, 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    side.Request(1, 0.0);
    ASSERT_TRUE(side.NextScan(30s)) << sensor->Describe();
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GE(elapsed_s, kScanTimeS / 4.0 - 0.01);
}

TEST(SensorLoopback, ReplayBackendServesTheScansAnEarlierRunWrote) {
    DomainLease domain(CurrentTestName());
    const auto dir = TestDataDir("scans");
    const std::vector<std::pair<std::string, geometry::Pose2>> poses = {
        {"1.2,1.5,0", {1.2, 1.5, 0.0}}, {"3.0,2.0,90", {3.0, 2.0, M_PI / 2}}};
    for (std::size_t k = 0; k < poses.size(); ++k) {
        Process cli(
            ProcessSpec{"ariadne-scan",
                        BinaryDir() / "bin" / "ariadne",
                        {"scan", "--world", "small_room", "--pose", poses[k].first, "--resolution",
                         "181x128", "--uos", dir.string(), "--uos-index", std::to_string(k)},
                        {},
                        TestLogDir()});
        ASSERT_EQ(cli.WaitForExit(60s), 0) << cli.Describe();
    }
    auto sensor =
        StartSensor({"--backend", "replay", "--dir", dir.string(), "--time-scale", "0"}, domain);
    SensorTestSide side(domain);
    ASSERT_TRUE(side.WaitForSensor(false)) << sensor->Describe();
    for (std::size_t k = 0; k < poses.size(); ++k) {
        side.Request(k + 1, 0.0);
        const auto scan = side.NextScan(60s);
        ASSERT_TRUE(scan) << sensor->Describe();
        EXPECT_EQ(scan->scan.geometry.points_per_slice, 181);  // from the files' header
        EXPECT_EQ(scan->scan.geometry.slices, 128);
        EXPECT_NEAR(scan->scan.T_odom_robot.x_m, poses[k].second.x_m, 1e-9);
        EXPECT_NEAR(scan->scan.T_odom_robot.y_m, poses[k].second.y_m, 1e-9);
        EXPECT_NEAR(scan->scan.T_odom_robot.yaw_rad, poses[k].second.yaw_rad, 1e-9);
        EXPECT_EQ(std::count(scan->scan.valid.begin(), scan->scan.valid.end(), 1), 181 * 128);
    }
    ExpectEndOfRecording(side, 3, *sensor);
}

}  // namespace
}  // namespace ariadne::test
