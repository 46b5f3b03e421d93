#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "geometry/Transform3.hpp"
#include "registration/ConstraintAnalysis.hpp"
#include "registration/IcpSteps.hpp"
#include "registration/PointToPlaneCost.hpp"
#include "registration/PointToPointCost.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::registration {
namespace {

/// Points on the six faces of an axis-aligned box (inside view) with their normals.
void BoxSurface(double sx, double sy, double sz, int n, std::mt19937& rng,
                std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals,
                bool with_x_walls = true) {
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const Eigen::Vector3d half(sx / 2, sy / 2, sz / 2);
    for (int face = 0; face < 6; ++face) {
        const int axis = face / 2;
        if (axis == 0 && !with_x_walls) continue;
        const double sign = face % 2 == 0 ? -1.0 : 1.0;
        for (int i = 0; i < n; ++i) {
            Eigen::Vector3d p(u(rng) * sx, u(rng) * sy, u(rng) * sz);
            p(axis) = sign * half(axis);
            Eigen::Vector3d normal = Eigen::Vector3d::Zero();
            normal(axis) = -sign;  // towards the inside
            points.push_back(p);
            normals.push_back(normal);
        }
    }
}

std::vector<Correspondence> ExactMatches(const std::vector<Eigen::Vector3d>& target,
                                         const std::vector<Eigen::Vector3d>& normals) {
    std::vector<Correspondence> matches(target.size());
    for (std::size_t i = 0; i < target.size(); ++i) {
        matches[i].source_index = static_cast<std::uint32_t>(i);
        matches[i].target_point = target[i];
        matches[i].target_normal = normals[i];
    }
    return matches;
}

TEST(IcpSteps, IncrementRoundTrip) {
    const Eigen::Isometry3d T = geometry::FromXyzRpy(1, 2, 0.3, 0.1, -0.2, 0.7);
    const Eigen::Isometry3d delta_T = geometry::FromXyzRpy(0.05, -0.02, 0.01, 0.02, 0.01, -0.03);
    const Vector6d delta = IncrementOf(delta_T, T.translation());
    test::ExpectPoseNear(delta_T * T, ApplyIncrement(T, delta), 1e-12, 1e-12);
}

TEST(IcpSteps, PointToPointRecoversExactRigidMotion) {
    std::mt19937 rng(1);
    std::vector<Eigen::Vector3d> target, normals;
    BoxSurface(6, 4, 3, 100, rng, target, normals);
    const Eigen::Isometry3d motion = geometry::FromXyzRpy(0.3, -0.2, 0.1, 0.1, 0.05, -0.3);
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : target) moved.push_back(motion.inverse() * p);
    std::vector<Correspondence> matches = ExactMatches(target, normals);
    for (auto& m : matches) m.distance2 = (moved[m.source_index] - m.target_point).squaredNorm();
    const Eigen::Isometry3d fit = SolvePointToPoint(moved, matches, RobustLoss::kNone, 1.0);
    test::ExpectPoseNear(motion, fit, 1e-7, 1e-9);  // acos resolves ~1e-8 rad
}

TEST(IcpSteps, PointToPlaneGaussNewtonConvergesQuadratically) {
    std::mt19937 rng(2);
    std::vector<Eigen::Vector3d> target, normals;
    BoxSurface(6, 4, 3, 200, rng, target, normals);
    const Eigen::Isometry3d truth = geometry::FromXyzRpy(0.1, -0.05, 0.02, 0.02, -0.01, 0.05);
    std::vector<Eigen::Vector3d> source;
    for (const auto& p : target) source.push_back(truth.inverse() * p);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    std::vector<double> errors{geometry::ComparePoses(truth, T).translation_m};
    for (int k = 0; k < 3; ++k) {
        std::vector<Eigen::Vector3d> moved;
        for (const auto& p : source) moved.push_back(T * p);
        // Exact planes: the same point index on the same face.
        const LinearSystem s = BuildPointToPlaneSystem(moved, ExactMatches(target, normals),
                                                       T.translation(), RobustLoss::kNone, 1.0);
        T = ApplyIncrement(T, SolveConstrained(s.H, s.g, ConstraintAnalysis{}));
        errors.push_back(geometry::ComparePoses(truth, T).translation_m);
    }
    // Newton on exact planes: the error roughly squares each step (0.1 m -> ~1e-3 -> ~1e-7).
    EXPECT_LT(errors[1], 0.05 * errors[0]);
    EXPECT_LT(errors[2], 10.0 * errors[1] * errors[1] + 1e-12);
    test::ExpectPoseNear(truth, T, 1e-7, 1e-9);
}

