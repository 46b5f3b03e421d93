// RecordedScan on 3DTK's own recordings (../shared/data/real-scans/3dtk-dat): the organised
// 360 x 226 grid of the README, invalid returns marked exactly where the README's filter drops
// them, the pitch sweep it states, and the 6-DoF .pose split into planar odometry + residual.
// Label: realdata.
#include <gtest/gtest.h>

#include "geometry/Angles.hpp"
#include "io/RecordedScan.hpp"
#include "io/UosDirectory.hpp"
#include "io/UosReader.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::io {
namespace {

TEST(RecordedScanReal, ThreeDtkDatIsA360By226GridWithInvalidReturnsKept) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const UosDirectoryListing listing = ListUosDirectory(dir / "3dtk-dat");
    ASSERT_TRUE(listing.ok()) << listing.error;
    ASSERT_EQ(listing.scans.size(), 3u);
    for (const UosDirectoryEntry& entry : listing.scans) {
        const UosScan uos = ReadUosScan(entry.scan_path);
        ASSERT_TRUE(uos.ok()) << uos.error;
        const RecordedScan r = ToRecordedScan(uos, entry.scan_path.string());
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_TRUE(r.grid_inferred);
        EXPECT_EQ(r.scan.geometry.points_per_slice, 360);
        EXPECT_EQ(r.scan.geometry.slices, 226);
        EXPECT_TRUE(geometry::Validate(r.scan).empty());
        // The README's filter (48 cm <= r <= 3270 cm) keeps exactly the cells marked valid.
        const UosScan filtered = ReadUosScan(entry.scan_path, Uos3dtkDatRangeFilter());
        ASSERT_TRUE(filtered.ok());
        EXPECT_EQ(r.scan.CellCount() - r.invalid_cells, filtered.cloud_scan.size()) << entry.index;
        EXPECT_GT(r.invalid_cells, 3000u);  // README: 1.3k-1.6k far + ~2.2k near per scan
        EXPECT_LT(r.invalid_cells, 4500u);
        // README: elevation -48.7 .. +67.6 deg, swept upwards line by line.
        EXPECT_NEAR(geometry::RadToDeg(r.scan.slice_pitch_rad.front()), -48.7, 1.0);
        EXPECT_NEAR(geometry::RadToDeg(r.scan.slice_pitch_rad.back()), 67.6, 1.0);
        for (int s = 1; s < 226; ++s) {
            EXPECT_GT(r.scan.slice_pitch_rad[s], r.scan.slice_pitch_rad[s - 1]) << s;
        }
        // Planar odometry + absorbed residual reproduce the 6-DoF pose for every point.
        const Eigen::Isometry3d T_planar = geometry::ToIsometry3(r.scan.T_odom_robot);
        double worst_m = 0.0;
        for (std::size_t i = 0; i < r.scan.CellCount(); ++i) {
            const Eigen::Vector3d expected = *uos.T_world_scan * uos.cloud_scan.points[i];
            const Eigen::Vector3d got = T_planar * r.scan.cell_points_robot[i].cast<double>();
            worst_m = std::max(worst_m, (got - expected).norm());
        }
        EXPECT_LT(worst_m, 1e-5) << entry.index;  // float cells at up to 33 m
    }
}

TEST(RecordedScanReal, Scan001DropsTheTiltThePoseFileStates) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const UosScan uos = ReadUosScan(dir / "3dtk-dat/scan001.3d");
    ASSERT_TRUE(uos.ok()) << uos.error;
    const RecordedScan r = ToRecordedScan(uos, "scan001.3d");
    ASSERT_TRUE(r.ok()) << r.error;
    // .pose: t = (-3.10605, -7.50803, 156.917) cm, theta = (1.35694, -0.852409, -0.56224) deg
    // in 3DTK's frame: 1.569 m forward, 3.1 cm left, 7.5 cm down; heading about +0.85 deg.
    EXPECT_NEAR(r.scan.T_odom_robot.x_m, 1.569, 1e-3);
    EXPECT_NEAR(r.scan.T_odom_robot.y_m, 0.031, 1e-3);
    EXPECT_NEAR(r.z_m, -0.0751, 1e-3);
    // The dropped tilt, worked out independently (numpy, same conventions: R_ours = C R C^T,
    // yaw of the x axis, residual as ZYX roll/pitch): roll 0.5824 deg, pitch 1.3568 deg, planar
    // yaw 0.8526 deg.
    EXPECT_NEAR(geometry::RadToDeg(r.scan.T_odom_robot.yaw_rad), 0.8526, 1e-3);
    EXPECT_NEAR(geometry::RadToDeg(r.roll_rad), 0.5824, 1e-3);
    EXPECT_NEAR(geometry::RadToDeg(r.pitch_rad), 1.3568, 1e-3);
}

}  // namespace
}  // namespace ariadne::io
