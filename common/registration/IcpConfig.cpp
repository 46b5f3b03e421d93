#include "registration/IcpConfig.hpp"

#include <cmath>
#include <numbers>

namespace ariadne::registration {

std::string ToString(IcpMethod method) {
    return method == IcpMethod::kPointToPoint ? "point_to_point" : "point_to_plane";
}

bool ParseIcpMethod(const std::string& name, IcpMethod& method) {
    if (name == "point_to_point" || name == "p2p") {
        method = IcpMethod::kPointToPoint;
        return true;
    }
    if (name == "point_to_plane" || name == "p2plane") {
        method = IcpMethod::kPointToPlane;
        return true;
    }
    return false;
}

std::vector<std::string> Validate(const IcpConfig& c) {
    std::vector<std::string> errors;
    const auto require = [&errors](bool ok, const char* message) {
        if (!ok) errors.emplace_back(message);
    };
    require(c.max_iterations >= 1, "icp.max_iterations must be at least 1");
    require(c.final_max_distance_m > 0.0, "icp.final_max_distance_m must be > 0");
    require(c.initial_max_distance_m >= c.final_max_distance_m,
            "icp.initial_max_distance_m must be >= final_max_distance_m");
    require(c.distance_shrink_factor > 0.0 && c.distance_shrink_factor <= 1.0,
            "icp.distance_shrink_factor must be in (0, 1]");
    require(c.convergence_translation_m > 0.0, "icp.convergence_translation_m must be > 0");
    require(c.convergence_rotation_rad > 0.0, "icp.convergence_rotation_rad must be > 0");
    require(c.cycle_window >= 0, "icp.cycle_window must be >= 0");
    require(c.coarse_stride >= 1, "icp.coarse_stride must be at least 1");
    require(c.coarse_looseness >= 1.0, "icp.coarse_looseness must be >= 1");
    require(c.loss_scale_m >= 0.0, "icp.loss_scale_m must be >= 0 (0 = automatic)");
    require(c.ceres_rounds >= 0, "icp.ceres_rounds must be >= 0");
    require(c.ceres_max_iterations >= 1, "icp.ceres_max_iterations must be at least 1");
    require(c.min_source_points >= 3, "icp.min_source_points must be at least 3");
    require(c.min_correspondences >= 3, "icp.min_correspondences must be at least 3");
    require(c.min_inlier_fraction >= 0.0 && c.min_inlier_fraction <= 1.0,
            "icp.min_inlier_fraction must be in [0, 1]");
    require(c.max_correction_translation_m > 0.0, "icp.max_correction_translation_m must be > 0");
    require(c.max_correction_rotation_rad > 0.0, "icp.max_correction_rotation_rad must be > 0");
    require(c.degeneracy_threshold >= 0.0, "icp.degeneracy_threshold must be >= 0");
    require(c.min_residual_sigma_m > 0.0, "icp.min_residual_sigma_m must be > 0");
    require(c.max_facing_angle_rad > 0.0 && c.max_facing_angle_rad <= std::numbers::pi,
            "icp.max_facing_angle_rad must be in (0, pi] rad");
    for (auto& e : Validate(c.free_space)) errors.push_back("icp." + e);
    return errors;
}

}  // namespace ariadne::registration