TEST(IcpSteps, StepControlHalvesReversalsAndExtrapolatesLinearConvergence) {
    Vector6d previous = Vector6d::Zero();
    previous(0) = 1e-3;
    const auto control = [](const Vector6d& raw, const Vector6d& prev, double prev_scale = 1.0,
                            bool at_final = true) {
        return ControlStep(raw, prev, prev_scale, at_final);
    };
    Vector6d reversed = -0.8 * previous;
    EXPECT_TRUE(control(reversed, previous).delta.isApprox(0.5 * reversed));
    EXPECT_DOUBLE_EQ(control(reversed, previous).scale, 0.5);
    const Vector6d continuing = 0.5 * previous;  // rho = 0.5: the series sums to 2 x the step
    EXPECT_TRUE(control(continuing, previous).delta.isApprox(2.0 * continuing));
    EXPECT_DOUBLE_EQ(control(continuing, previous).scale, 2.0);
    EXPECT_TRUE(control(0.9 * previous, previous).delta.isApprox(4.0 * 0.9 * previous));  // cap
    Vector6d sideways = Vector6d::Zero();
    sideways(1) = 5e-4;
    EXPECT_TRUE(control(sideways, previous).delta.isApprox(sideways));  // not aligned
    // Coarse distances: untouched.
    EXPECT_TRUE(control(reversed, previous, 1.0, false).delta.isApprox(reversed));
    EXPECT_TRUE(control(continuing, Vector6d::Zero()).delta.isApprox(continuing));
}

/// After a halved step about half of it is left to do: the next step continues at about half the
/// length, which is no sign of linear convergence and must not be extrapolated (doing so
/// overshot, was halved again, and cycled for tens of iterations on the lpm pair).
TEST(IcpSteps, StepControlDoesNotExtrapolateAfterAScaledStep) {
    Vector6d previous = Vector6d::Zero();
    previous(0) = 1e-3;
    const Vector6d continuing = 0.5 * previous;
    for (const double previous_scale : {0.5, 2.0, 4.0}) {
        const ControlledStep step = ControlStep(continuing, previous, previous_scale, true);
        EXPECT_TRUE(step.delta.isApprox(continuing)) << previous_scale;
        EXPECT_DOUBLE_EQ(step.scale, 1.0);
        // A reversal is still halved.
        EXPECT_DOUBLE_EQ(ControlStep(-continuing, previous, previous_scale, true).scale, 0.5);
    }
}

/// The fixed-point iteration x <- x + (1 - m)(x* - x) of linear convergence, controlled: plain
/// steps alternate with extrapolations towards x* (the geometric series summed, up to the cap);
/// and an oscillating one, x <- x + (1 + m)(x* - x), contracts under the halving.
TEST(IcpSteps, StepControlReachesTheFixedPointOfALinearIteration) {
    for (const double m : {0.5, 0.8}) {
        for (const double sign : {1.0, -1.0}) {
            Vector6d x = Vector6d::Zero(), target = Vector6d::Zero(), previous = Vector6d::Zero();
            target << 0.3, -0.2, 0.1, 0.02, 0.01, -0.03;
            double previous_scale = 1.0;
            int k = 0;
            for (; k < 60 && (target - x).norm() > 1e-9; ++k) {
                const Vector6d raw = (1.0 - sign * m) * (target - x);
                const ControlledStep step = ControlStep(raw, previous, previous_scale, true);
                x += step.delta;
                previous = raw;
                previous_scale = step.scale;
            }
            EXPECT_LT((target - x).norm(), 1e-9) << m << " " << sign;
            // Unaccelerated, m = 0.8 needs about 90 steps to 1e-9 (with the cap of 4 on the
            // extrapolation, 5 for m = 0.8, 22 here); the oscillating case contracts by halving.
            EXPECT_LT(k, sign > 0.0 ? 25 : 60) << m << " " << sign;
        }
    }
}

