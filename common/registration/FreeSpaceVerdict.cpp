#include "registration/FreeSpaceVerdict.hpp"

#include <algorithm>
#include <cstdio>

namespace ariadne::registration {

void RejectIfContradicted(const SourceRangeImage& source_view,
                          const std::vector<Eigen::Vector3d>& target_points,
                          const std::vector<Eigen::Vector3d>& target_normals,
                          const Eigen::Isometry3d& guess, const IcpConfig& config,
                          IcpResult& result) {
    const bool kept =
        result.status == IcpStatus::kConverged || result.status == IcpStatus::kMaxIterations;
    if (!kept || !config.free_space.enabled) return;
    result.free_space = CheckFreeSpace(
        source_view, target_points, target_normals, result.T_target_source,
        std::max(config.final_max_distance_m, config.free_space.min_margin_m), config.free_space);
    const FreeSpaceCheck& c = result.free_space;
    if (!c.available || c.contradiction <= config.free_space.max_contradiction) return;
    char buffer[320];
    std::snprintf(buffer, sizeof(buffer),
                  "inconsistent with the source's free space: %.1f%% of the target points it "
                  "could see (%zu of %zu) lie more than %.3f m in front of its returns, limit "
                  "%.1f%% (a wrong local minimum)",
                  100.0 * c.contradiction, c.violations, c.violations + c.confirmed, c.margin_m,
                  100.0 * config.free_space.max_contradiction);
    result.status = IcpStatus::kInconsistent;
    result.converged = false;
    result.T_target_source = guess;
    result.message = std::string(buffer) + "; " + result.message;
}

}  // namespace ariadne::registration
