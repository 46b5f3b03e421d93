#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"
#include "registration/Normals.hpp"
#include "registration/SurfaceNoise.hpp"

namespace ariadne::registration {

/// Pairwise registration of two clouds: voxel downsampling of both, target normals and k-d tree,
/// source normals (when the facing rule is on), then AlignIcp.
struct PairRegistrationConfig {
    double voxel_m = 0.1;  ///< voxel of the centroid filter for source and target, m (0 = none)
    NormalConfig normals;  ///< target normals
    /// The sensor's origin in the target frame, m: normals are oriented towards it and rejected
    /// when seen edge-on from it (NormalConfig::max_incidence_deg). Zero for clouds in sensor
    /// frame.
    Eigen::Vector3d target_viewpoint = Eigen::Vector3d::Zero();
    /// The sensor's origin in the source frame, m: the source's normals (estimated like the
    /// target's, for the facing rule IcpConfig::facing_rule) are oriented towards it. Zero for
    /// clouds in sensor frame.
    Eigen::Vector3d source_viewpoint = Eigen::Vector3d::Zero();
    IcpConfig icp;
    /// With icp.noise_sigma_m = 0 (unknown): set it from the target's own surface noise
    /// (EstimateSurfaceNoise of the downsampled target), so that the kernel scale follows the
    /// sensor (IcpConfig::noise_sigma_m); without an estimate (too few planes) it stays 0.
    bool estimate_noise = true;
    SurfaceNoiseConfig noise;
};

/// Checks the configuration (including its parts); one message per problem.
std::vector<std::string> Validate(const PairRegistrationConfig& config);

/// What RegisterPair did, with the ICP result.
struct PairRegistrationResult {
    IcpResult icp;
    std::size_t source_points = 0;  ///< after downsampling
    std::size_t target_points = 0;
    double noise_sigma_m = 0.0;  ///< the IcpConfig::noise_sigma_m used, m (0 = none)
};

/// Registers `source` (source frame, m) onto `target` (target frame, m) from the guess
/// T_target_source_guess. Failures are in result.icp.status/message.
PairRegistrationResult RegisterPair(const geometry::PointCloud& source,
                                    const geometry::PointCloud& target,
                                    const Eigen::Isometry3d& T_target_source_guess,
                                    const PairRegistrationConfig& config);

}  // namespace ariadne::registration
