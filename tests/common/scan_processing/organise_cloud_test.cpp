#include <gtest/gtest.h>

#include "common/scan_processing/SyntheticScene.hpp"
#include "scan_processing/OrganiseCloud.hpp"

namespace ariadne::scan_processing {
namespace {

TEST(OrganiseCloud, PutsEveryReturnOfAScanBackIntoItsCell) {
    for (int points : {181, 361}) {
        geometry::ScannerGeometry g;
        g.points_per_slice = points;
        const geometry::Scan3D scan = test::MakeOfficeScene().Scan(g, {0.3, -0.2, 0.4}, 0.01, 3u);
        const OrganisedCloud organised = OrganiseCloud(geometry::ToRobotCloud(scan), g);
        // The sideways rays (azimuth +-90 deg) point the same way whatever the pitch, so their
        // slice cannot be recovered; every other return lands in its own cell.
        EXPECT_LE(organised.outside_field_of_view + organised.hidden, 2 * g.slices);
        for (std::size_t i = 0; i < scan.CellCount(); ++i) {
            const int ray = static_cast<int>(i) % points;
            if (ray == 0 || ray == points - 1) continue;
            ASSERT_EQ(organised.scan.valid[i], scan.valid[i]) << "cell " << i;
            if (!scan.valid[i]) continue;
            const Eigen::Vector3d expected = geometry::CellPointInRobot(
                scan, static_cast<int>(i) / points, static_cast<int>(i) % points);
            EXPECT_NEAR((organised.scan.cell_points_robot[i].cast<double>() - expected).norm(), 0.0,
                        1e-5);
        }
    }
}

TEST(OrganiseCloud, KeepsTheNearestPointPerCellAndCountsTheRest) {
    geometry::ScannerGeometry g;
    geometry::PointCloud cloud;
    const Eigen::Vector3d axis(g.mount_x_m, 0.0, g.mount_z_m + g.optical_offset_z_m);
    cloud.points = {axis + Eigen::Vector3d(3.0, 0.0, 0.0), axis + Eigen::Vector3d(5.0, 0.0, 0.0),
                    axis + Eigen::Vector3d(-3.0, 0.0, 0.0), axis + Eigen::Vector3d(0.0, 0.0, 0.05)};
    const OrganisedCloud organised = OrganiseCloud(cloud, g);
    EXPECT_EQ(organised.hidden, 1);
    EXPECT_EQ(organised.outside_field_of_view, 2) << "behind the scanner and closer than min range";
    int valid = 0;
    for (std::size_t i = 0; i < organised.scan.CellCount(); ++i) {
        if (!organised.scan.valid[i]) continue;
        ++valid;
        EXPECT_NEAR(organised.scan.range_m[i], 3.0, 1e-3);
    }
    EXPECT_EQ(valid, 1);
}

}  // namespace
}  // namespace ariadne::scan_processing
