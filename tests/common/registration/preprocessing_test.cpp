#include <gtest/gtest.h>

#include <random>

#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"
#include "registration/VoxelDownsample.hpp"
#include "registration/VoxelKey.hpp"

namespace ariadne::registration {
namespace {

TEST(VoxelDownsample, CentroidPerVoxelAndReflectanceAveraged) {
    geometry::PointCloud cloud;
    cloud.points = {{0.01, 0.01, 0.01}, {0.03, 0.05, 0.07}, {0.15, 0.0, 0.0}, {-0.01, 0.0, 0.0}};
    cloud.reflectance = {0.2f, 0.4f, 1.0f, 0.0f};
    const geometry::PointCloud out = VoxelDownsample(cloud, 0.1);
    ASSERT_EQ(out.size(), 3u);  // negative coordinates fall in their own voxel (floor, not trunc)
    EXPECT_TRUE(out.points[0].isApprox(Eigen::Vector3d(0.02, 0.03, 0.04)));
    EXPECT_FLOAT_EQ(out.reflectance[0], 0.3f);
    EXPECT_EQ(VoxelDownsample(cloud.points, 0.0).size(), 4u);
}

TEST(VoxelHashTable, InsertFindAndGrow) {
    VoxelHashTable table(2);
    for (int i = -500; i < 500; ++i)
        EXPECT_TRUE(
            table.Insert(PackVoxel(i, -i, i / 3), static_cast<std::uint32_t>(i + 500)).second);
    EXPECT_EQ(table.size(), 1000u);
    EXPECT_EQ(table.Find(PackVoxel(-7, 7, -7 / 3)), 493u);
    EXPECT_EQ(table.Find(PackVoxel(1000, 0, 0)), VoxelHashTable::kAbsent);
    EXPECT_FALSE(table.Insert(PackVoxel(3, -3, 1), 9).second);
    EXPECT_NE(PackVoxel(-1, 0, 0), PackVoxel(0, -1, 0));
}

TEST(KdTree, MatchesBruteForce) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-5, 5);
    std::vector<Eigen::Vector3d> points(2000);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    const KdTree tree(points);
    std::vector<std::uint32_t> idx;
    std::vector<float> d2;
    for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d q(u(rng), u(rng), u(rng));
        std::size_t best = 0;
        for (std::size_t i = 1; i < points.size(); ++i) {
            if ((points[i] - q).squaredNorm() < (points[best] - q).squaredNorm()) best = i;
        }
        EXPECT_EQ(tree.FindNearest(q).index, static_cast<int>(best));
        const double d = (points[best] - q).norm();
        EXPECT_EQ(tree.FindNearestWithin(q, (d + 1e-3) * (d + 1e-3)).index, static_cast<int>(best));
        EXPECT_EQ(tree.FindNearestWithin(q, 0.9 * d * d).index, -1);
        tree.FindKnn(q, 5, idx, d2);
        ASSERT_EQ(idx.size(), 5u);
        EXPECT_EQ(idx[0], best);
        EXPECT_LE(d2[0], d2[4]);
        // With a bound: the same neighbours, cut at the bound.
        const double bound2 = 0.5 * (static_cast<double>(d2[1]) + static_cast<double>(d2[2]));
        std::vector<std::uint32_t> idx_bounded;
        std::vector<float> d2_bounded;
        tree.FindKnn(q, 5, idx_bounded, d2_bounded, bound2);
        ASSERT_EQ(idx_bounded.size(), 2u);
        EXPECT_EQ(idx_bounded[0], idx[0]);
        EXPECT_EQ(idx_bounded[1], idx[1]);
    }
}

/// A hint (any index, near or not) bounds the search but never changes its result, also with
/// duplicated points (ties) and coordinates far from the origin (float rounding).
TEST(KdTree, HintChangesNothing) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2, 2);
    std::vector<Eigen::Vector3d> points(3000);
    const Eigen::Vector3d far(60.0, -40.0, 3.0);
    for (auto& p : points) p = far + Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
    for (std::size_t i = 0; i < 300; ++i) points[2000 + i] = points[i];  // exact duplicates
    const KdTree tree(points);
    std::uniform_int_distribution<int> any(0, static_cast<int>(points.size()) - 1);
    for (int k = 0; k < 2000; ++k) {
        const Eigen::Vector3d q =
            k % 2 == 0 ? points[static_cast<std::size_t>(any(rng))]  // on a (duplicated) point
                       : far + Eigen::Vector3d(u(rng), u(rng), u(rng));
        for (double max_d : {0.05, 0.3, 10.0}) {
            const KdTree::Nearest plain = tree.FindNearestWithin(q, max_d * max_d);
            for (std::int32_t hint : {plain.index, any(rng), -1}) {
                const KdTree::Nearest hinted = tree.FindNearestWithin(q, max_d * max_d, hint);
                ASSERT_EQ(hinted.index, plain.index);
                ASSERT_EQ(hinted.distance2, plain.distance2);
            }
        }
    }
}

TEST(Normals, PlanesGetTheirNormalOrientedToTheViewpoint) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2, 2);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 500; ++i) points.push_back({u(rng), u(rng), 0.0});  // floor z = 0
    for (int i = 0; i < 500; ++i)
        points.push_back({3.0, u(rng), 1.0 + 0.5 * u(rng)});  // wall x = 3
    points.push_back({10, 10, 10});                           // isolated
    const KdTree tree(points);
    NormalConfig config;
    config.max_radius_m = 1.0;
    const auto normals = EstimateNormals(points, tree, config, Eigen::Vector3d(0, 0, 1));
    int good = 0;
    for (int i = 0; i < 500; ++i)
        good += normals[i].isApprox(Eigen::Vector3d(0, 0, 1), 1e-6) ? 1 : 0;
    for (int i = 500; i < 1000; ++i)
        good += normals[i].isApprox(Eigen::Vector3d(-1, 0, 0), 1e-6) ? 1 : 0;
    EXPECT_GT(good, 950);                  // all but a few near the edge where the planes meet
    EXPECT_TRUE(normals.back().isZero());  // no neighbours within the radius
    EXPECT_TRUE(Validate(config).empty());
    config.neighbours = 2;
    EXPECT_EQ(Validate(config).size(), 1u);
}

}  // namespace
}  // namespace ariadne::registration
