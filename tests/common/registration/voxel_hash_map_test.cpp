#include <gtest/gtest.h>

#include <random>

#include "registration/VoxelHashMap.hpp"

namespace ariadne::registration {
namespace {

TEST(VoxelHashMap, CapacityAndSpacingPerVoxel) {
    VoxelMapConfig config;
    config.voxel_size_m = 0.2;
    config.levels = 1;
    config.max_points_per_voxel = 3;
    config.spacing_fraction = 0.25;  // 5 cm
    VoxelHashMap map(config);
    const Eigen::Vector3d n(0, 0, 1);
    EXPECT_EQ(map.AddPoints({{0.01, 0.01, 0.01}, {0.02, 0.01, 0.01}}, {n, n}),
              1u);  // second too close
    EXPECT_EQ(
        map.AddPoints({{0.10, 0.01, 0.01}, {0.19, 0.01, 0.01}, {0.19, 0.19, 0.01}}, {n, n, n}),
        2u);  // full at 3
    EXPECT_EQ(map.size(), 3u);
    EXPECT_EQ(map.NumVoxels(), 1u);
    EXPECT_FALSE(map.WouldAccept({0.15, 0.15, 0.15}));
    EXPECT_TRUE(map.WouldAccept({0.25, 0.0, 0.0}));  // the next voxel
    map.Clear();
    EXPECT_EQ(map.size(), 0u);
    EXPECT_TRUE(map.WouldAccept({0.15, 0.15, 0.15}));
}

TEST(VoxelHashMap, NearestWithinDistanceMatchesBruteForceAtTheFinestLevel) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-3, 3);
    VoxelMapConfig config;
    config.max_points_per_voxel = 32;
    config.spacing_fraction = 0.0;
    VoxelHashMap map(config);
    std::vector<Eigen::Vector3d> points(3000), normals(3000, Eigen::Vector3d::UnitX());
    for (auto& p : points) p = {u(rng), u(rng), 0.3 * u(rng)};
    map.AddPoints(points, normals);
    ASSERT_EQ(map.size(), points.size());  // nothing dropped with room to spare
    std::vector<Eigen::Vector3d> queries(300);
    for (auto& q : queries) q = {u(rng), u(rng), 0.3 * u(rng)};
    std::vector<Correspondence> found;
    const double d = 0.1;  // <= half the 0.2 m finest edge: level 0, exact
    map.FindCorrespondences(queries, d, found);
    std::size_t expected = 0, k = 0;
    for (std::size_t qi = 0; qi < queries.size(); ++qi) {
        double best = d * d;
        const Eigen::Vector3d* best_p = nullptr;
        for (const auto& p : points) {
            if ((p - queries[qi]).squaredNorm() < best) {
                best = (p - queries[qi]).squaredNorm();
                best_p = &p;
            }
        }
        if (best_p == nullptr) continue;
        ++expected;
        ASSERT_LT(k, found.size());
        EXPECT_EQ(found[k].source_index, qi);
        EXPECT_LT((found[k].target_point - *best_p).norm(), 1e-6);
        EXPECT_TRUE(found[k].target_normal.isApprox(Eigen::Vector3d::UnitX()));
        ++k;
    }
    EXPECT_EQ(found.size(), expected);
    EXPECT_GT(expected, 30u);  // ~47 of 300 queries have a point within 0.1 m
}

TEST(VoxelHashMap, CoarseLevelsServeLongDistancesAndStaySparse) {
    VoxelMapConfig config;  // 0.2, 0.6, 1.8 m
    VoxelHashMap map(config);
    std::vector<Eigen::Vector3d> floor, normals;
    for (double x = -3; x <= 3; x += 0.05) {
        for (double y = -3; y <= 3; y += 0.05) {
            floor.push_back({x, y, 0.0});
            normals.push_back(Eigen::Vector3d::UnitZ());
        }
    }
    map.AddPoints(floor, normals);
    EXPECT_LT(map.Points(2).size(), map.Points(1).size());
    EXPECT_LT(map.Points(1).size(), map.Points(0).size());
    std::vector<Correspondence> found;
    map.FindCorrespondences({{0.3, 0.2, 0.8}}, 0.9, found);  // 0.8 m above the floor
    ASSERT_EQ(found.size(), 1u);
    EXPECT_NEAR(found[0].target_point.z(), 0.0, 1e-9);
    map.FindCorrespondences({{0.3, 0.2, 0.8}}, 0.1, found);
    EXPECT_TRUE(found.empty());
    EXPECT_TRUE(Validate(config).empty());
    config.levels = 0;
    EXPECT_FALSE(Validate(config).empty());
}

}  // namespace
}  // namespace ariadne::registration
