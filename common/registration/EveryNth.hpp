#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace ariadne::registration {

/// Points with their normals (normals empty, or one per point).
struct PointsWithNormals {
    std::vector<Eigen::Vector3d> points, normals;
};

/// The stride that samples at most about max_samples of n points evenly: n / max_samples
/// (at least 1, so every point when n is smaller).
std::size_t StrideFor(std::size_t n, std::size_t max_samples);

/// Every stride-th point (from the first), with its normal when there is one per point.
PointsWithNormals EveryNth(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals, std::size_t stride);

}  // namespace ariadne::registration
