#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "geometry/PointCloud.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::mission {

/// Which returns the rollout keeps clear of besides the map and the boxes (ReturnObstacles).
struct ReturnObstacleConfig {
    bool enabled = true;
    double cell_m = 0.05;        ///< returns are pooled in square cells this wide, m
    double z_min_m = 0.10;       ///< returns from this height above the floor ..., m
    double z_max_m = 0.90;       ///< ... up to the robot's height count, m
    double max_range_m = 8.0;    ///< only returns this close to their scanner (xy), m
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const ReturnObstacleConfig& config);

/// Every registered return in the robot's height band, pooled in cells, as obstacles for the
/// rollout (docs/mission.md, "Returns as obstacles"). The map's free space only grows (the
/// union keeps what any scan called free), so a scan that cut a door jamb short leaves the
/// jamb's corner free for good, though later scans measured it; a return is a surface whatever
/// the polygons say. Each cell holding returns becomes a 1 cm segment at their mean (map frame).
class ReturnObstacles {
  public:
    explicit ReturnObstacles(const ReturnObstacleConfig& config = {}) : config_(config) {}

    /// Adds the returns of one scan (map frame) taken at scanner_xy (map frame, m).
    void AddScan(const geometry::PointCloud& cloud_map, const Eigen::Vector2d& scanner_xy);

    /// One short segment per occupied cell, map frame.
    std::vector<geometry::LabeledSegment> Segments() const;

    std::size_t NumCells() const { return cells_.size(); }

  private:
    struct Cell {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        int count = 0;
    };
    ReturnObstacleConfig config_;
    std::unordered_map<std::int64_t, Cell> cells_;
};

}  // namespace ariadne::mission
