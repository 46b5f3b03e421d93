#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "control/TrackingController.hpp"
#include "control/Unicycle.hpp"
#include "control/VelocityLimiter.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::Pose2;

TEST(VelocityLimits, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(VelocityLimits{}).empty());
    VelocityLimits l;
    l.max_angular_acceleration_radps2 = 0.0;
    const auto errors = Validate(l);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("max_angular_acceleration_radps2"), std::string::npos);
}

TEST(LimitAlongPath, UntouchedWithinLimits) {
    const VelocityLimits l;
    const LimitedCommand out = LimitAlongPath(l, 0.3, 0.5, {0.3, 0.15}, 0.02);
    EXPECT_DOUBLE_EQ(out.scale, 1.0);
    EXPECT_DOUBLE_EQ(out.command.v_mps, 0.3);
    EXPECT_DOUBLE_EQ(out.command.omega_radps, 0.15);
    EXPECT_FALSE(out.flags.speed_limited || out.flags.turn_limited ||
                 out.flags.acceleration_limited || out.flags.acceleration_exceeded);
}

TEST(LimitAlongPath, EveryLimitHoldsAndCurvatureIsKept) {
    const VelocityLimits l;
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(0.01, 15.0), c(-20.0, 20.0), v(0.0, 0.8), w(-1.0, 1.0);
    const double dt = 0.02;
    for (int i = 0; i < 20000; ++i) {
        const double u_d = u(rng), c_d = c(rng);
        const VelocityCommand prev{v(rng), w(rng)};
        const LimitedCommand out = LimitAlongPath(l, u_d, c_d, prev, dt);
        EXPECT_GE(out.command.v_mps, 0.0);
        EXPECT_LE(out.command.v_mps, l.max_speed_mps * (1 + 1e-12));
        EXPECT_LE(std::abs(out.command.omega_radps), l.max_angular_speed_radps * (1 + 1e-12));
        if (out.command.v_mps > 1e-9) {
            EXPECT_NEAR(out.command.omega_radps / out.command.v_mps, c_d,
                        1e-9 * std::abs(c_d) + 1e-12);
        }
        EXPECT_LE(out.command.v_mps - prev.v_mps, l.max_acceleration_mps2 * dt * (1 + 1e-9));
        if (!out.flags.acceleration_exceeded) {
            EXPECT_LE(std::abs(out.command.v_mps - prev.v_mps),
                      l.max_acceleration_mps2 * dt * (1 + 1e-9));
            EXPECT_LE(std::abs(out.command.omega_radps - prev.omega_radps),
                      l.max_angular_acceleration_radps2 * dt * (1 + 1e-9));
        }
    }
}

TEST(LimitAlongPath, SpeedAndTurnRateSaturationScaleBoth) {
    VelocityLimits l;
    l.max_acceleration_mps2 = 1e9;
    l.max_angular_acceleration_radps2 = 1e9;
    // u = 2 m/s on c = 0.25 1/m: speed limit binds, scale 0.4.
    LimitedCommand out = LimitAlongPath(l, 2.0, 0.25, {}, 0.02);
    EXPECT_NEAR(out.scale, 0.4, 1e-15);
    EXPECT_NEAR(out.command.omega_radps, 0.2, 1e-15);
    EXPECT_TRUE(out.flags.speed_limited);
    // u = 0.5 on c = 5: omega would be 2.5 rad/s, the turn limit binds: v = 1/5 = 0.2.
    out = LimitAlongPath(l, 0.5, 5.0, {}, 0.02);
    EXPECT_NEAR(out.command.v_mps, 0.2, 1e-15);
    EXPECT_NEAR(out.command.omega_radps, 1.0, 1e-15);
    EXPECT_TRUE(out.flags.turn_limited);
}

TEST(LimitAlongPath, AccelerationFromRestRampsUp) {
    const VelocityLimits l;
    const LimitedCommand out = LimitAlongPath(l, 5.0, 0.0, {}, 0.02);
    EXPECT_NEAR(out.command.v_mps, 0.01, 1e-15);  // 0.5 m/s^2 * 20 ms
    EXPECT_TRUE(out.flags.acceleration_limited);
}

TEST(LimitAlongPath, DecelerationIsRampedOnThePath) {
    const VelocityLimits l;
    // The law asks to drop from 0.8 to 0.3 m/s: the ramp keeps 0.79 and the same curvature.
    const LimitedCommand out = LimitAlongPath(l, 0.3, 0.5, {0.8, 0.4}, 0.02);
    EXPECT_NEAR(out.command.v_mps, 0.79, 1e-12);
    EXPECT_NEAR(out.command.omega_radps, 0.395, 1e-12);
    EXPECT_GT(out.scale, 1.0);
}

TEST(LimitAlongPath, CurvatureSignFlipMeetsAngularAccelerationAsCloselyAsPossible) {
    const VelocityLimits l;
    // Turning left at 0.8 rad/s, the law now wants a right turn: any forward scale makes omega
    // negative, so the smallest allowed scale is taken and the violation is flagged.
    const LimitedCommand out = LimitAlongPath(l, 0.5, -2.0, {0.4, 0.8}, 0.02);
    EXPECT_TRUE(out.flags.acceleration_exceeded);
    EXPECT_NEAR(out.command.v_mps, 0.39, 1e-12);  // linear deceleration limit holds
    EXPECT_NEAR(out.command.omega_radps, -0.78, 1e-12);
}

