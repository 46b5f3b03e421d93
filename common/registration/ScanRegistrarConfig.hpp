#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "registration/IcpConfig.hpp"
#include "registration/Normals.hpp"
#include "registration/PoseGraph.hpp"
#include "registration/PoseRecovery.hpp"
#include "registration/VoxelHashMap.hpp"

namespace ariadne::registration {

/// When the pose graph over overlapping scan pairs is optimised.
enum class PoseGraphMode : std::uint8_t {
    kOff,            ///< never (scans are not kept; OptimizeGraph() reports that)
    kAfterEachScan,  ///< after every AddScan
    kAtEnd,          ///< only when OptimizeGraph() is called
};

/// "off", "after_each_scan", "at_end".
std::string ToString(PoseGraphMode mode);

/// ICP settings for a scan against the map: the correspondence distance starts at 0.9 m (served
/// by the coarsest level of the default map) and shrinks to 0.1 m (the finest level's spacing).
IcpConfig ScanToMapIcpDefaults();

/// ICP settings for the pose graph's pairwise edges between already registered scans.
IcpConfig PairEdgeIcpDefaults();

/// Settings of ScanRegistrar. Distances in metres.
struct ScanRegistrarConfig {
    double insert_voxel_m = 0.1;  ///< scans are reduced to this for the map and graph edges, m
    double source_voxel_m = 0.3;  ///< ... and to this for registration against the map, m
    std::size_t source_min_points =
        3000;  ///< below this, a finer source voxel is used (small rooms)
    Eigen::Vector3d viewpoint_robot = {
        0.15, 0.0, 0.85};  ///< sensor origin for orienting normals, robot frame, m
    NormalConfig normals = {20, 0.5, 0.3, 0.9, 87.0};
    VoxelMapConfig map;
    IcpConfig icp = ScanToMapIcpDefaults();
    /// After a failed scan-to-map registration: the wide search around the guess, as wide as the
    /// odometry's drift since the last registered scan (RecoverPose).
    PoseRecoveryConfig recovery;
    bool insert_unregistered_scans = false;  ///< add a scan whose registration failed at its guess
    PoseGraphMode graph_mode = PoseGraphMode::kOff;
    PoseGraphConfig graph;
    IcpConfig pair_icp = PairEdgeIcpDefaults();
    double graph_max_pair_distance_m = 8.0;  ///< scans closer than this are tried as graph pairs, m
    int graph_max_pairs_per_scan = 8;        ///< at most this many (the nearest) per new scan
    double graph_min_inlier_fraction = 0.3;  ///< a pairwise edge needs this much overlap
    double rebuild_translation_m = 0.005;  ///< the map is rebuilt when the graph moves a scan more,
    double rebuild_rotation_rad = 0.001;   ///< ... or turns it more than this
};

/// Checks the configuration and its parts; one message per problem (empty when valid).
std::vector<std::string> Validate(const ScanRegistrarConfig& config);

}  // namespace ariadne::registration
