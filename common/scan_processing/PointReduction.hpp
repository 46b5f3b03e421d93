#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/PointCloud.hpp"

namespace ariadne::scan_processing {

/// A voxel-reduced cloud that still knows where its points came from: one point per occupied
/// voxel (the centroid of its returns), how many returns it stands for and the source index
/// (a scan cell, slice-major, or a cloud index) of its first return. Frame and units of the
/// input. Points are ordered by their first source, so an organised scan stays in grid order.
struct ReducedCloud {
    double voxel_size_m = 0.0;            ///< voxel edge, m (0: not reduced)
    std::vector<Eigen::Vector3d> points;  ///< voxel centroids, m
    std::vector<std::uint32_t> counts;    ///< returns per voxel
    std::vector<std::uint32_t> sources;   ///< index of the first return of each voxel

    std::size_t size() const { return points.size(); }
};

/// Voxel-grid reduction of points (source index = position in the vector); voxel_size_m <= 0
/// keeps every point. Non-finite points (e.g. NaN for cells without a return) are skipped.
/// Voxels are hashed (open addressing), so the cost is linear in the number of points.
ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3f>& points, double voxel_size_m);

/// The same for double-precision points.
ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3d>& points, double voxel_size_m);

/// Voxel-grid reduction of an unorganised cloud; sources are indices into cloud.points.
ReducedCloud VoxelReduce(const geometry::PointCloud& cloud, double voxel_size_m);

/// The reduced points as a plain cloud (no reflectance).
geometry::PointCloud ToPointCloud(const ReducedCloud& reduced);

}  // namespace ariadne::scan_processing
