#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {

/// Where a scan was taken from, in the map frame: the scanner's pitch axis projected onto the
/// floor, the heading of the centre of its fan and the fan's opening. A fan of 2 pi or more is a
/// full circle (no apex in the polygon).
struct SliceViewpoint {
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< scanner position, map frame, m
    double heading_rad = 0.0;                    ///< direction of the fan's centre, map frame, rad
    double fan_rad = geometry::DegToRad(180.0);  ///< opening angle of the fan, rad
    double ray_step_rad = 0.0;  ///< angle between neighbouring rays (0: unknown), rad
};

/// The viewpoint of a scanner with `geometry` on a robot at T_map_robot (registered pose).
SliceViewpoint MakeViewpoint(const Eigen::Isometry3d& T_map_robot,
                             const geometry::ScannerGeometry& geometry);

/// A horizontal slice as a 2D scan: points of one band, map frame, sorted by bearing around the
/// viewpoint (the paper's "2D scan-like" slice). All vectors have the same size.
struct Slice2D {
    SliceSpec spec;
    SliceViewpoint viewpoint;
    std::vector<Eigen::Vector2d> points_m;  ///< x, y in the map frame, m
    std::vector<double> bearing_rad;        ///< relative to viewpoint.heading_rad, increasing, rad
    std::vector<double> range_m;            ///< horizontal distance to the viewpoint, m
    std::size_t rejected_height = 0;        ///< points outside the band
    std::size_t rejected_range = 0;    ///< points in the band nearer than min or beyond max range
    std::size_t rejected_fan = 0;      ///< points in the band outside the fan (+ margin)
    std::size_t rejected_invalid = 0;  ///< non-finite points

    std::size_t size() const { return points_m.size(); }
    bool empty() const { return points_m.empty(); }
};

/// Cuts the band `spec` out of a registered cloud (map frame, z up, floor z = 0): keeps points
/// whose z lies in [height - half, height + half], whose horizontal range lies in [min, max] and
/// whose bearing lies within the fan (+ margin). Invalid returns must not be in the cloud
/// (max-range misses are not points); non-finite points are counted and dropped.
Slice2D ExtractSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                     const SliceSpec& spec, const SliceConfig& config);

}  // namespace ariadne::mapping
