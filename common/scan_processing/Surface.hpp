#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "scan_processing/PlaneFit.hpp"
#include "scan_processing/SliceLineDetector.hpp"
#include "scan_processing/SurfaceMerger.hpp"

namespace ariadne::scan_processing {

/// What a surface is taken to be.
enum class SurfaceClass { kFloor, kCeiling, kWall, kOther };

/// Lower-case name of a class ("floor", "ceiling", "wall", "other").
std::string_view ToString(SurfaceClass surface_class);

/// A planar patch with its extent, in the level frame (robot frame levelled onto the floor), m.
/// For vertical surfaces major_axis is the horizontal direction in the plane, so that
/// 2 * half_extent_major_m is the length of a wall; otherwise it is the direction of largest
/// spread. The extent rectangle (center_m +- half extents along the axes) and the outline hold
/// the surface's line endpoints.
struct Surface {
    SurfaceClass surface_class = SurfaceClass::kOther;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();      ///< unit, facing the scanner
    double offset_m = 0.0;                                  ///< normal . x = offset on the plane
    Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();   ///< mean of its points
    Eigen::Vector3d center_m = Eigen::Vector3d::Zero();     ///< centre of the extent rectangle
    Eigen::Vector3d major_axis = Eigen::Vector3d::UnitX();  ///< unit, in the plane
    Eigen::Vector3d minor_axis = Eigen::Vector3d::UnitY();  ///< unit, in the plane
    double half_extent_major_m = 0.0;
    double half_extent_minor_m = 0.0;
    double z_min_m = 0.0;  ///< lowest line endpoint
    double z_max_m = 0.0;  ///< highest line endpoint
    double area_m2 = 0.0;  ///< area of the outline
    double rms_m = 0.0;    ///< RMS distance of its points to the plane
    int num_points = 0;
    int first_slice = 0;     ///< lowest slice index of its lines
    int last_slice = 0;      ///< highest slice index of its lines
    std::vector<int> lines;  ///< indices of its lines
    std::vector<Eigen::Vector3d>
        outline;          ///< convex hull of its line endpoints, counter-clockwise about normal
    int wall_group = -1;  ///< coplanar vertical group it belongs to, -1: none
    geometry::PointMoments moments;  ///< of its points
};

/// True when the surface's normal lies within tolerance_deg of the vertical (horizontal patch).
bool IsHorizontal(const Surface& surface, double tolerance_deg);

/// True when the surface's normal lies within tolerance_deg of the floor plane (vertical patch).
bool IsVertical(const Surface& surface, double tolerance_deg);

/// Fits, orients and measures a merged surface; `viewpoint` is the scanner position in the
/// frame of the lines (the normal is turned towards it). vertical_tolerance_deg decides which
/// surfaces get a horizontal major axis.
Surface DescribeSurface(const MergedSurface& merged, const std::vector<SliceLine>& lines,
                        const Eigen::Vector3d& viewpoint, double vertical_tolerance_deg);

}  // namespace ariadne::scan_processing
