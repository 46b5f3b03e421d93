#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"
#include "mapping/MultiSliceMap.hpp"
#include "mission/MissionRecord.hpp"

namespace ariadne::mission {

/// Creates the folder (and scans/, images/) and checks that a file can be written in it; an
/// error message naming the folder, empty on success.
std::string PrepareOutputDir(const std::filesystem::path& dir);

/// report.json (ReportToJson, indented). Error message or empty.
std::string WriteReport(const std::filesystem::path& path, const MissionRecord& record);

/// Binary little-endian PLY with float x y z (map frame, m) and float reflectance per vertex.
std::string WritePly(const std::filesystem::path& path, const geometry::PointCloud& cloud);

/// One scan in 3DTK's uos layout (io/UosWriter.hpp): scanNNN.3d (the organised grid, "W x H"
/// header, one "x y z reflectance" line per cell, invalid cells "0 0 0 0"; cm, 3DTK's
/// left-handed y-up frame, the robot frame), scanNNN.pose (odometry: translation cm, Euler deg)
/// and scanNNN.frames (the registered pose as a column-major 4x4 in cm, colour 2). NNN = index.
std::string WriteUosScan(const std::filesystem::path& dir, std::size_t index,
                         const geometry::Scan3D& scan, const geometry::Pose2& T_odom_robot,
                         const geometry::Pose2& T_map_robot);

/// trajectory.csv: stamp_s, true x y yaw, odometry x y yaw, corrected x y yaw (m, rad).
std::string WriteTrajectoryCsv(const std::filesystem::path& path,
                               const std::vector<TrajectorySample>& trajectory);

/// The scan's reflectance as an 8-bit grey PNG: one row per slice (top = highest pitch), one
/// column per point of a slice; invalid cells black.
std::string WriteReflectancePng(const std::filesystem::path& path, const geometry::Scan3D& scan);

/// map.png: the first slice of the map (free space, seen/unseen edges, viewpoints) with the
/// true driven path as blue dots and the object boxes as green outlines (map frame).
std::string WriteMapPng(const std::filesystem::path& path, const mapping::MapSnapshot& map,
                        const std::vector<TrajectorySample>& trajectory,
                        const std::vector<geometry::OrientedBox>& boxes);

}  // namespace ariadne::mission

namespace ariadne::mission {

/// The per-scan files of scan `index` in dir (prepared with PrepareOutputDir): scans/scanNNN.*
/// (WriteUosScan of the scan's robot-frame cloud) and images/scanNNN.png (WriteReflectancePng).
/// Shared by the in-process mission and ariadne-mapper; returns one message per failure.
std::vector<std::string> WriteScanOutputs(const std::filesystem::path& dir, std::size_t index,
                                          const geometry::Scan3D& scan,
                                          const geometry::Pose2& T_odom_robot,
                                          const geometry::Pose2& T_map_robot);

/// The end-of-mission files in dir: report.json, cloud.ply, map.geojson, map.png,
/// trajectory.csv, objects.json (the object boxes, map frame, as `ariadne plan --boxes` reads). Writes every one it can; returns one message per failure.
std::vector<std::string> WriteFinalOutputs(const std::filesystem::path& dir,
                                           const MissionRecord& record,
                                           const mapping::MapSnapshot& map,
                                           const std::vector<geometry::OrientedBox>& boxes,
                                           const geometry::PointCloud& cloud_map);

}  // namespace ariadne::mission
