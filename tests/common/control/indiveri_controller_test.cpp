#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/IndiveriController.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::DegToRad;
using geometry::Pose2;
constexpr double kPi = std::numbers::pi;

TEST(IndiveriValidate, DefaultsAreValidAndEachConditionIsChecked) {
    EXPECT_TRUE(Validate(IndiveriConfig{}).empty());
    auto bad = [](auto mutate) {
        IndiveriConfig c;
        mutate(c);
        return Validate(c);
    };
    EXPECT_EQ(bad([](auto& c) { c.gamma_1ps = 0.0; }).size(), 1u);
    EXPECT_EQ(bad([](auto& c) { c.h = 1.0; }).size(), 2u);  // h and then beta < h + 1 = 2 fail
    EXPECT_EQ(bad([](auto& c) { c.beta = 2.0; }).size(), 1u);
    EXPECT_EQ(bad([](auto& c) { c.beta = 3.0; }).size(), 1u);  // h + 1 = 3 excluded
    EXPECT_EQ(bad([](auto& c) { c.position_tolerance_m = 0.0; }).size(), 1u);
    EXPECT_EQ(bad([](auto& c) { c.yaw_tolerance_rad = -1.0; }).size(), 1u);
    EXPECT_EQ(bad([](auto& c) { c.min_speed_mps = -0.1; }).size(), 1u);
    EXPECT_EQ(bad([](auto& c) { c.gamma_1ps = std::nan(""); }).size(), 1u);
    EXPECT_NE(bad([](auto& c) { c.beta = 3.0; }).front().find("beta"), std::string::npos);
}

TEST(IndiveriPolar, AnalyticCases) {
    // Robot 2 m behind the goal on its x axis, facing it: e = 2, theta = 0, alpha = 0.
    PolarError p = ToPolar({-2.0, 0.0, 0.0});
    EXPECT_DOUBLE_EQ(p.e_m, 2.0);
    EXPECT_DOUBLE_EQ(p.theta_rad, 0.0);
    EXPECT_DOUBLE_EQ(p.alpha_rad, 0.0);
    // Robot at (0, -3) facing +x: goal lies straight left of it.
    p = ToPolar({0.0, -3.0, 0.0});
    EXPECT_DOUBLE_EQ(p.theta_rad, kPi / 2);
    EXPECT_DOUBLE_EQ(p.alpha_rad, kPi / 2);
    // Robot past the goal on +x: theta = pi exactly, never -pi, for +0 and -0 alike.
    EXPECT_DOUBLE_EQ(ToPolar({1.0, 0.0, 0.0}).theta_rad, kPi);
    EXPECT_DOUBLE_EQ(ToPolar({1.0, -0.0, 0.0}).theta_rad, kPi);
    // alpha wraps into (-pi, pi]: theta = 3 pi/4, phi = -3 pi/4 gives alpha = 3 pi/2 -> -pi/2.
    p = ToPolar({1.0, -1.0, -3 * kPi / 4});
    EXPECT_NEAR(p.theta_rad, 3 * kPi / 4, 1e-15);
    EXPECT_NEAR(p.alpha_rad, -kPi / 2, 1e-15);
    EXPECT_NEAR(p.phi_rad, -3 * kPi / 4, 1e-15);
}

TEST(IndiveriPolar, AnglesAlwaysInHalfOpenRange) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> xy(-5.0, 5.0), yaw(-10.0, 10.0);
    for (int i = 0; i < 2000; ++i) {
        const PolarError p = ToPolar({xy(rng), xy(rng), yaw(rng)});
        for (double a : {p.theta_rad, p.alpha_rad, p.phi_rad}) {
            EXPECT_GT(a, -kPi);
            EXPECT_LE(a, kPi);
        }
        EXPECT_NEAR(geometry::AngleDiff(p.theta_rad - p.phi_rad, p.alpha_rad), 0.0, 1e-12);
    }
}

TEST(IndiveriSinOverX, ExactNearZeroAndContinuous) {
    EXPECT_EQ(SinOverX(0.0), 1.0);
    for (double x : {1e-12, 1e-8, 5e-5, 9.9e-5, 1.01e-4, 1e-3, 0.5, 3.0}) {
        // Compare against long double as an independent reference.
        const long double ref = std::sin(static_cast<long double>(x)) / static_cast<long double>(x);
        EXPECT_NEAR(SinOverX(x), static_cast<double>(ref), 2e-16) << x;
        EXPECT_DOUBLE_EQ(SinOverX(-x), SinOverX(x));
    }
    EXPECT_NEAR(SinOverX(kPi), 0.0, 1e-16);
}

