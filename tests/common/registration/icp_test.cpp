// AlignIcp's behaviour: convergence on a synthetic room, robustness to outliers, reported
// failures, and degenerate geometry (a long corridor) where it keeps the guess and says so.
#include "registration/Icp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"
#include "registration/PointCloudTarget.hpp"
#include "registration/VoxelDownsample.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::registration {
namespace {

using ::testing::HasSubstr;

class IcpTest : public ::testing::Test {
  protected:
    void Scan(const test::Scene& scene, const Eigen::Isometry3d& T_world_target,
              const Eigen::Isometry3d& T_world_source) {
        std::mt19937 rng(11);
        const geometry::ScannerGeometry g;
        target_ = std::make_unique<PointCloudTarget>(
            VoxelDownsample(test::SimulateCloud(scene, g, T_world_target, 0.01, rng).points, 0.1),
            NormalConfig{}, test::SensorInRobot(g));
        source_ =
            VoxelDownsample(test::SimulateCloud(scene, g, T_world_source, 0.01, rng).points, 0.1);
        truth_ = T_world_target.inverse() * T_world_source;
    }
    // The office seen from two poses 0.8 m apart; returns a guess 18 cm and 5 deg off the truth.
    Eigen::Isometry3d OfficePair() {
        Scan(test::OfficeScene(), test::PlanarPose(-1.0, 0.5, 0.2),
             test::PlanarPose(-0.2, 0.3, 0.5));
        return truth_ * geometry::FromXyzRpy(0.15, -0.1, 0.05, 0.02, -0.02, 0.08);
    }
    std::unique_ptr<PointCloudTarget> target_;
    std::vector<Eigen::Vector3d> source_;
    Eigen::Isometry3d truth_ = Eigen::Isometry3d::Identity();
};

TEST_F(IcpTest, BothMethodsConvergeInARoom) {
    const Eigen::Isometry3d guess = OfficePair();
    for (IcpMethod method : {IcpMethod::kPointToPlane, IcpMethod::kPointToPoint}) {
        IcpConfig config;
        config.method = method;
        config.max_iterations = 80;
        const IcpResult r = AlignIcp(source_, *target_, guess, config);
        EXPECT_EQ(r.status, IcpStatus::kConverged) << r.message;
        EXPECT_TRUE(r.converged);
        EXPECT_FALSE(r.kept_guess_in_degenerate_directions);
        EXPECT_GT(r.inlier_fraction, 0.6);
        EXPECT_LT(r.rmse_m, method == IcpMethod::kPointToPlane ? 0.015 : 0.06);
        EXPECT_EQ(r.ceres_rounds, config.ceres_rounds);
        const double tol_m = method == IcpMethod::kPointToPlane ? 0.005 : 0.03;
        test::ExpectPoseNear(truth_, r.T_target_source,
                             geometry::DegToRad(method == IcpMethod::kPointToPlane ? 0.1 : 0.5),
                             tol_m);
        EXPECT_TRUE(r.information.isApprox(r.information.transpose()));
        EXPECT_GT(r.information.diagonal().minCoeff(), 0.0);
    }
}

/// The warm-started search (a target that estimated its normals keeps their neighbourhoods)
/// changes no result: the same registration against a target given the same points and normals
/// (plain k-d tree searches) ends at the bit-identical pose, with the same statistics.
TEST_F(IcpTest, WarmStartedSearchChangesNoResult) {
    Scan(test::OfficeScene(), test::PlanarPose(-1.0, 0.5, 0.2), test::PlanarPose(-0.2, 0.3, 0.5));
    const PointCloudTarget plain(target_->points(), target_->normals());
    const Eigen::Isometry3d guess =
        truth_ * geometry::FromXyzRpy(0.25, -0.15, 0.05, 0.03, -0.02, 0.12);
    const KdTree source_tree(source_);
    const std::vector<Eigen::Vector3d> source_normals =
        EstimateNormals(source_, source_tree, NormalConfig{});
    for (IcpMethod method : {IcpMethod::kPointToPlane, IcpMethod::kPointToPoint}) {
        IcpConfig config;
        config.method = method;
        config.max_iterations = 80;
        const IcpResult warm = AlignIcp(source_, source_normals, *target_, guess, config);
        const IcpResult cold = AlignIcp(source_, source_normals, plain, guess, config);
        ASSERT_EQ(warm.status, IcpStatus::kConverged) << warm.message;
        EXPECT_EQ(warm.iterations, cold.iterations);
        EXPECT_EQ(warm.num_inliers, cold.num_inliers);
        EXPECT_EQ(warm.rmse_m, cold.rmse_m);
        EXPECT_EQ(warm.T_target_source.matrix(), cold.T_target_source.matrix());
        EXPECT_EQ(warm.information, cold.information);
    }
}

/// Without the step control (plain ICP: every raw step applied, as Open3D does) both methods
/// still converge, to the fixed point the controlled steps reach.
TEST_F(IcpTest, PlainStepsReachTheSameFixedPoint) {
    const Eigen::Isometry3d guess = OfficePair();
    for (IcpMethod method : {IcpMethod::kPointToPlane, IcpMethod::kPointToPoint}) {
        IcpConfig config;
        config.method = method;
        config.max_iterations = 200;
        config.ceres_refinement = false;
        const IcpResult controlled = AlignIcp(source_, *target_, guess, config);
        config.step_control = false;
        const IcpResult plain = AlignIcp(source_, *target_, guess, config);
        ASSERT_EQ(controlled.status, IcpStatus::kConverged) << controlled.message;
        ASSERT_EQ(plain.status, IcpStatus::kConverged) << plain.message;
        const bool plane = method == IcpMethod::kPointToPlane;
        test::ExpectPoseNear(truth_, plain.T_target_source, geometry::DegToRad(plane ? 0.1 : 0.5),
                             plane ? 0.005 : 0.03);
        test::ExpectPoseNear(controlled.T_target_source, plain.T_target_source,
                             geometry::DegToRad(plane ? 0.02 : 0.1), plane ? 0.002 : 0.01);
    }
}

TEST_F(IcpTest, RobustLossCopesWithOutliers) {
    Scan(test::OfficeScene(), test::PlanarPose(-1.0, 0.5, 0.2), test::PlanarPose(-0.2, 0.3, 0.5));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.15, 0.15);
    for (std::size_t i = 0; i < source_.size(); i += 4)
        source_[i] += Eigen::Vector3d(u(rng), u(rng), u(rng));  // 25 %
    IcpConfig config;
    config.loss = RobustLoss::kCauchy;
    config.loss_scale_m = 0.02;
    const IcpResult r =
        AlignIcp(source_, *target_, truth_ * geometry::FromXyzRpy(0.1, 0.1, 0, 0, 0, 0.05), config);
    ASSERT_TRUE(r.converged) << r.message;
    test::ExpectPoseNear(truth_, r.T_target_source, geometry::DegToRad(0.1), 0.005);
}

