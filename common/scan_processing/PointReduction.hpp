#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/PointCloud.hpp"

namespace ariadne::scan_processing {

/// A voxel-reduced cloud that still knows where its points came from: one point per occupied
/// voxel (the centroid of its returns), how many returns it stands for and the source index
/// (a scan cell, slice-major, or a cloud index) of the return nearest to the centroid. Frame and
/// units of the input.
struct ReducedCloud {
    double voxel_size_m = 0.0;            ///< voxel edge, m (0: not reduced)
    std::vector<Eigen::Vector3d> points;  ///< voxel centroids, m
    std::vector<std::uint32_t> counts;    ///< returns per voxel
    std::vector<std::uint32_t> sources;   ///< representative source index per voxel

    std::size_t size() const { return points.size(); }
};

/// Voxel-grid reduction of points[i] (source index sources[i]); voxel_size_m <= 0 keeps every
/// point. Non-finite points are skipped. Sizes of points and sources must agree. The output is
/// ordered by voxel, so it does not depend on the input order.
ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3d>& points,
                         const std::vector<std::uint32_t>& sources, double voxel_size_m);

/// Voxel-grid reduction of an unorganised cloud; sources are indices into cloud.points.
ReducedCloud VoxelReduce(const geometry::PointCloud& cloud, double voxel_size_m);

/// The reduced points as a plain cloud (no reflectance).
geometry::PointCloud ToPointCloud(const ReducedCloud& reduced);

}  // namespace ariadne::scan_processing
