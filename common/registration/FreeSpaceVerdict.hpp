#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/FreeSpace.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"

namespace ariadne::registration {

/// The last step of a registration whose estimate was kept (kConverged, kMaxIterations): the
/// free-space check (config.free_space, margin max(config.final_max_distance_m,
/// FreeSpaceConfig::min_margin_m)) of
/// result.T_target_source against the source's range image and the target's points (target
/// frame, m) and normals (unit or zero; empty = all points count). Fills result.free_space; when
/// the contradiction exceeds FreeSpaceConfig::max_contradiction the result becomes
/// kInconsistent, not converged, with the guess T_target_source_guess as its pose and a message
/// naming the measure, its value and the limit. Other results are left alone.
void RejectIfContradicted(const SourceRangeImage& source_view,
                          const std::vector<Eigen::Vector3d>& target_points,
                          const std::vector<Eigen::Vector3d>& target_normals,
                          const Eigen::Isometry3d& T_target_source_guess, const IcpConfig& config,
                          IcpResult& result);

}  // namespace ariadne::registration