TEST_F(IcpTest, CorridorKeepsTheGuessAlongTheAxisAndSaysSo) {
    // From the middle of a 120 m corridor no end wall is within 32 m: x is unconstrained.
    Scan(test::CorridorScene(), test::PlanarPose(-0.5, 0.1, 0.0),
         test::PlanarPose(0.5, -0.1, 0.05));
    const Eigen::Isometry3d guess =
        truth_ * geometry::FromXyzRpy(0.3, 0.1, 0.02, 0.01, -0.01, 0.04);
    const IcpResult r = AlignIcp(source_, *target_, guess, IcpConfig{});
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_TRUE(r.kept_guess_in_degenerate_directions);
    EXPECT_THAT(r.message,
                HasSubstr("degenerate geometry: kept the initial guess along translation along"));
    ASSERT_TRUE(r.constraint.available);
    EXPECT_EQ(r.constraint.num_degenerate, 1) << r.constraint.DescribeDegenerate();
    EXPECT_TRUE(r.constraint.translation_degenerate[0]);
    EXPECT_GT(std::abs(r.constraint.translation_eigenvectors(0, 0)),
              0.99);  // the corridor's axis (target x)
    EXPECT_LT(r.constraint.axis_constraint(0), 0.02);
    // x keeps the guess (its 0.3 m error stays), the constrained directions are corrected.
    EXPECT_NEAR(r.T_target_source.translation().x(), guess.translation().x(), 0.02);
    EXPECT_NEAR(r.T_target_source.translation().y(), truth_.translation().y(), 0.005);
    EXPECT_NEAR(r.T_target_source.translation().z(), truth_.translation().z(), 0.005);
    EXPECT_LT(geometry::RotationAngle(truth_.inverse() * r.T_target_source),
              geometry::DegToRad(0.1));
    // Without the handling the x estimate is free to wander: it still "converges", but the
    // analysis reports the weak direction all the same.
    IcpConfig unhandled;
    unhandled.handle_degeneracy = false;
    const IcpResult u = AlignIcp(source_, *target_, guess, unhandled);
    EXPECT_FALSE(u.kept_guess_in_degenerate_directions);
    EXPECT_EQ(u.constraint.num_degenerate, 1);
}

