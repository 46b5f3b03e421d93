// Component swapping: the same ariadne-sensor executable, --backend replay instead of sim, no
// rebuild, nothing else changed. It serves 3DTK's own recording in order with the poses as
// odometry, then answers "end of recording". Labels loopback and realdata (skips without
// ../shared); SensorLoopback.ReplayBackendServesTheScansAnEarlierRunWrote needs no real data.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "SensorHarness.hpp"
#include "geometry/Pose2.hpp"
#include "io/RecordedScan.hpp"
#include "io/UosReader.hpp"

namespace ariadne::test {
namespace {

using ::testing::HasSubstr;

TEST(SensorReplay, ServesThe3dtkRecordingInOrderThenEndOfRecording) {
    ARIADNE_REQUIRE_REAL_SCANS(real);
    const auto dir = real / "3dtk-dat";
    DomainLease domain(CurrentTestName());
    auto sensor =
        StartSensor({"--backend", "replay", "--dir", dir.string(), "--time-scale", "0"}, domain);
    SensorTestSide side(domain);
    ASSERT_TRUE(side.WaitForSensor(false)) << sensor->Describe();
    double previous_end_s = 0.0;
    for (std::uint64_t k = 0; k < 3; ++k) {
        side.Request(k + 1, 0.0);
        const auto statuses = side.StatusesUntilFinal(k + 1, 60s);
        ASSERT_FALSE(statuses.empty()) << sensor->Describe();
        ASSERT_EQ(statuses.back().state(), idl::SCAN_COMPLETED) << statuses.back().reason();
        const auto scan = side.NextScan(20s);
        ASSERT_TRUE(scan) << sensor->Describe();
        EXPECT_EQ(scan->scan.sequence, k);
        EXPECT_EQ(scan->request_id, k + 1);
        EXPECT_EQ(scan->scan.geometry.points_per_slice, 360);
        EXPECT_EQ(scan->scan.geometry.slices, 226);
        ASSERT_EQ(scan->scan.cell_points_robot.size(), 81360u);  // every cell, invalid ones too
        // In order: scan00k, with its .pose's planar part as odometry.
        char name[32];
        std::snprintf(name, sizeof(name), "scan%03d", static_cast<int>(k));
        const auto pose = io::ReadUosPose(dir / (std::string(name) + ".pose"));
        ASSERT_TRUE(pose.ok()) << pose.error;
        const geometry::Pose2 expected = geometry::FromIsometry3(pose.T_world_scan);
        EXPECT_NEAR(scan->scan.T_odom_robot.x_m, expected.x_m, 1e-12);
        EXPECT_NEAR(scan->scan.T_odom_robot.y_m, expected.y_m, 1e-12);
        EXPECT_NEAR(scan->scan.T_odom_robot.yaw_rad, expected.yaw_rad, 1e-12);
        const auto filtered =
            io::ReadUosScan(dir / (std::string(name) + ".3d"), io::Uos3dtkDatRangeFilter());
        EXPECT_EQ(static_cast<std::size_t>(
                      std::count(scan->scan.valid.begin(), scan->scan.valid.end(), 1)),
                  filtered.cloud_scan.size());
        // Stamps chain: each scan starts where the previous one ended (requests stamped 0).
        EXPECT_DOUBLE_EQ(scan->scan.stamp_start_s, previous_end_s);
        EXPECT_GT(scan->scan.stamp_end_s, scan->scan.stamp_start_s + 5.0);  // 226 slices at 0.5 deg
        previous_end_s = scan->scan.stamp_end_s;
        EXPECT_TRUE(sensor->WaitForLine(std::string("SCAN request=") + std::to_string(k + 1), 5s));
    }
    ExpectEndOfRecording(side, 4, *sensor);
    ExpectEndOfRecording(side, 5, *sensor);  // and so on, every time
    EXPECT_TRUE(sensor->WaitForLine("END_OF_RECORDING request=4", 5s)) << sensor->Describe();
}

}  // namespace
}  // namespace ariadne::test
