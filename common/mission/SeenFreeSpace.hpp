#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/Scan3D.hpp"

namespace ariadne::mission {

/// Which points count as seen free (SeenFreeSpace).
struct SeenFreeConfig {
    bool enabled = true;       ///< false: objects keep what their views could not rule out
    double margin_m = 0.10;    ///< a point is free when it lies this far short of the returns, m
    /// A ray whose return lies on the floor (below floor_band_m) passed every point above the
    /// floor band before it: such a point needs only floor_margin_m of range to spare. Without
    /// this, a point 5 cm above the floor is seen free only by rays that meet the floor at
    /// least 10 cm further on, i.e. from more than about 1.4 m away at the scanner's height. m
    double floor_band_m = 0.05;  ///< the mission sets it to the scan processing's floor band
    double floor_margin_m = 0.02;  ///< m
    double max_range_m = 8.0;  ///< only points this close (xy) to a scanner are tested, m
    double z_step_m = 0.05;    ///< vertical spacing of the points tested in a column, m
    double cell_m = 0.05;      ///< object regions are cut in square cells this wide, m
};

/// Field-named messages for every invalid value; empty when valid.
std::vector<std::string> Validate(const SeenFreeConfig& config);

/// The space the scans saw through, kept as each scan's range image (docs/algorithms.md,
/// "Seen free space"). A point is seen free by a scan when it lies in the scan's field of view
/// and short, by margin_m, of the returns of the four rays around its direction (all four
/// valid; by floor_margin_m for a return on the floor and a point above the floor band): the
/// beams passed it. A return is an obstacle, so an object's own returns are never
/// free; a thin plate is caught because the points below it lie in its shadow. Scans with
/// explicit cell points (recorded data of other scanners) add nothing. Map frame.
class SeenFreeSpace {
  public:
    explicit SeenFreeSpace(const SeenFreeConfig& config = {}) : config_(config) {}

    /// Keeps the scan's ranges; T_map_robot is its registered pose (floor at z = 0).
    void AddScan(const geometry::Scan3D& scan, const Eigen::Isometry3d& T_map_robot);

    /// Whether some scan saw p_map free.
    bool PointFree(const Eigen::Vector3d& p_map) const;

    /// Whether every point of the column at xy from z_min_m to z_max_m (z_step_m apart, both
    /// ends included) was seen free, each by some scan.
    bool ColumnFree(const Eigen::Vector2d& xy_m, double z_min_m, double z_max_m) const;

    /// How many of the scans first_scan .. NumScans() - 1 (in the order added) saw p_map free.
    int CountFree(const Eigen::Vector3d& p_map, std::size_t first_scan) const;

    std::size_t NumScans() const { return scans_.size(); }

  private:
    struct Kept {
        geometry::Scan3D scan;  // ranges, validity, pitches and geometry; no reflectance
        Eigen::Isometry3d T_robot_map;
        Eigen::Isometry3d T_map_robot;
        Eigen::Vector2d scanner_xy_m;
    };
    bool FreeIn(const Kept& kept, const Eigen::Vector3d& p_map) const;

    SeenFreeConfig config_;
    std::vector<Kept> scans_;
};

}  // namespace ariadne::mission
