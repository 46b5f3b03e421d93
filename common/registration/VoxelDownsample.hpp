#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/PointCloud.hpp"

namespace ariadne::registration {

/// Hash-grid voxel filter: one point per occupied voxel of edge `voxel_m`, the centroid of the
/// voxel's points (as Open3D's voxel_down_sample). Output order follows each voxel's first point.
/// O(n) expected time. voxel_m <= 0 returns the input unchanged. Frame and units are the input's.
std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_m);

/// The same for a cloud; reflectance, when present, is averaged per voxel.
geometry::PointCloud VoxelDownsample(const geometry::PointCloud& cloud, double voxel_m);

}  // namespace ariadne::registration
