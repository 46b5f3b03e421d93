#include "scan_processing/PointReduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ariadne::scan_processing {
namespace {

// 21 bits per axis: +-1M voxels, i.e. +-50 km at 5 cm.
std::uint64_t VoxelKey(const Eigen::Vector3d& p, double inv_size) {
    constexpr std::int64_t kOffset = 1 << 20;
    constexpr std::uint64_t kMask = (1u << 21) - 1u;
    const auto axis = [&](double v) {
        const auto i = static_cast<std::int64_t>(std::floor(v * inv_size)) + kOffset;
        return static_cast<std::uint64_t>(
            std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(kMask)));
    };
    return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

}  // namespace

ReducedCloud VoxelReduce(const std::vector<Eigen::Vector3d>& points,
                         const std::vector<std::uint32_t>& sources, double voxel_size_m) {
    ReducedCloud out;
    out.voxel_size_m = std::max(0.0, voxel_size_m);
    const std::size_t n = std::min(points.size(), sources.size());
    if (voxel_size_m <= 0.0) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!points[i].allFinite()) continue;
            out.points.push_back(points[i]);
            out.counts.push_back(1);
            out.sources.push_back(sources[i]);
        }
        return out;
    }
    const double inv = 1.0 / voxel_size_m;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;  // (voxel, input index)
    keyed.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (points[i].allFinite())
            keyed.emplace_back(VoxelKey(points[i], inv), static_cast<std::uint32_t>(i));
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t begin = 0; begin < keyed.size();) {
        std::size_t end = begin;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        while (end < keyed.size() && keyed[end].first == keyed[begin].first)
            sum += points[keyed[end++].second];
        const Eigen::Vector3d centroid = sum / static_cast<double>(end - begin);
        std::uint32_t nearest = keyed[begin].second;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = begin; k < end; ++k) {
            const double d = (points[keyed[k].second] - centroid).squaredNorm();
            if (d < best) {
                best = d;
                nearest = keyed[k].second;
            }
        }
        out.points.push_back(centroid);
        out.counts.push_back(static_cast<std::uint32_t>(end - begin));
        out.sources.push_back(sources[nearest]);
        begin = end;
    }
    return out;
}

ReducedCloud VoxelReduce(const geometry::PointCloud& cloud, double voxel_size_m) {
    std::vector<std::uint32_t> sources(cloud.points.size());
    for (std::size_t i = 0; i < sources.size(); ++i) sources[i] = static_cast<std::uint32_t>(i);
    return VoxelReduce(cloud.points, sources, voxel_size_m);
}

geometry::PointCloud ToPointCloud(const ReducedCloud& reduced) {
    geometry::PointCloud cloud;
    cloud.points = reduced.points;
    return cloud;
}

}  // namespace ariadne::scan_processing