TEST(ConstraintAnalysis, BoxIsConstrainedCorridorIsNotAlongItsAxis) {
    std::mt19937 rng(3);
    for (bool x_walls : {true, false}) {
        std::vector<Eigen::Vector3d> points, normals;
        // A corridor section as a scanner samples it (points within +-8 m), without end walls.
        BoxSurface(x_walls ? 6 : 16, 2.4, 2.8, 300, rng, points, normals, x_walls);
        const LinearSystem s =
            BuildPointToPlaneSystem(points, ExactMatches(points, normals),
                                    Eigen::Vector3d(0.5, 0.1, 0.8), RobustLoss::kNone, 1.0);
        const ConstraintAnalysis a =
            AnalyzeConstraint(s.H.topLeftCorner<3, 3>(), s.rotation_structure, s.weight_sum, 0.02);
        ASSERT_TRUE(a.available);
        EXPECT_NEAR(a.translation_eigenvalues.sum(), 1.0, 1e-9);  // shares of unit normals
        if (x_walls) {
            EXPECT_EQ(a.num_degenerate, 0) << a.DescribeDegenerate();
            EXPECT_GT(a.axis_constraint(0), 0.2);
            continue;
        }
        EXPECT_EQ(a.num_degenerate, 1)
            << a.DescribeDegenerate() << " | " << a.rotation_eigenvalues.transpose();
        EXPECT_TRUE(a.translation_degenerate[0]);
        EXPECT_NEAR(std::abs(a.translation_eigenvectors(0, 0)), 1.0, 1e-9);  // along x
        EXPECT_LT(a.axis_constraint(0), 1e-9);
        EXPECT_FALSE(a.DescribeDegenerate().empty());
        // Solution remapping: a step never moves along x, and still corrects y.
        Vector6d g = Vector6d::Zero();
        g(0) = -5.0;
        g(1) = -3.0;
        const Vector6d delta = SolveConstrained(s.H, g, a);
        EXPECT_NEAR(delta(0), 0.0, 1e-12);
        EXPECT_GT(std::abs(delta(1)), 1e-6);
        EXPECT_NEAR(ProjectToConstrained(Vector6d::Constant(1.0), a)(0), 0.0, 1e-12);
        const Matrix6d B = a.Basis();
        EXPECT_TRUE((B.transpose() * B).isIdentity(1e-12));
    }
}

/// Central differences of a cost's residuals with respect to z.
Eigen::MatrixXd NumericJacobian(const ceres::CostFunction& cost, const Vector6d& z, int residuals) {
    Eigen::MatrixXd J(residuals, 6);
    for (int k = 0; k < 6; ++k) {
        Vector6d zp = z, zm = z;
        zp(k) += 1e-6;
        zm(k) -= 1e-6;
        Eigen::VectorXd rp(residuals), rm(residuals);
        const double* pp[] = {zp.data()};
        const double* pm[] = {zm.data()};
        cost.Evaluate(pp, rp.data(), nullptr);
        cost.Evaluate(pm, rm.data(), nullptr);
        J.col(k) = (rp - rm) / 2e-6;
    }
    return J;
}

TEST(CeresCosts, AnalyticJacobiansMatchFiniteDifferences) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-1, 1);
    Matrix6d B;
    for (int i = 0; i < 36; ++i) B(i / 6, i % 6) = u(rng);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Vector3d q(3 * u(rng), 3 * u(rng), u(rng)), c(u(rng), u(rng), 0.5),
            p(3 * u(rng), u(rng), u(rng));
        const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        Vector6d z;
        for (int i = 0; i < 6; ++i) z(i) = 0.2 * u(rng);
        const double* params[] = {z.data()};
        std::unique_ptr<ceres::CostFunction> plane(PointToPlaneCost::Create(q, c, p, n, &B));
        double r = 0.0;
        Eigen::Matrix<double, 1, 6> J_plane;
        double* jac_plane[] = {J_plane.data()};
        plane->Evaluate(params, &r, jac_plane);
        EXPECT_LT((J_plane - NumericJacobian(*plane, z, 1)).norm(), 1e-6);
        std::unique_ptr<ceres::CostFunction> point(PointToPointCost::Create(q, c, p, &B));
        Eigen::Vector3d r3;
        Eigen::Matrix<double, 3, 6, Eigen::RowMajor> J_point;
        double* jac_point[] = {J_point.data()};
        point->Evaluate(params, r3.data(), jac_point);
        EXPECT_LT((Eigen::MatrixXd(J_point) - NumericJacobian(*point, z, 3)).norm(), 1e-6);
        // At z = 0 the residual is the linearised one of the steps.
        const Vector6d zero = Vector6d::Zero();
        const double* at_zero[] = {zero.data()};
        plane->Evaluate(at_zero, &r, nullptr);
        EXPECT_NEAR(r, n.dot(q - p), 1e-12);
    }
}

}  // namespace
}  // namespace ariadne::registration
