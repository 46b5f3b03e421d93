#pragma once

#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"

namespace ariadne::scan_processing {

/// An unorganised cloud put back on the grid of a pitched scanner.
struct OrganisedCloud {
    geometry::Scan3D scan;          ///< cell_points_robot filled; one return per cell at most
    int outside_field_of_view = 0;  ///< points outside the pitch/fan range or range limits
    int non_finite = 0;             ///< points with NaN or infinite coordinates
    int hidden = 0;                 ///< points that fell into a cell holding a nearer point
};

/// Bins a robot-frame cloud into the slices and rays of `geometry` as seen from its pitch axis
/// (the inverse of the ray model of geometry::RayDirectionInRobot), keeping the nearest point
/// per cell as a z-buffer would. Lets the organised pipeline run on PLY clouds of one scan.
OrganisedCloud OrganiseCloud(const geometry::PointCloud& cloud_robot,
                             const geometry::ScannerGeometry& geometry);

}  // namespace ariadne::scan_processing
