#include "registration/RegisterPair.hpp"

#include <cstdio>
#include <cstdlib>

#include "registration/FreeSpace.hpp"
#include "registration/Icp.hpp"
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
    result.icp =
        AlignIcp(source_points, source_normals, prepared, T_target_source_guess, config.icp);
    if (std::getenv("ARIADNE_FITQ_DUMP")) {
        const SourceRangeImage image(source_points, config.source_viewpoint, 0.017453292519943295);
        for (double margin : {0.05, 0.1, 0.2, 0.3, 0.5}) {
            FreeSpaceConfig fc;
            fc.margin_m = margin;
            const FreeSpaceCheck c =
                CheckFreeSpace(image, prepared.points(), prepared.normals(), result.icp.T_target_source, fc);
            std::fprintf(stderr, "FSC%.0f vio=%zu inview=%zu frac=%.4f con=%.4f conf=%zu\n", margin * 100, c.violations,
                         c.points_in_view, c.violation_fraction, c.contradiction, c.confirmed);
        }
    }
    return result;
}

}  // namespace ariadne::registration
