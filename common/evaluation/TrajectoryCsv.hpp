#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/Pose2.hpp"

namespace ariadne::evaluation {

/// One row of a run's trajectory.csv (docs/mission.md): sim time and three poses (m, rad).
struct TrajectoryRow {
    double stamp_s = 0.0;
    geometry::Pose2 T_world_robot;  ///< ground truth
    geometry::Pose2 T_odom_robot;   ///< raw odometry
    geometry::Pose2 T_map_robot;    ///< corrected
};

/// trajectory.csv read back, or why not.
struct TrajectoryCsvResult {
    std::vector<TrajectoryRow> rows;
    std::string error;  ///< "<file>:<line>: <what>" (or "<file>: <what>"); rows empty then

    bool ok() const { return error.empty(); }
};

/// Parses the layout mission::WriteTrajectoryCsv writes: the header line `stamp_s,true_x_m,...,
/// corrected_yaw_rad` (checked column by column), then 10 finite numbers per line with
/// non-decreasing stamps. `name` stands for the file in messages.
TrajectoryCsvResult ParseTrajectoryCsv(const std::string& text, const std::string& name);

/// Reads and parses a file; a missing or unreadable file is an error naming it.
TrajectoryCsvResult ReadTrajectoryCsv(const std::filesystem::path& path);

}  // namespace ariadne::evaluation
