#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"
#include "io/WriteResult.hpp"

namespace ariadne::io {

/// How the uos writers format a scan (3DTK's conventions, UosFrame.hpp).
struct UosWriteOptions {
    /// Add reflectance (0..1) as a 4th column: 3DTK then reads the file with `-f uosr`; without
    /// it the file is plain `-f uos` (3DTK's uos reader refuses a 4th column).
    bool reflectance = true;
    int decimals = 4;  ///< digits after the point of the cm values (4 = 1 um), 0..8
};

/// One message per violated constraint (empty when valid).
std::vector<std::string> Validate(const UosWriteOptions& options);

/// dir/scanNNN.3d, dir/scanNNN.pose, dir/scanNNN.frames: NNN has at least three digits (as
/// 3DTK numbers scans), e.g. scan007; index >= 0.
std::filesystem::path UosScanPath(const std::filesystem::path& dir, int index);
std::filesystem::path UosPosePath(const std::filesystem::path& dir, int index);
std::filesystem::path UosFramesPath(const std::filesystem::path& dir, int index);

/// Writes an organised scan as a uos `.3d` file: the first line "W x H" (points_per_slice x
/// slices; 3DTK skips such a header, ReadUosScan reports it as grid_width/grid_height), then one
/// line per cell, slice-major, with the cell's point in the ROBOT frame (CellPointInRobot)
/// converted to 3DTK's frame in cm. Invalid cells keep their line as "0 0 0" (reflectance 0):
/// the grid survives, and any minimum-range filter (3DTK's dat/config.ini: min 48 cm) drops
/// them. Replaces an existing file.
WriteResult WriteUos3d(const std::filesystem::path& file, const geometry::Scan3D& scan,
                       const UosWriteOptions& options = {});

/// Writes an unorganised cloud (points in the scan's own frame, m) as a uos `.3d` file without
/// a header, one line per point; reflectance is written when the cloud has it and
/// options.reflectance is set.
WriteResult WriteUos3d(const std::filesystem::path& file, const geometry::PointCloud& cloud_scan,
                       const UosWriteOptions& options = {});

/// Writes a `.pose` file: T_world_scan (ours, m) as 3DTK reads it, line 1 the translation in
/// cm, line 2 the Euler angles in degrees (EulerToMatrix4's convention), both in 3DTK's frame.
/// 3DTK keeps only 6 numbers, so the pose must be rigid.
WriteResult WriteUosPose(const std::filesystem::path& file, const Eigen::Isometry3d& T_world_scan);

/// Writes a slam6d `.frames` file: one line per pose, the 16 numbers of T_world_scan in 3DTK's
/// frame (cm, column-major) and the tag (slam6d's colour/algorithm type; the last line is the
/// final registration), at full double precision. tags is empty (all 0) or as long as the poses.
WriteResult WriteUosFrames(const std::filesystem::path& file,
                           const std::vector<Eigen::Isometry3d>& T_world_scan,
                           const std::vector<int>& tags = {});

/// The files of scan `index` in dir: scanNNN.3d (WriteUos3d of the organised scan) and
/// scanNNN.pose with T_world_robot (the scan's points are in the robot frame). Creates dir.
WriteResult WriteUosScan(const std::filesystem::path& dir, int index, const geometry::Scan3D& scan,
                         const Eigen::Isometry3d& T_world_robot,
                         const UosWriteOptions& options = {});

}  // namespace ariadne::io
