#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "registration/IcpResult.hpp"
#include "registration/PoseGraph.hpp"
#include "registration/ScanRegistrarConfig.hpp"
#include "registration/VoxelHashMap.hpp"

namespace ariadne::registration {

/// What ScanRegistrar::AddScan did with one scan.
struct ScanRegistration {
    std::size_t scan_index = 0;  ///< 0 for the first scan, which defines the map
    bool first_scan = false;
    bool registered = false;  ///< the pose comes from a converged registration (or first scan)
    bool added_to_map = false;
    Eigen::Isometry3d T_map_robot_guess = Eigen::Isometry3d::Identity();  ///< the odometry guess
    /// The registered pose (after the pose graph when it ran); the guess when registration failed.
    Eigen::Isometry3d T_map_robot = Eigen::Isometry3d::Identity();
    /// Pose correction T_map_robot * T_map_robot_guess^-1 (map frame): the motor component
    /// left-multiplies its odometry poses with it. Identity when registration failed.
    Eigen::Isometry3d T_correction = Eigen::Isometry3d::Identity();
    IcpResult icp;  ///< the scan-to-map registration (default for the first scan)
    /// The wide search, when the registration from the guess failed (`recovery.attempted`); when
    /// it recovered the pose, `icp` is its accepted result.
    PoseRecovery recovery;
    std::size_t source_points = 0;     ///< points registered (after downsampling)
    std::size_t map_points_added = 0;  ///< points the map's finest level took from this scan
    std::size_t map_points = 0;        ///< points at the map's finest level after this scan
    bool graph_optimized = false;
    PoseGraphResult graph;  ///< when the pose graph ran after this scan
    std::size_t graph_edges_added = 0;
    bool map_rebuilt = false;  ///< the graph moved poses and the map was rebuilt from the scans
    std::string message;
};

/// Scan-to-map registration for the mapper: each scan (robot frame) is registered from its
/// odometry guess against the union of all scans registered before it (3DTK's metascan), kept as
/// an incrementally grown VoxelHashMap, and then added to that map. Optionally a pose graph over
/// overlapping scan pairs (pairwise ICP edges weighted by their Hessians, first pose fixed) is
/// optimised after each scan or at the end; when it moves poses, the map is rebuilt from the kept
/// scans. When the registration from the guess fails, a wide search around it (RecoverPose) as
/// wide as the odometry's drift since the last registered scan (the guesses' increments summed:
/// distance and turn) may recover the pose; else the guess is kept. Not thread-safe; owns all its
/// data.
class ScanRegistrar {
  public:
    explicit ScanRegistrar(ScanRegistrarConfig config = {});
    ~ScanRegistrar();
    ScanRegistrar(const ScanRegistrar&) = delete;
    ScanRegistrar& operator=(const ScanRegistrar&) = delete;

    /// Registers a scan given in the robot frame (m) from T_map_robot_guess and adds it to the map.
    ScanRegistration AddScan(const geometry::PointCloud& cloud_robot,
                             const Eigen::Isometry3d& T_map_robot_guess);

    /// Optimises the pose graph now (modes kAfterEachScan and kAtEnd); rebuilds the map if poses
    /// moved beyond the rebuild thresholds. With kOff, reports that no scans were kept.
    PoseGraphResult OptimizeGraph();

    /// Scans added so far (registered or not).
    std::size_t NumScans() const;
    /// T_map_robot of every scan added, in order (the guess for scans that were not registered).
    std::vector<Eigen::Isometry3d> Poses() const;
    /// The map (map frame), owned by the registrar.
    const VoxelHashMap& Map() const;
    /// The pose graph's edges so far (empty with kOff).
    const std::vector<PoseGraphEdge>& GraphEdges() const;
    /// The configuration the registrar was built with.
    const ScanRegistrarConfig& config() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ariadne::registration
