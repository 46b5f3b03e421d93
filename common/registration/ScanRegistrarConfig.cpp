#include "registration/ScanRegistrarConfig.hpp"

namespace ariadne::registration {

std::string ToString(PoseGraphMode mode) {
    switch (mode) {
        case PoseGraphMode::kOff:
            return "off";
        case PoseGraphMode::kAfterEachScan:
            return "after_each_scan";
        case PoseGraphMode::kAtEnd:
            return "at_end";
    }
    return "unknown";
}

IcpConfig ScanToMapIcpDefaults() {
    IcpConfig c;
    c.initial_max_distance_m = 0.9;
    c.final_max_distance_m = 0.1;
    c.min_inlier_fraction = 0.2;
    return c;
}

IcpConfig PairEdgeIcpDefaults() {
    IcpConfig c;
    c.initial_max_distance_m = 0.3;
    c.final_max_distance_m = 0.1;
    c.max_correction_translation_m = 0.5;
    c.max_correction_rotation_rad = 0.2;
    return c;
}

std::vector<std::string> Validate(const ScanRegistrarConfig& c) {
    std::vector<std::string> errors;
    if (!(c.insert_voxel_m > 0.0)) errors.push_back("insert_voxel_m must be > 0");
    if (!(c.source_voxel_m >= c.insert_voxel_m))
        errors.push_back("source_voxel_m must be >= insert_voxel_m");
    if (!c.viewpoint_robot.allFinite()) errors.push_back("viewpoint_robot must be finite");
    if (!(c.graph_max_pair_distance_m > 0.0))
        errors.push_back("graph_max_pair_distance_m must be > 0");
    if (c.graph_max_pairs_per_scan < 1)
        errors.push_back("graph_max_pairs_per_scan must be at least 1");
    if (!(c.graph_min_inlier_fraction >= 0.0 && c.graph_min_inlier_fraction <= 1.0)) {
        errors.push_back("graph_min_inlier_fraction must be in [0, 1]");
    }
    if (!(c.rebuild_translation_m >= 0.0) || !(c.rebuild_rotation_rad >= 0.0)) {
        errors.push_back("rebuild thresholds must be >= 0");
    }
    const auto append = [&errors](const std::vector<std::string>& more, const char* prefix) {
        for (const auto& e : more) errors.push_back(prefix + e);
    };
    append(Validate(c.normals), "");
    append(Validate(c.map), "");
    append(Validate(c.icp), "");
    append(Validate(c.recovery), "");
    append(Validate(c.graph), "");
    append(Validate(c.pair_icp), "pair ");
    if (c.icp.final_max_distance_m > c.map.voxel_size_m + 1e-9) {
        errors.push_back(
            "icp.final_max_distance_m must be at most map.voxel_size_m (the finest map level's "
            "reach)");
    }
    return errors;
}

}  // namespace ariadne::registration
