#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/TrajectoryCsv.hpp"
#include "geometry/Pose2.hpp"
#include "mapping/MultiSliceMap.hpp"

namespace ariadne::evaluation {

/// One scan of report.json: its registered pose and, in simulation, the true one (world frame).
struct ScanPoses {
    std::size_t index = 0;
    geometry::Pose2 T_map_robot;                   ///< registered_pose
    std::optional<geometry::Pose2> T_world_robot;  ///< true_pose, null on real runs
};

/// The files of a run folder that the evaluation reads (docs/mission.md), world frame, m.
struct RunFiles {
    nlohmann::json report;                  ///< report.json as read
    std::vector<ScanPoses> scans;           ///< report.json's scans[]
    mapping::MapSnapshot map;               ///< map.geojson
    std::vector<Eigen::Vector3d> cloud;     ///< cloud.ply's points
    std::vector<TrajectoryRow> trajectory;  ///< trajectory.csv
};

/// The run's files, or every problem found (each naming the file and the line or JSON field).
struct RunFilesResult {
    RunFiles files;
    std::vector<std::string> errors;

    bool ok() const { return errors.empty(); }
};

/// Reads report.json, map.geojson, cloud.ply and trajectory.csv from dir.
RunFilesResult ReadRunFiles(const std::filesystem::path& dir);

/// Parses report.json's text: valid JSON with an object "summary" and an array "scans" whose rows
/// hold index, registered_pose {x_m, y_m, yaw_rad} and true_pose (the same, or null). Errors
/// are "<name>: <JSON pointer>: <what>" or "<name>: <parser's message with line and column>".
std::vector<std::string> ParseReport(const std::string& text, const std::string& name,
                                     nlohmann::json* report, std::vector<ScanPoses>* scans);

}  // namespace ariadne::evaluation
