#include "registration/VoxelDownsample.hpp"

#include "registration/VoxelKey.hpp"

namespace ariadne::registration {
namespace {

/// Sums of points (and reflectance) per voxel, in first-seen order.
struct VoxelSums {
    std::vector<Eigen::Vector3d> sum;
    std::vector<double> reflectance;
    std::vector<std::uint32_t> count;
};

VoxelSums Accumulate(const std::vector<Eigen::Vector3d>& points,
                     const std::vector<float>* reflectance, double voxel_m) {
    const double inv = 1.0 / voxel_m;
    VoxelHashTable table(points.size() / 4 + 16);
    VoxelSums sums;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [slot, inserted] =
            table.Insert(VoxelOf(points[i], inv), static_cast<std::uint32_t>(sums.sum.size()));
        if (inserted) {
            sums.sum.push_back(points[i]);
            sums.count.push_back(1);
            if (reflectance) sums.reflectance.push_back((*reflectance)[i]);
            continue;
        }
        sums.sum[slot] += points[i];
        ++sums.count[slot];
        if (reflectance) sums.reflectance[slot] += (*reflectance)[i];
    }
    return sums;
}

}  // namespace

std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points,
                                             double voxel_m) {
    if (!(voxel_m > 0.0)) return points;
    VoxelSums sums = Accumulate(points, nullptr, voxel_m);
    for (std::size_t i = 0; i < sums.sum.size(); ++i)
        sums.sum[i] /= static_cast<double>(sums.count[i]);
    return std::move(sums.sum);
}

geometry::PointCloud VoxelDownsample(const geometry::PointCloud& cloud, double voxel_m) {
    if (!(voxel_m > 0.0)) return cloud;
    const VoxelSums sums =
        Accumulate(cloud.points, cloud.HasReflectance() ? &cloud.reflectance : nullptr, voxel_m);
    geometry::PointCloud out;
    out.points.resize(sums.sum.size());
    for (std::size_t i = 0; i < sums.sum.size(); ++i) {
        const double n = static_cast<double>(sums.count[i]);
        out.points[i] = sums.sum[i] / n;
        if (cloud.HasReflectance())
            out.reflectance.push_back(static_cast<float>(sums.reflectance[i] / n));
    }
    return out;
}

}  // namespace ariadne::registration
