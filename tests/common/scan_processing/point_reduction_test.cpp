#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "scan_processing/PointReduction.hpp"

namespace ariadne::scan_processing {
namespace {

TEST(PointReduction, CentroidsCountsAndSources) {
    const std::vector<Eigen::Vector3d> points = {{0.01, 0.01, 0.01},
                                                 {0.03, 0.02, 0.04},
                                                 {0.12, 0.0, 0.0},
                                                 {0.02, 0.03, 0.01},
                                                 Eigen::Vector3d::Constant(std::nan("")),
                                                 {-0.01, 0.0, 0.0}};
    const ReducedCloud r = VoxelReduce(points, 0.05);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r.counts[0], 3u);
    EXPECT_EQ(r.sources[0], 0u);
    EXPECT_NEAR((r.points[0] - Eigen::Vector3d(0.02, 0.02, 0.02)).norm(), 0.0, 1e-12);
    EXPECT_EQ(r.sources[1], 2u);
    EXPECT_EQ(r.sources[2], 5u) << "negative coordinates fall into their own voxel";
    EXPECT_DOUBLE_EQ(r.voxel_size_m, 0.05);
}

TEST(PointReduction, MatchesAReferenceGridOnRandomClouds) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-20.0, 20.0);
    for (double voxel : {0.05, 0.2, 1.0}) {
        std::vector<Eigen::Vector3d> points(20000);
        for (auto& p : points) p = Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
        std::set<std::tuple<long, long, long>> cells;
        for (const auto& p : points) {
            cells.emplace(std::lround(std::floor(p.x() / voxel)),
                          std::lround(std::floor(p.y() / voxel)),
                          std::lround(std::floor(p.z() / voxel)));
        }
        const ReducedCloud r = VoxelReduce(points, voxel);
        EXPECT_EQ(r.size(), cells.size()) << "voxel " << voxel;
        std::uint64_t total = 0;
        for (std::size_t v = 0; v < r.size(); ++v) {
            total += r.counts[v];
            // The centroid lies in the voxel of its first source.
            const Eigen::Vector3d& first = points[r.sources[v]];
            EXPECT_EQ(std::floor(r.points[v].x() / voxel), std::floor(first.x() / voxel));
            EXPECT_EQ(std::floor(r.points[v].y() / voxel), std::floor(first.y() / voxel));
        }
        EXPECT_EQ(total, points.size());
    }
}

TEST(PointReduction, ZeroVoxelKeepsEveryFinitePointAndFloatInputWorks) {
    std::vector<Eigen::Vector3f> points = {
        {1, 2, 3}, {1, 2, 3}, Eigen::Vector3f::Constant(INFINITY)};
    EXPECT_EQ(VoxelReduce(points, 0.0).size(), 2u);
    EXPECT_EQ(VoxelReduce(points, 0.1).size(), 1u);
    EXPECT_EQ(VoxelReduce(std::vector<Eigen::Vector3f>{}, 0.1).size(), 0u);
    geometry::PointCloud cloud;
    cloud.points = {{0, 0, 0}, {0.01, 0, 0}, {5, 5, 5}};
    EXPECT_EQ(ToPointCloud(VoxelReduce(cloud, 0.05)).size(), 2u);
}

}  // namespace
}  // namespace ariadne::scan_processing