TEST(IndiveriLaw, CurvatureMatchesTheFormulaAtAKnownPose) {
    IndiveriConfig c;
    c.gamma_1ps = 0.7;
    c.h = 2.5;
    c.beta = 3.1;
    const Pose2 T_goal_robot{-3.0, 1.5, DegToRad(20.0)};
    const double e = std::hypot(3.0, 1.5);
    const double theta = std::atan2(-1.5, 3.0);
    const double alpha = theta - DegToRad(20.0);
    const double curvature =
        std::sin(alpha) / e + c.h * theta * std::sin(alpha) / (e * alpha) + c.beta * alpha / e;
    const IndiveriOutput out = ComputeIndiveri(c, T_goal_robot);
    ASSERT_EQ(out.mode, ControlMode::kTrack);
    EXPECT_NEAR(out.u_mps, c.gamma_1ps * e, 1e-14);
    EXPECT_NEAR(out.curvature_1pm, curvature, 1e-14);
    EXPECT_NEAR(out.omega_radps, c.gamma_1ps * e * curvature, 1e-14);
}

TEST(IndiveriLaw, LyapunovFunctionDecreasesAsMinusGammaBetaAlphaSquared) {
    // Closed loop in (e, theta, alpha): e' = -u cos a, theta' = u sin a / e, a' = theta' - omega.
    // With Indiveri's law V = (a^2 + h theta^2)/2 has V' = -gamma beta a^2 (for u = gamma e).
    IndiveriConfig c;
    c.min_speed_mps = 0.0;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> xy(-8.0, 8.0), yaw(-kPi, kPi);
    for (int i = 0; i < 500; ++i) {
        const Pose2 p{xy(rng), xy(rng), yaw(rng)};
        const IndiveriOutput out = ComputeIndiveri(c, p);
        if (out.mode != ControlMode::kTrack || std::abs(out.error.theta_rad) > 3.0) continue;
        const double e = out.error.e_m, th = out.error.theta_rad, a = out.error.alpha_rad;
        const double theta_dot = out.u_mps * std::sin(a) / e;
        const double alpha_dot = theta_dot - out.omega_radps;
        const double v_dot = a * alpha_dot + c.h * th * theta_dot;
        EXPECT_NEAR(v_dot, -c.gamma_1ps * c.beta * a * a, 1e-9);
    }
}

TEST(IndiveriLaw, ForwardOnlyEverywhere) {
    IndiveriConfig c;
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> xy(-10.0, 10.0), yaw(-kPi, kPi);
    for (int i = 0; i < 5000; ++i) {
        EXPECT_GE(ComputeIndiveri(c, {xy(rng), xy(rng), yaw(rng)}).u_mps, 0.0);
    }
    // Goal straight behind the robot: it still drives forward, turning.
    const IndiveriOutput behind = ComputeIndiveri(c, {2.0, 0.0, 0.0});
    EXPECT_GT(behind.u_mps, 0.0);
    EXPECT_GT(std::abs(behind.curvature_1pm), 0.0);
}

TEST(IndiveriLaw, StopToleranceTurnsInPlaceThenStands) {
    IndiveriConfig c;
    const IndiveriOutput align = ComputeIndiveri(c, {0.005, -0.003, DegToRad(10.0)});
    EXPECT_EQ(align.mode, ControlMode::kAlign);
    EXPECT_EQ(align.u_mps, 0.0);
    EXPECT_LT(align.omega_radps, 0.0);  // turns back towards yaw 0
    const IndiveriOutput done = ComputeIndiveri(c, {0.005, -0.003, DegToRad(0.3)});
    EXPECT_EQ(done.mode, ControlMode::kReached);
    EXPECT_EQ(done.u_mps, 0.0);
    EXPECT_EQ(done.omega_radps, 0.0);
    // Exactly at e = 0 nothing is undefined.
    const IndiveriOutput at = ComputeIndiveri(c, {0.0, 0.0, 0.0});
    EXPECT_EQ(at.mode, ControlMode::kReached);
    EXPECT_TRUE(std::isfinite(at.curvature_1pm));
}

TEST(IndiveriLaw, MinimumSpeedOnlyRaisesU) {
    IndiveriConfig c;
    c.min_speed_mps = 0.05;
    EXPECT_NEAR(ComputeIndiveri(c, {-0.03, 0.0, 0.0}).u_mps, 0.05, 1e-15);
    EXPECT_NEAR(ComputeIndiveri(c, {-3.0, 0.0, 0.0}).u_mps, 3.0, 1e-15);
    // The curvature, hence the path, does not depend on the speed floor.
    IndiveriConfig no_floor = c;
    no_floor.min_speed_mps = 0.0;
    const Pose2 p{-0.03, 0.02, 0.4};
    EXPECT_DOUBLE_EQ(ComputeIndiveri(c, p).curvature_1pm,
                     ComputeIndiveri(no_floor, p).curvature_1pm);
}

}  // namespace
}  // namespace ariadne::control
