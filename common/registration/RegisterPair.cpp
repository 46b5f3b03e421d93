#include "registration/RegisterPair.hpp"

#include <optional>

#include "registration/CheckedAlign.hpp"
#include "registration/PointCloudTarget.hpp"
#include "registration/VoxelDownsample.hpp"

namespace ariadne::registration {

std::vector<std::string> Validate(const PairRegistrationConfig& config) {
    std::vector<std::string> errors;
    if (!(config.voxel_m >= 0.0)) errors.push_back("voxel_m must be >= 0 (0 = no downsampling)");
    if (!config.target_viewpoint.allFinite()) errors.push_back("target_viewpoint must be finite");
    if (!config.source_viewpoint.allFinite()) errors.push_back("source_viewpoint must be finite");
    for (auto& e : Validate(config.normals)) errors.push_back(std::move(e));
    for (auto& e : Validate(config.icp)) errors.push_back(std::move(e));
    for (auto& e : Validate(config.noise)) errors.push_back(std::move(e));
    return errors;
}

PairRegistrationResult RegisterPair(const geometry::PointCloud& source,
                                    const geometry::PointCloud& target,
                                    const Eigen::Isometry3d& T_target_source_guess,
                                    const PairRegistrationConfig& config) {
    PairRegistrationResult result;
    std::vector<Eigen::Vector3d> source_points = VoxelDownsample(source.points, config.voxel_m);
    // Normals always: point-to-plane steps and the constraint analysis (also of point-to-point
    // ICP, whose own normal equations cannot see degeneracy) need them.
    const PointCloudTarget prepared(VoxelDownsample(target.points, config.voxel_m), config.normals,
                                    config.target_viewpoint);
    result.source_points = source_points.size();
    result.target_points = prepared.size();
    // Source normals for the facing rule, oriented towards the source's sensor: also for
    // point-to-point ICP, which otherwise could pair the two faces of a wall.
    std::vector<Eigen::Vector3d> source_normals;
    if (config.icp.facing_rule) {
        const KdTree tree(source_points);
        source_normals =
            EstimateNormals(source_points, tree, config.normals, config.source_viewpoint);
    }
    // The source's own view of free space (its points seen from source_viewpoint) against the
    // target's planar points at the estimate: a wrong local minimum is reported, not returned.
    std::optional<SourceRangeImage> view;
    if (config.icp.free_space.enabled)
        view.emplace(source_points, config.source_viewpoint, config.icp.free_space.bin_rad);
    IcpConfig icp = config.icp;
    if (config.estimate_noise && icp.noise_sigma_m <= 0.0) {
        const SurfaceNoise noise = EstimateSurfaceNoise(prepared.points(), prepared.tree(),
                                                        config.noise);
        if (noise.available) icp.noise_sigma_m = noise.sigma_m;
    }
    result.noise_sigma_m = icp.noise_sigma_m;
    result.icp = AlignIcpChecked(source_points, source_normals,
                                 {prepared, prepared.points(), prepared.normals()},
                                 view ? &*view : nullptr, T_target_source_guess, icp);
    return result;
}

}  // namespace ariadne::registration
