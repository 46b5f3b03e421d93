#include <gtest/gtest.h>

#include <random>

#include "PlanningFixtures.hpp"
#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {
namespace {

// The outline points of a box and a wall segment, sampled every millimetre: the brute-force
// ground truth for the nearest obstacle point.
std::vector<Eigen::Vector2d> Outline(const geometry::OrientedBox& box,
                                     const geometry::LabeledSegment& wall) {
    std::vector<Eigen::Vector2d> points;
    const auto sample = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.001));
        for (int i = 0; i <= n; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / n));
    };
    const auto c = geometry::FootprintCorners(box);
    for (std::size_t i = 0; i < 4; ++i) sample(c[i], c[(i + 1) % 4]);
    sample(wall.a, wall.b);
    return points;
}

TEST(NearestObstacle, MatchesTheSampledOutlineOnEitherSideOfAHalfPlane) {
    const geometry::OrientedBox box = test::Box(2.0, 1.0, 0.8, 0.4, 0.6);
    const geometry::LabeledSegment wall{{-1.0, -1.0}, {4.0, -0.5}, geometry::EdgeLabel::kSeen};
    const EdgeGrid grid({wall});
    const std::vector<Eigen::Vector2d> outline = Outline(box, wall);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(-1.0, 4.0), y(-0.4, 2.5), angle(-3.14159, 3.14159);
    for (int trial = 0; trial < 200; ++trial) {
        const Eigen::Vector2d p(x(rng), y(rng));
        const HalfPlane side{p, {std::cos(angle(rng)), std::sin(angle(rng))}};
        for (const bool restricted : {false, true}) {
            double truth = 1e9;
            for (const auto& q : outline) {
                if (restricted && (q - side.origin_m).dot(side.normal) > 0.0) continue;
                truth = std::min(truth, (q - p).norm());
            }
            const auto nearest = NearestObstacleWithin(
                p, 10.0, grid, {box}, restricted ? std::optional<HalfPlane>(side) : std::nullopt);
            if (truth > 1e8) {  // every outline point lies on the other side
                EXPECT_FALSE(nearest.has_value()) << "trial " << trial;
                continue;
            }
            ASSERT_TRUE(nearest.has_value()) << "trial " << trial;
            EXPECT_NEAR(nearest->distance_m, truth, 0.001) << "trial " << trial;
            EXPECT_NEAR((nearest->point_m - p).norm(), nearest->distance_m, 1e-12);
            if (restricted) {
                EXPECT_LE((nearest->point_m - p).dot(side.normal), 1e-9);
            }
        }
    }
}

TEST(NearestObstacle, NoneBeyondTheSearchRadius) {
    const EdgeGrid grid({{{0.0, 0.0}, {1.0, 0.0}, geometry::EdgeLabel::kSeen}});
    EXPECT_FALSE(NearestObstacleWithin({0.5, 0.7}, 0.6, grid, {}).has_value());
    const auto near = NearestObstacleWithin({0.5, 0.7}, 0.8, grid, {});
    ASSERT_TRUE(near.has_value());
    EXPECT_NEAR(near->distance_m, 0.7, 1e-12);
    // Only the points above y = 0.1 count: the segment has none.
    EXPECT_FALSE(
        NearestObstacleWithin({0.5, 0.7}, 5.0, grid, {}, HalfPlane{{0.0, 0.1}, {0.0, -1.0}})
            .has_value());
}

}  // namespace
}  // namespace ariadne::planning