TEST(LimitRotation, TurnInPlaceLimits) {
    const VelocityLimits l;
    LimitedCommand out = LimitRotation(l, 3.0, {}, 0.02);
    EXPECT_EQ(out.command.v_mps, 0.0);
    EXPECT_NEAR(out.command.omega_radps, 0.03, 1e-15);  // 1.5 rad/s^2 * 20 ms
    out = LimitRotation(l, -3.0, {0.0, -1.0}, 0.02);
    EXPECT_NEAR(out.command.omega_radps, -1.0, 1e-15);
    EXPECT_TRUE(out.flags.turn_limited);
}

// ---- Saturation keeps the path ------------------------------------------------------------

struct PathSample {
    double s_m;
    Pose2 pose;
};

using Limiter =
    std::function<VelocityCommand(const IndiveriOutput&, const VelocityCommand&, double)>;

// Runs the law at 1 kHz until the tracking phase ends; records the path by arc length.
std::vector<PathSample> TrackPath(const IndiveriConfig& law, const Limiter& limit,
                                  const Pose2& start) {
    std::vector<PathSample> path{{0.0, start}};
    Pose2 pose = start;
    VelocityCommand prev;
    const double dt = 1e-3;
    for (int k = 0; k < 2'000'000; ++k) {
        const IndiveriOutput out = ComputeIndiveri(law, pose);
        if (out.mode != ControlMode::kTrack) break;
        prev = limit(out, prev, dt);
        pose = IntegrateUnicycle(pose, prev.v_mps, prev.omega_radps, dt);
        path.push_back({path.back().s_m + prev.v_mps * dt, pose});
    }
    return path;
}

Eigen::Vector2d AtArcLength(const std::vector<PathSample>& path, double s) {
    auto it = std::lower_bound(path.begin(), path.end(), s,
                               [](const PathSample& p, double v) { return p.s_m < v; });
    if (it == path.begin()) return path.front().pose.Translation();
    if (it == path.end()) return path.back().pose.Translation();
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double t = (s - a.s_m) / std::max(1e-15, b.s_m - a.s_m);
    return (1 - t) * a.pose.Translation() + t * b.pose.Translation();
}

// Largest distance between the two paths at equal arc length, and the difference in length.
std::pair<double, double> PathDeviation(const std::vector<PathSample>& a,
                                        const std::vector<PathSample>& b) {
    double worst = 0.0;
    for (const auto& p : a) {
        worst = std::max(worst, (p.pose.Translation() - AtArcLength(b, p.s_m)).norm());
    }
    return {worst, std::abs(a.back().s_m - b.back().s_m)};
}

TEST(Saturation, ScalingUKeepsThePathWhileClampingEachDoesNot) {
    IndiveriConfig law;
    law.min_speed_mps = 0.0;  // let u = gamma e fall; tracking ends at the stop tolerance
    VelocityLimits tight;
    tight.max_speed_mps = 0.3;
    tight.max_angular_speed_radps = 0.4;
    tight.max_acceleration_mps2 = 0.3;
    tight.max_angular_acceleration_radps2 = 0.8;
    VelocityLimits loose{1e3, 1e3, 1e9, 1e9};
    const auto scaled = [](const VelocityLimits& l) {
        return [l](const IndiveriOutput& o, const VelocityCommand& prev, double dt) {
            return LimitAlongPath(l, o.u_mps, o.curvature_1pm, prev, dt).command;
        };
    };
    // Control: the naive saturation clamps v and omega separately, which bends the path.
    const auto clamped = [&](const IndiveriOutput& o, const VelocityCommand&, double) {
        return VelocityCommand{std::min(o.u_mps, tight.max_speed_mps),
                               std::clamp(o.omega_radps, -tight.max_angular_speed_radps,
                                          tight.max_angular_speed_radps)};
    };
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> xy(-6.0, 6.0), yaw(-std::numbers::pi, std::numbers::pi);
    double worst_scaled = 0.0, best_clamped = 1e9;
    for (int i = 0; i < 12; ++i) {
        const Pose2 start{xy(rng), xy(rng), yaw(rng)};
        if (std::hypot(start.x_m, start.y_m) < 2.0) continue;
        const auto reference = TrackPath(law, scaled(loose), start);
        const auto [dev, dlen] = PathDeviation(TrackPath(law, scaled(tight), start), reference);
        EXPECT_LT(dev, 0.01) << "start " << i;
        EXPECT_LT(dlen, 0.01) << "start " << i;
        worst_scaled = std::max(worst_scaled, dev);
        best_clamped =
            std::min(best_clamped, PathDeviation(TrackPath(law, clamped, start), reference).first);
    }
    std::printf("path deviation: scaled <= %.4f m, clamped >= %.3f m\n", worst_scaled,
                best_clamped);
    EXPECT_GT(best_clamped, 0.05) << "the comparison cannot tell a kept path from a bent one";
}

}  // namespace
}  // namespace ariadne::control
