#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/FreeSpace.hpp"
#include "registration/IcpConfig.hpp"
#include "registration/IcpResult.hpp"

namespace ariadne::registration {

/// The target of a checked registration: its finder, and its points (target frame, m) with
/// normals (unit or zero; empty = all points count) for the free-space check. Not owned.
struct CheckedTarget {
    const CorrespondenceFinder& finder;
    const std::vector<Eigen::Vector3d>& points;
    const std::vector<Eigen::Vector3d>& normals;
};

/// AlignIcp, then RejectIfContradicted against the source's view of free space (none without
/// source_view: no check, the retry below still applies to kMaxIterations). When that
/// leaves kInconsistent or kMaxIterations and the coarse phase ran, and
/// IcpConfig::retry_without_coarse_phase is on, ICP runs once more from the same guess on every
/// source point from the first iteration (coarse_stride = 1: the subsampled first phase can
/// settle in a wrong minimum the full cloud avoids); the retry replaces the result only when it
/// converges and passes the check (IcpResult::retried). What ScanRegistrar and RegisterPair run.
IcpResult AlignIcpChecked(const std::vector<Eigen::Vector3d>& source_points,
                          const std::vector<Eigen::Vector3d>& source_normals,
                          const CheckedTarget& target, const SourceRangeImage* source_view,
                          const Eigen::Isometry3d& T_target_source_guess, const IcpConfig& config);

}  // namespace ariadne::registration