TEST_F(IcpTest, FailuresAreReportedAndKeepTheGuess) {
    Scan(test::OfficeScene(), test::PlanarPose(-1.0, 0.5, 0.2), test::PlanarPose(-0.2, 0.3, 0.5));
    const Eigen::Isometry3d guess = truth_;
    const std::vector<Eigen::Vector3d> few(source_.begin(), source_.begin() + 10);
    IcpResult r = AlignIcp(few, *target_, guess, IcpConfig{});
    EXPECT_EQ(r.status, IcpStatus::kTooFewPoints);
    EXPECT_THAT(r.message, HasSubstr("too few points: source 10"));

    const Eigen::Isometry3d far = guess * geometry::FromXyzRpy(50, 0, 0, 0, 0, 0);
    r = AlignIcp(source_, *target_, far, IcpConfig{});
    EXPECT_EQ(r.status, IcpStatus::kTooFewCorrespondences);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.T_target_source.isApprox(far));

    IcpConfig tight;
    tight.max_correction_translation_m = 0.01;
    r = AlignIcp(source_, *target_, guess * geometry::FromXyzRpy(0.3, 0, 0, 0, 0, 0), tight);
    EXPECT_EQ(r.status, IcpStatus::kDiverged);
    EXPECT_THAT(r.message, HasSubstr("diverged"));

    IcpConfig bad;
    bad.final_max_distance_m = -1;
    EXPECT_EQ(AlignIcp(source_, *target_, guess, bad).status, IcpStatus::kInvalidConfig);

    const PointCloudTarget no_normals(target_->points(), std::nullopt);
    r = AlignIcp(source_, no_normals, guess, IcpConfig{});
    EXPECT_EQ(r.status, IcpStatus::kInvalidConfig);
    EXPECT_THAT(r.message, HasSubstr("needs target normals"));

    IcpConfig few_iterations;
    few_iterations.max_iterations = 2;
    r = AlignIcp(source_, *target_, guess * geometry::FromXyzRpy(0.3, 0, 0, 0, 0, 0.1),
                 few_iterations);
    EXPECT_EQ(r.status, IcpStatus::kMaxIterations);
    EXPECT_FALSE(r.converged);
}

/// PointCloudTarget's warm start: an association given the previous one (at a pose 2 cm and
/// 0.5 deg away, as between ICP iterations) equals the one without, pair for pair, also where
/// the target holds exact duplicates (equally near points, which the tree must arbitrate).
TEST(PointCloudTargetTest, PreviousAssociationChangesNoCorrespondence) {
    std::mt19937 rng(3);
    const test::Scene scene = test::OfficeScene();
    const geometry::PointCloud cloud =
        test::SimulateCloud(scene, geometry::ScannerGeometry{}, Eigen::Isometry3d::Identity(),
                            0.01, rng);
    std::vector<Eigen::Vector3d> points = VoxelDownsample(cloud.points, 0.1);
    for (std::size_t i = 0, n = points.size(); i < n; i += 40) points.push_back(points[i]);
    const PointCloudTarget target(points);
    const Eigen::Isometry3d step = geometry::FromXyzRpy(0.02, -0.01, 0.005, 0.0, 0.0,
                                                        geometry::DegToRad(0.5));
    std::vector<Eigen::Vector3d> before, after, normals;
    for (std::size_t i = 0; i < points.size(); i += 3) {
        before.push_back(points[i] + Eigen::Vector3d(0.03, 0.0, 0.0));
        after.push_back(step * before.back());
        normals.push_back(target.normals()[i]);
    }
    for (bool facing : {false, true}) {
        std::vector<Correspondence> previous, cold, warm;
        const auto find = [&](const std::vector<Eigen::Vector3d>& q, std::vector<Correspondence>& out,
                              const std::vector<Correspondence>* hint) {
            if (facing)
                target.FindFacingCorrespondences(q, normals, 0.5, 0.5, out, hint);
            else
                target.FindCorrespondences(q, 0.5, out, hint);
        };
        find(before, previous, nullptr);
        find(after, cold, nullptr);
        find(after, warm, &previous);
        ASSERT_GT(cold.size(), after.size() / 2);
        ASSERT_EQ(warm.size(), cold.size());
        for (std::size_t i = 0; i < cold.size(); ++i) {
            ASSERT_EQ(warm[i].source_index, cold[i].source_index);
            ASSERT_EQ(warm[i].target_index, cold[i].target_index);
            ASSERT_EQ(warm[i].distance2, cold[i].distance2);
        }
    }
}

TEST(IcpConfigTest, ValidateNamesEachProblem) {
    IcpConfig c;
    EXPECT_TRUE(Validate(c).empty());
    c.distance_shrink_factor = 1.5;
    c.initial_max_distance_m = 0.01;
    const auto errors = Validate(c);
    EXPECT_EQ(errors.size(), 2u);
    IcpMethod m{};
    EXPECT_TRUE(ParseIcpMethod("p2p", m));
    EXPECT_EQ(m, IcpMethod::kPointToPoint);
    RobustLoss l{};
    EXPECT_TRUE(ParseRobustLoss("cauchy", l));
    EXPECT_FALSE(ParseRobustLoss("tukey", l));
}

}  // namespace
}  // namespace ariadne::registration
