#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/PointCloud.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::geometry {

/// Geometry of the pitched 2D scanner (the AIS 3D laser range finder of the paper): a 2D fan of
/// `points_per_slice` rays over `fan_deg`, nodded about a horizontal axis through
/// [pitch_min_deg, pitch_max_deg] in `slices` slices. The pitch axis is mounted at `mount_*` in the
/// robot frame (x forward, y left, z up); the optical centre sits `optical_offset_z_m` above it.
struct ScannerGeometry {
    int points_per_slice = 181;         ///< 181, 361 or 721 rays per slice
    int slices = 256;                   ///< 128 or 256 slices per scan
    double fan_deg = 180.0;             ///< opening angle of the 2D fan, degrees
    double pitch_min_deg = -60.0;       ///< first slice's pitch (negative looks down), degrees
    double pitch_max_deg = 60.0;        ///< last slice's pitch, degrees
    double mount_x_m = 0.15;            ///< pitch axis ahead of the robot centre, m
    double mount_y_m = 0.0;             ///< pitch axis left of the robot centre, m
    double mount_z_m = 0.80;            ///< pitch axis above the floor, m
    double optical_offset_z_m = 0.05;   ///< optical centre above the pitch axis, m
    double min_range_m = 0.10;          ///< shorter returns are invalid, m
    double max_range_m = 32.0;          ///< longer returns or misses are invalid, m
};

/// Checks a geometry; returns one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const ScannerGeometry& geometry);

/// Azimuth in radians of ray `point` within a slice: -fan/2 (right) .. +fan/2 (left).
double RayAzimuthRad(const ScannerGeometry& geometry, int point);

/// Nominal pitch in radians of slice `slice`, evenly spaced from pitch_min to pitch_max.
double NominalSlicePitchRad(const ScannerGeometry& geometry, int slice);

/// Origin of the rays of a slice with the given pitch, in the robot frame, m.
Eigen::Vector3d RayOriginInRobot(const ScannerGeometry& geometry, double pitch_rad);

/// Unit direction of a ray in the robot frame for the given pitch and azimuth.
Eigen::Vector3d RayDirectionInRobot(double pitch_rad, double azimuth_rad);

/// One 3D scan as the scanner delivers it: an organised grid, slice-major
/// (index = slice * points_per_slice + point). Invalid returns keep their cell with valid = 0.
struct Scan3D {
    std::uint64_t sequence = 0;        ///< counts scans of one sensor from 0
    double stamp_start_s = 0.0;        ///< acquisition start, seconds of (simulated) time
    double stamp_end_s = 0.0;          ///< acquisition end, seconds
    ScannerGeometry geometry;
    std::vector<double> slice_pitch_rad;   ///< measured pitch of every slice, rad
    std::vector<float> range_m;            ///< range per cell, m (meaningless where invalid)
    std::vector<float> reflectance;        ///< 0..1 per cell
    std::vector<std::uint8_t> valid;       ///< 1 where the return is valid
    Pose2 T_odom_robot;                    ///< odometry pose of the robot during acquisition
    /// Optional explicit point of every cell in the robot frame, m. Empty for scanners whose
    /// geometry above defines the rays (ours); filled for recorded data sets made with another
    /// scanner model (e.g. 3DTK uos scans), where ranges alone cannot reproduce the points.
    std::vector<Eigen::Vector3f> cell_points_robot;

    std::size_t CellCount() const {
        return static_cast<std::size_t>(geometry.slices) *
               static_cast<std::size_t>(geometry.points_per_slice);
    }
    std::size_t Index(int slice, int point) const {
        return static_cast<std::size_t>(slice) * static_cast<std::size_t>(geometry.points_per_slice) +
               static_cast<std::size_t>(point);
    }
};

/// Allocates an all-invalid grid for the geometry with nominal slice pitches.
Scan3D MakeEmptyScan(const ScannerGeometry& geometry);

/// Checks that the grid sizes agree with the geometry and that valid cells hold finite values;
/// returns one message per problem (empty when consistent).
std::vector<std::string> Validate(const Scan3D& scan);

/// Point of one cell in the robot frame, m (the cell need not be valid).
Eigen::Vector3d CellPointInRobot(const Scan3D& scan, int slice, int point);

/// The valid cells as a cloud in the robot frame, with reflectance.
PointCloud ToRobotCloud(const Scan3D& scan);

/// Applies T_a_b to every point of a cloud given in frame b.
PointCloud TransformCloud(const Eigen::Isometry3d& T_a_b, const PointCloud& cloud_b);

}  // namespace ariadne::geometry
