#include "geometry/Scan3D.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "geometry/Angles.hpp"

namespace ariadne::geometry {
namespace {

TEST(Scan3D, EmptyScanHasConsistentGrid) {
    for (int points : {181, 361, 721}) {
        for (int slices : {128, 256}) {
            ScannerGeometry g;
            g.points_per_slice = points;
            g.slices = slices;
            const Scan3D scan = MakeEmptyScan(g);
            EXPECT_EQ(scan.CellCount(), static_cast<std::size_t>(points * slices));
            EXPECT_TRUE(Validate(scan).empty());
            EXPECT_NEAR(scan.slice_pitch_rad.front(), DegToRad(-60.0), 1e-12);
            EXPECT_NEAR(scan.slice_pitch_rad.back(), DegToRad(60.0), 1e-12);
            EXPECT_NEAR(RayAzimuthRad(g, 0), -std::numbers::pi / 2, 1e-12);
            EXPECT_NEAR(RayAzimuthRad(g, points - 1), std::numbers::pi / 2, 1e-12);
            EXPECT_NEAR(RayAzimuthRad(g, (points - 1) / 2), 0.0, 1e-12);
        }
    }
}

TEST(Scan3D, ValidateReportsSizeMismatchAndNaN) {
    Scan3D scan = MakeEmptyScan({});
    scan.range_m.pop_back();
    auto errors = Validate(scan);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("range_m has 46335 values for a 256 x 181 grid"), std::string::npos);

    scan = MakeEmptyScan({});
    scan.valid[10] = 1;
    scan.range_m[10] = std::nanf("");
    errors = Validate(scan);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("non-finite"), std::string::npos);
}

TEST(Scan3D, RayGeometryIsUnitAndPitchesUp) {
    for (double pitch_deg : {-60.0, 0.0, 35.0}) {
        for (double az_deg : {-90.0, -30.0, 0.0, 90.0}) {
            const Eigen::Vector3d d = RayDirectionInRobot(DegToRad(pitch_deg), DegToRad(az_deg));
            EXPECT_NEAR(d.norm(), 1.0, 1e-12);
            if (az_deg == 0.0) {
                EXPECT_NEAR(std::asin(d.z()), DegToRad(pitch_deg), 1e-12);
            }
        }
    }
    // The sideways rays of a nodding scanner stay horizontal whatever the pitch.
    EXPECT_NEAR(RayDirectionInRobot(DegToRad(50.0), DegToRad(90.0)).z(), 0.0, 1e-12);
}

TEST(Scan3D, CellPointLiesOnRay) {
    Scan3D scan = MakeEmptyScan({});
    const int s = 200, p = 40;
    scan.range_m[scan.Index(s, p)] = 3.0f;
    scan.valid[scan.Index(s, p)] = 1;
    const double pitch = scan.slice_pitch_rad[s];
    const Eigen::Vector3d origin = RayOriginInRobot(scan.geometry, pitch);
    const Eigen::Vector3d point = CellPointInRobot(scan, s, p);
    EXPECT_NEAR((point - origin).norm(), 3.0, 1e-6);
    const PointCloud cloud = ToRobotCloud(scan);
    ASSERT_EQ(cloud.size(), 1u);
    EXPECT_NEAR((cloud.points[0] - point).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace ariadne::geometry
