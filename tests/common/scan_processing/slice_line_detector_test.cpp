#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "geometry/Angles.hpp"
#include "scan_processing/SliceLineDetector.hpp"

namespace ariadne::scan_processing {
namespace {

// A horizontal 181-ray fan at z = 0.85 over 2D wall segments (x, y), with seeded range noise.
struct Segment {
    Eigen::Vector2d a, b;
};

constexpr int kRays = 181;
const double kStep = geometry::DegToRad(180.0) / (kRays - 1);

SliceProfile Fan(const std::vector<Segment>& walls, double noise_m, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_m);
    SliceProfile profile;
    profile.origin_robot = Eigen::Vector3d(0.0, 0.0, 0.85);
    for (int ray = 0; ray < kRays; ++ray) {
        const double az = -0.5 * std::numbers::pi + kStep * ray;
        const Eigen::Vector2d d(std::cos(az), std::sin(az));
        double best = std::numeric_limits<double>::infinity();
        for (const Segment& w : walls) {
            const Eigen::Vector2d e = w.b - w.a;
            const double denom = d.x() * e.y() - d.y() * e.x();
            if (std::abs(denom) < 1e-12) continue;
            const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / denom;
            const double s = (w.a.x() * d.y() - w.a.y() * d.x()) / denom;
            if (t > 0.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
        }
        if (!std::isfinite(best)) continue;
        const double r = best + noise(rng);
        profile.points.push_back(
            {profile.origin_robot + r * Eigen::Vector3d(d.x(), d.y(), 0.0), r, ray});
    }
    return profile;
}

double Angle2d(const SliceLine& line) {
    const Eigen::Vector3d d = line.end - line.start;
    return std::atan2(d.y(), d.x());
}

double AxisDifferenceDeg(double a, double b) {
    double d = std::fmod(std::abs(a - b), std::numbers::pi);
    return geometry::RadToDeg(std::min(d, std::numbers::pi - d));
}

TEST(SliceLineDetector, RoomCornerGivesTwoLinesMeetingAtTheCorner) {
    const SliceLineDetector detector(LineDetectionConfig{}, kStep);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.5, 0.5);
    for (int trial = 0; trial < 20; ++trial) {
        // Two walls meeting at a right angle in front of the scanner, perturbed each trial.
        const Eigen::Vector2d corner(3.0 + jitter(rng), 1.0 + jitter(rng));
        const double yaw = 0.3 * jitter(rng);
        const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
        const std::vector<Segment> walls = {{corner - 6.0 * v, corner}, {corner, corner - 6.0 * u}};
        const auto lines = detector.Detect(Fan(walls, 0.01, 100u + static_cast<unsigned>(trial)));
        ASSERT_EQ(lines.size(), 2u) << "trial " << trial;
        for (const SliceLine& line : lines) {
            const double to_u = AxisDifferenceDeg(Angle2d(line), std::atan2(u.y(), u.x()));
            const double to_v = AxisDifferenceDeg(Angle2d(line), std::atan2(v.y(), v.x()));
            EXPECT_LT(std::min(to_u, to_v), 1.5) << "trial " << trial;
            EXPECT_LT(line.rms_m, 0.02);
        }
        // Both lines end at the corner, within about one ray spacing.
        const double gap = std::min((lines[0].end.head<2>() - corner).norm(),
                                    (lines[0].start.head<2>() - corner).norm());
        EXPECT_LT(gap, 0.12) << "trial " << trial;
        EXPECT_LE(lines[1].first_ray - lines[0].last_ray, 3)
            << "at most the corner's own returns left out";
    }
}

TEST(SliceLineDetector, DepthJumpSeparatesBoxFromWallBehind) {
    const SliceLineDetector detector(LineDetectionConfig{}, kStep);
    // A wall at x = 4 and a 1 m wide box face at x = 2.5 in front of it.
    const std::vector<Segment> scene = {{{4.0, -6.0}, {4.0, 6.0}}, {{2.5, -0.5}, {2.5, 0.5}}};
    const auto lines = detector.Detect(Fan(scene, 0.01, 3u));
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_NEAR(lines[1].start.x(), 2.5, 0.03);
    EXPECT_NEAR(lines[1].end.x(), 2.5, 0.03);
    EXPECT_NEAR((lines[1].end - lines[1].start).norm(), 1.0, 0.1);
    for (const SliceLine& line : {lines[0], lines[2]}) {
        EXPECT_NEAR(line.start.x(), 4.0, 0.03);
        EXPECT_NEAR(line.end.x(), 4.0, 0.03);
    }
}

TEST(SliceLineDetector, FarNoisyWallStaysOneLine) {
    // Range-adaptive thresholds: 1 cm noise on a wall 8 m away must not split it.
    const SliceLineDetector detector(LineDetectionConfig{}, kStep);
    for (std::uint32_t seed = 0; seed < 10; ++seed) {
        const auto lines = detector.Detect(Fan({{{8.0, -3.0}, {8.0, 3.0}}}, 0.01, seed));
        ASSERT_EQ(lines.size(), 1u) << "seed " << seed;
        EXPECT_GT(lines[0].num_points, 35);
    }
}

TEST(SliceLineDetector, TooFewPointsAndEmptyProfilesGiveNoLines) {
    const SliceLineDetector detector(LineDetectionConfig{}, kStep);
    EXPECT_TRUE(detector.Detect(SliceProfile{}).empty());
    // A 10 cm post at 3 m: two or three returns, not a line.
    EXPECT_TRUE(detector.Detect(Fan({{{3.0, -0.05}, {3.0, 0.05}}}, 0.0, 1u)).empty());
}

TEST(SliceLineDetector, MissingRaysBreakLines) {
    LineDetectionConfig config;
    config.max_missing_rays = 2;
    const SliceLineDetector detector(config, kStep);
    SliceProfile profile = Fan({{{3.0, -4.0}, {3.0, 4.0}}}, 0.0, 1u);
    ASSERT_EQ(detector.Detect(profile).size(), 1u);
    // Drop five consecutive returns in the middle: the wall falls apart into two lines.
    profile.points.erase(profile.points.begin() + 60, profile.points.begin() + 65);
    EXPECT_EQ(detector.Detect(profile).size(), 2u);
}

}  // namespace
}  // namespace ariadne::scan_processing
