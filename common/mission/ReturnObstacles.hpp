#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "geometry/PointCloud.hpp"
#include "geometry/Polygon2.hpp"
#include "mission/SeenFreeSpace.hpp"

namespace ariadne::mission {

/// Which returns the rollout keeps clear of besides the map and the boxes (ReturnObstacles).
struct ReturnObstacleConfig {
    bool enabled = true;
    double cell_m = 0.05;        ///< returns are pooled in square cells this wide, m
    double z_min_m = 0.10;       ///< returns from this height above the floor ..., m
    double z_max_m = 0.90;       ///< ... up to the robot's height count, m
    double max_range_m = 8.0;    ///< only returns this close to their scanner (xy), m
    /// Cells that other scans saw through are forgotten (ReturnObstacles::CountSeenThrough): a
    /// cell stays an obstacle while hit_log_odds times the scans that hit it exceeds
    /// pass_log_odds times the scans whose beams passed its returns (SeenFreeSpace). The
    /// defaults are the inverse sensor model of occupancy grid mapping with p = 0.7 for a hit and
    /// p = 0.4 for a pass (Thrun, Burgard, Fox, Probabilistic Robotics, 9.2): log(0.7 / 0.3) and
    /// log(0.6 / 0.4), so one hit outweighs two passes and falls to three.
    bool forget_seen_through = true;
    double hit_log_odds = 0.847;
    double pass_log_odds = 0.405;
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const ReturnObstacleConfig& config);

/// Every registered return in the robot's height band, pooled in cells, as obstacles for the
/// rollout (docs/mission.md, "Returns as obstacles"). The map's free space only grows (the
/// union keeps what any scan called free), so a scan that cut a door jamb short leaves the
/// jamb's corner free for good, though later scans measured it; a return is a surface whatever
/// the polygons say. Each cell holding returns becomes a 1 cm segment at their mean (map frame).
/// But a scan registered a few degrees off puts the walls it saw 3 m away 0.2 m beside them, in
/// doors, and such returns would block them for good: a cell whose returns the beams of other
/// scans passed is weighed as in an occupancy grid and forgotten when the passes outweigh the
/// hits (ReturnObstacleConfig::forget_seen_through).
class ReturnObstacles {
  public:
    explicit ReturnObstacles(const ReturnObstacleConfig& config = {}) : config_(config) {}

    /// Adds the returns of one scan (map frame) taken at scanner_xy (map frame, m).
    void AddScan(const geometry::PointCloud& cloud_map, const Eigen::Vector2d& scanner_xy);

    /// Counts, for every cell, the scans of `seen` not counted before that saw the mean of its
    /// returns free (every scan for a new cell, the newest for the others). Returns the cells
    /// forgotten by this call.
    std::size_t CountSeenThrough(const SeenFreeSpace& seen);

    /// One short segment per cell still taken for an obstacle, map frame.
    std::vector<geometry::LabeledSegment> Segments() const;

    std::size_t NumCells() const { return cells_.size(); }
    /// Cells whose passes outweigh their hits now.
    std::size_t NumForgotten() const;

  private:
    struct Cell {
        Eigen::Vector2d sum = Eigen::Vector2d::Zero();
        double sum_z = 0.0;
        int count = 0;
        int hit_scans = 0;            // scans with returns in the cell
        int pass_scans = 0;           // scans that saw the returns' mean free
        std::size_t hit_by = 0;       // 1 + the index of the last scan that hit it
        std::size_t tested_up_to = 0;  // scans of SeenFreeSpace counted for passes
    };
    bool Obstacle(const Cell& cell) const;

    ReturnObstacleConfig config_;
    std::unordered_map<std::int64_t, Cell> cells_;
    std::size_t scans_ = 0;
};

}  // namespace ariadne::mission
