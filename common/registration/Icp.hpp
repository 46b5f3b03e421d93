#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"

namespace ariadne::registration {

/// Registers source points (source frame, m) against a target by ICP, starting from
/// T_target_source_guess:
///  1. transform the source by the current estimate; find each point's nearest target point
///     within the current correspondence distance d_k (data association); with the facing rule
///     (IcpConfig::facing_rule), the nearest whose oriented normal agrees with the point's own:
///     source_normals (source frame, unit, oriented towards the source's scanner, zero = none;
///     ignored unless one per point) against the target's (oriented towards its scanners);
///  2. one closed-form point-to-point step (Besl-McKay) or one linearised point-to-plane
///     Gauss-Newton step, with IRLS robust weights; in directions the point-to-plane normal
///     equations leave unconstrained, the step is zero (solution remapping), so the estimate
///     keeps the guess there;
///  3. d_{k+1} = max(d_final, shrink * d_k); stop when a step at d_final is below the thresholds
///     (first on every coarse_stride-th point with looser thresholds, then on all points);
///     then remap the total correction off the directions found degenerate at d_final and
///     re-converge with them locked;
///  4. optionally refine with Ceres (robust loss) over re-associated correspondences;
///  5. report inliers, RMSE, the constraint analysis and the information matrix.
/// Failures (too few points or correspondences, divergence, invalid configuration) are reported
/// in the result's status and message, never thrown. The target is not modified.
IcpResult AlignIcp(const std::vector<Eigen::Vector3d>& source_points,
                   const std::vector<Eigen::Vector3d>& source_normals,
                   const CorrespondenceFinder& target,
                   const Eigen::Isometry3d& T_target_source_guess, const IcpConfig& config);

/// AlignIcp without source normals: the facing rule cannot be applied (the result says so in
/// facing_applied and its message). Callers that know the source's viewpoint should estimate
/// the normals (EstimateNormals, EstimateNormalsAt) and use the overload above.
IcpResult AlignIcp(const std::vector<Eigen::Vector3d>& source_points,
                   const CorrespondenceFinder& target,
                   const Eigen::Isometry3d& T_target_source_guess, const IcpConfig& config);

}  // namespace ariadne::registration
