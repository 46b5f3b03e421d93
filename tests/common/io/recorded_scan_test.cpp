// RecordedScan: a recorded uos scan (another scanner model) as an organised Scan3D with explicit
// cell points; invalid returns marked, not dropped; the 6-DoF pose split into planar odometry
// and the residual the cell points absorb. Synthetic pitched scans with known ground truth.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "io/RecordedScan.hpp"

namespace ariadne::io {
namespace {

using ::testing::HasSubstr;

struct Synthetic {
    UosScan uos;
    std::vector<double> pitch_rad;  ///< true pitch of every slice
    std::size_t invalid = 0;
};

// A pitched 2D scanner at the rec origin: `width` rays from right (-90 deg) to left, slices
// from -45 to +60 deg, ranges 1..10 m with a few too close (0.2 m) and no-returns (32.76 m).
Synthetic MakeSynthetic(int width, int height, unsigned seed) {
    Synthetic s;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> range(1.0, 10.0);
    std::uniform_int_distribution<int> kind(0, 19);
    for (int sl = 0; sl < height; ++sl) {
        const double pitch = geometry::DegToRad(-45.0 + 105.0 * sl / (height - 1));
        s.pitch_rad.push_back(pitch);
        for (int p = 0; p < width; ++p) {
            const double az = geometry::DegToRad(-90.0 + 180.0 * p / width);
            const int k = kind(rng);
            const double r = k == 0 ? 0.2 : (k == 1 ? 32.76 : range(rng));
            if (k <= 1) ++s.invalid;
            const Eigen::Vector3d dir(std::cos(az) * std::cos(pitch), std::sin(az),
                                      std::cos(az) * std::sin(pitch));
            s.uos.cloud_scan.points.push_back(r * dir);
        }
    }
    s.uos.T_world_scan = Eigen::Isometry3d::Identity();
    return s;
}

TEST(RecordedScan, InfersTheGridAndMarksInvalidReturnsWithoutDroppingThem) {
    for (unsigned seed : {1u, 2u, 3u}) {
        const Synthetic s = MakeSynthetic(36, 20, seed);
        const RecordedScan r = ToRecordedScan(s.uos, "scan000.3d");
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_TRUE(r.grid_inferred);
        EXPECT_EQ(r.scan.geometry.points_per_slice, 36);
        EXPECT_EQ(r.scan.geometry.slices, 20);
        EXPECT_TRUE(geometry::Validate(r.scan).empty());
        ASSERT_EQ(r.scan.CellCount(), 720u);
        EXPECT_EQ(r.invalid_cells, s.invalid);
        std::size_t invalid = 0;
        for (std::size_t i = 0; i < r.scan.CellCount(); ++i) {
            const double range = s.uos.cloud_scan.points[i].norm();
            EXPECT_EQ(r.scan.valid[i], range >= 0.48 && range < 32.70) << i;
            EXPECT_NEAR(r.scan.range_m[i], range, 1e-5);
            EXPECT_EQ(r.scan.reflectance[i], 0.0F);  // 3-column file: no reflectance
            invalid += r.scan.valid[i] ? 0 : 1;
        }
        EXPECT_EQ(invalid, s.invalid);
        // Cell points are the recorded points (identity pose, origin on the floor).
        for (std::size_t i = 0; i < r.scan.CellCount(); ++i) {
            ASSERT_LT(
                (r.scan.cell_points_robot[i].cast<double>() - s.uos.cloud_scan.points[i]).norm(),
                1e-5);
        }
    }
}

TEST(RecordedScan, EstimatesEverySlicePitchFromThePoints) {
    const Synthetic s = MakeSynthetic(36, 20, 4);
    const RecordedScan r = ToRecordedScan(s.uos, "scan000.3d");
    ASSERT_TRUE(r.ok()) << r.error;
    for (int sl = 0; sl < 20; ++sl) {
        EXPECT_NEAR(r.scan.slice_pitch_rad[sl], s.pitch_rad[sl], 1e-9) << sl;
    }
    EXPECT_NEAR(r.scan.geometry.pitch_min_deg, -45.0, 1e-6);
    EXPECT_NEAR(r.scan.geometry.pitch_max_deg, 60.0, 1e-6);
}

TEST(RecordedScan, HeaderOrConfigGridWinsAndMustFillThePoints) {
    Synthetic s = MakeSynthetic(36, 20, 5);
    s.uos.grid_width = 36;
    s.uos.grid_height = 20;
    RecordedScan r = ToRecordedScan(s.uos, "scan000.3d");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_FALSE(r.grid_inferred);
    s.uos.grid_height = 21;
    EXPECT_THAT(ToRecordedScan(s.uos, "scan000.3d").error,
                HasSubstr("scan000.3d: 720 points do not fill a 36 x 21 grid (756 cells)"));
    RecordedScanConfig config;
    config.points_per_slice = 72;
    config.slices = 10;  // fills the points, but is not the scan's grid: the caller's choice
    r = ToRecordedScan(s.uos, "scan000.3d", config);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.scan.geometry.points_per_slice, 72);
}

TEST(RecordedScan, UnevenAzimuthPatternAsksForTheGrid) {
    Synthetic s = MakeSynthetic(36, 20, 6);
    s.uos.cloud_scan.points.erase(s.uos.cloud_scan.points.begin() + 100);  // a lost point
    EXPECT_THAT(ToRecordedScan(s.uos, "scan007.3d").error,
                HasSubstr("scan007.3d: cannot infer the scan grid from 719 points"));
    EXPECT_EQ(InferPointsPerSlice(s.uos.cloud_scan.points), 0);
    EXPECT_EQ(InferPointsPerSlice(MakeSynthetic(181, 4, 1).uos.cloud_scan.points), 181);
}

TEST(RecordedScan, PlanarOdometryPlusAbsorbedTiltPlacesEveryPointAsThe6DofPose) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> t(-5.0, 5.0), yaw(-3.0, 3.0), tilt(-0.05, 0.05);
    for (int k = 0; k < 20; ++k) {
        Synthetic s = MakeSynthetic(36, 20, 8 + k);
        const double roll = tilt(rng), pitch = tilt(rng), z = t(rng) / 50.0;
        const Eigen::Isometry3d T_w_rec =
            geometry::FromXyzRpy(t(rng), t(rng), z, roll, pitch, yaw(rng));
        s.uos.T_world_scan = T_w_rec;
        RecordedScanConfig config;
        config.origin_height_m = 0.39;
        const RecordedScan r = ToRecordedScan(s.uos, "scan001.3d", config);
        ASSERT_TRUE(r.ok()) << r.error;
        // Robot and world frames both 0.39 m lower: same rotation, same height offset.
        const Eigen::Isometry3d Tz(Eigen::Translation3d(0, 0, 0.39));
        const Eigen::Isometry3d T_w_robot = Tz * T_w_rec * Tz.inverse();
        EXPECT_TRUE(T_w_robot.isApprox(r.T_world_robot, 1e-12));
        EXPECT_NEAR(r.roll_rad, roll, 1e-12);
        EXPECT_NEAR(r.pitch_rad, pitch, 1e-12);
        // The tilted robot's origin sits h (1 - cos tilt) higher than the recording's origin's z.
        EXPECT_NEAR(r.z_m, T_w_robot.translation().z(), 1e-12);
        EXPECT_NEAR(r.z_m, z + 0.39 * (1.0 - T_w_rec.linear()(2, 2)), 1e-12);
        const Eigen::Isometry3d T_planar = geometry::ToIsometry3(r.scan.T_odom_robot);
        for (std::size_t i = 0; i < r.scan.CellCount(); ++i) {
            const Eigen::Vector3d expected = Tz * T_w_rec * s.uos.cloud_scan.points[i];
            const Eigen::Vector3d got = T_planar * r.scan.cell_points_robot[i].cast<double>();
            ASSERT_LT((got - expected).norm(), 1e-5) << i;  // float cells
        }
        // Dropping the tilt instead: points as recorded, lifted by the origin height.
        config.absorb_tilt = false;
        const RecordedScan d = ToRecordedScan(s.uos, "scan001.3d", config);
        ASSERT_TRUE(d.ok());
        EXPECT_EQ(d.scan.T_odom_robot.yaw_rad, r.scan.T_odom_robot.yaw_rad);
        const Eigen::Vector3d lifted = s.uos.cloud_scan.points[5] + Eigen::Vector3d(0, 0, 0.39);
        EXPECT_LT((d.scan.cell_points_robot[5].cast<double>() - lifted).norm(), 1e-6);
    }
}

TEST(RecordedScan, BadInputIsAnError) {
    Synthetic s = MakeSynthetic(36, 20, 9);
    s.uos.T_world_scan.reset();
    EXPECT_THAT(ToRecordedScan(s.uos, "scan000.3d").error, HasSubstr("scan000.3d: no pose"));
    RecordedScanConfig config;
    config.points_per_slice = 36;
    EXPECT_THAT(ToRecordedScan(MakeSynthetic(36, 20, 9).uos, "x.3d", config).error,
                HasSubstr("give points_per_slice and slices both"));
    config = {};
    config.max_range_m = 0.1;
    EXPECT_FALSE(Validate(config).empty());
    EXPECT_TRUE(Validate(RecordedScanConfig{}).empty());
}

}  // namespace
}  // namespace ariadne::io
