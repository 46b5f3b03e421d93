#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Scan3D.hpp"
#include "io/UosReader.hpp"

namespace ariadne::io {

/// How a recorded 3DTK uos scan (another scanner model than ours) becomes an organised
/// geometry::Scan3D with explicit cell points (docs/algorithms.md, "Scan files").
///
/// Frames: the recording frame `rec` is the .3d file's frame converted to ours (UosFrame.hpp;
/// for 3DTK's own data its origin is the scanner). The robot frame lies origin_height_m below
/// it (origin on the floor), and so does the world frame below the recording's world frame:
///   T_world_robot = Tz(h) * T_worldrec_rec * Tz(-h),   p_robot = p_rec + (0, 0, h).
struct RecordedScanConfig {
    int points_per_slice = 0;    ///< grid width; 0 = the file's "W x H" header, else inferred
    int slices = 0;              ///< grid height; 0 = likewise (give both or neither)
    double min_range_m = 0.48;   ///< returns closer to the rec origin are invalid, m (3DTK: 48 cm)
    double max_range_m = 32.70;  ///< returns at least this far are invalid (no return ~32.77 m)
    double origin_height_m = 0.0;  ///< h: rec origin above the floor, m (3dtk-dat: ~0.39; 0 for
                                   ///< scans Ariadne wrote, whose points are in the robot frame)
    /// The odometry of a Scan3D is planar (x, y, yaw). true: the pose's z, roll and pitch are
    /// folded into the cell points, so the planar pose places every point exactly where the
    /// 6-DoF pose does. false: they are dropped (points stay as recorded, in the robot frame).
    bool absorb_tilt = true;
};

/// One message per violated constraint (empty when valid).
std::vector<std::string> Validate(const RecordedScanConfig& config);

/// A recorded scan ready to be served: every cell of the file kept, invalid ones marked.
struct RecordedScan {
    /// Organised grid (slice = file line block, point = position in it), range_m = distance
    /// from the rec origin, reflectance from a 4th column (0 without), cell_points_robot set,
    /// slice_pitch_rad estimated from the points, T_odom_robot = the planar part of
    /// T_world_robot. sequence and stamps are left 0 for the sensor to fill.
    geometry::Scan3D scan;
    Eigen::Isometry3d T_world_robot = Eigen::Isometry3d::Identity();  ///< the full 6-DoF pose
    double z_m = 0.0;       ///< what the planar pose leaves out: height of the robot frame, m
    double roll_rad = 0.0;  ///< and its roll and pitch (ToRpy convention), rad
    double pitch_rad = 0.0;
    std::size_t invalid_cells = 0;
    bool grid_inferred = false;  ///< the grid came from the azimuth pattern (no header, no config)
    std::string error;           ///< "file: ..." on failure

    bool ok() const { return error.empty(); }
};

/// Converts a scan read by ReadUosScan (with a ReaderConfig that drops nothing, the default)
/// and its pose. `file` names it in messages. The grid is, in order: config's, the header's,
/// or the one the azimuths imply (a pitched 2D scanner sweeps right to left within a slice, so
/// the azimuth jumps back at every slice start); the point count must fill it exactly.
RecordedScan ToRecordedScan(const UosScan& uos, const std::string& file,
                            const RecordedScanConfig& config = {});

/// Points per slice of a cloud from a pitched 2D scanner (rec frame, x forward, y left), found
/// from the azimuth resets; 0 when the resets are not evenly spaced or do not divide the cloud.
int InferPointsPerSlice(const std::vector<Eigen::Vector3d>& points_rec);

}  // namespace ariadne::io
