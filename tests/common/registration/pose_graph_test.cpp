#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/PoseGraph.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::registration {
namespace {

using ::testing::HasSubstr;

Matrix6d Information(double sigma_t_m, double sigma_r_rad) {
    Vector6d d;
    d << Eigen::Vector3d::Constant(1.0 / (sigma_t_m * sigma_t_m)),
        Eigen::Vector3d::Constant(1.0 / (sigma_r_rad * sigma_r_rad));
    return d.asDiagonal();
}

/// A loop of 10 poses: odometry-like edges with noise, chained into drifting initial poses, plus a
/// precise loop closure from the last pose back to the first.
struct Loop {
    std::vector<Eigen::Isometry3d> truth, initial;
    std::vector<PoseGraphEdge> edges;
};

Loop MakeLoop(std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    Loop loop;
    for (int k = 0; k < 10; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 10.0;
        loop.truth.push_back(
            test::PlanarPose(3 * std::cos(a), 3 * std::sin(a), a + std::numbers::pi / 2));
    }
    loop.initial.push_back(loop.truth[0]);
    for (std::size_t k = 1; k < loop.truth.size(); ++k) {
        const Eigen::Isometry3d noisy =
            loop.truth[k - 1].inverse() * loop.truth[k] *
            geometry::FromXyzRpy(0.03 * n(rng), 0.03 * n(rng), 0.01 * n(rng), 0.005 * n(rng),
                                 0.005 * n(rng), 0.02 * n(rng));
        loop.edges.push_back({k - 1, k, noisy, Information(0.03, 0.02)});
        loop.initial.push_back(loop.initial.back() * noisy);
    }
    loop.edges.push_back(
        {9, 0, loop.truth[9].inverse() * loop.truth[0], Information(0.003, 0.001)});
    return loop;
}

double MaxTranslationError(const std::vector<Eigen::Isometry3d>& truth,
                           const std::vector<Eigen::Isometry3d>& poses) {
    double worst = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i)
        worst = std::max(worst, geometry::ComparePoses(truth[i], poses[i]).translation_m);
    return worst;
}

TEST(PoseGraph, LoopClosureRemovesDriftAndKeepsTheFirstPose) {
    const Loop loop = MakeLoop(3);
    const PoseGraphResult r = OptimizePoseGraph(loop.initial, loop.edges, PoseGraphConfig{});
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_TRUE(r.converged);
    EXPECT_LT(r.final_cost, r.initial_cost);
    EXPECT_TRUE(r.T_map_node[0].isApprox(loop.initial[0]));  // gauge: node 0 fixed
    const double before = MaxTranslationError(loop.truth, loop.initial);
    const double after = MaxTranslationError(loop.truth, r.T_map_node);
    EXPECT_GT(before, 0.1);
    EXPECT_LT(after, 0.35 * before);
    // The precise closure holds: last -> first agrees with it.
    test::ExpectPoseNear(loop.edges.back().T_from_to, r.T_map_node[9].inverse() * r.T_map_node[0],
                         0.01, 0.01);
}

TEST(PoseGraph, RobustLossDownweightsAWrongClosure) {
    Loop loop = MakeLoop(4);
    loop.edges.back().information = Information(0.03, 0.02);
    loop.edges.push_back(
        {5, 0, geometry::FromXyzRpy(2.0, 1.0, 0, 0, 0, 1.0), Information(0.03, 0.02)});  // outlier
    PoseGraphConfig robust;
    robust.loss = RobustLoss::kCauchy;
    robust.loss_scale = 1.0;
    const PoseGraphResult plain = OptimizePoseGraph(loop.initial, loop.edges, PoseGraphConfig{});
    const PoseGraphResult r = OptimizePoseGraph(loop.initial, loop.edges, robust);
    ASSERT_TRUE(r.ok && plain.ok);
    EXPECT_LT(MaxTranslationError(loop.truth, r.T_map_node),
              0.5 * MaxTranslationError(loop.truth, plain.T_map_node));
}

TEST(PoseGraph, BadInputsAreReported) {
    const Loop loop = MakeLoop(5);
    std::vector<PoseGraphEdge> edges = loop.edges;
    edges.push_back({3, 42, Eigen::Isometry3d::Identity(), Matrix6d::Identity()});
    PoseGraphResult r = OptimizePoseGraph(loop.initial, edges, PoseGraphConfig{});
    EXPECT_FALSE(r.ok);
    EXPECT_THAT(r.message, HasSubstr("edge 10 (3 -> 42): node index out of range"));
    edges.back() = {3, 4, Eigen::Isometry3d::Identity(), Matrix6d::Identity()};
    edges.back().information(0, 1) = 5.0;
    EXPECT_THAT(OptimizePoseGraph(loop.initial, edges, PoseGraphConfig{}).message,
                HasSubstr("not symmetric"));
    // A node without edges is held where it is, and counted.
    std::vector<Eigen::Isometry3d> nodes = loop.initial;
    nodes.push_back(test::PlanarPose(9, 9, 1));
    r = OptimizePoseGraph(nodes, loop.edges, PoseGraphConfig{});
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.unconnected_nodes, 1u);
    EXPECT_TRUE(r.T_map_node.back().isApprox(nodes.back()));
    PoseGraphConfig bad;
    bad.information_scale = 0.0;
    EXPECT_FALSE(OptimizePoseGraph(loop.initial, loop.edges, bad).ok);
}

}  // namespace
}  // namespace ariadne::registration
