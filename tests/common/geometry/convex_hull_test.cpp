// The convex hull (geometry/ConvexHull.hpp) of seeded random point sets.
#include "geometry/ConvexHull.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ariadne::geometry {
namespace {

TEST(ConvexHull, HoldsEveryPointIsConvexAndCounterClockwiseFromManyRandomSets) {
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int round = 0; round < 200; ++round) {
        std::vector<Eigen::Vector2d> points;
        const int count = 3 + round % 40;
        for (int i = 0; i < count; ++i) points.push_back({n(rng), 0.3 * n(rng)});
        points.push_back(points.front());  // a repeated point
        const Ring2 hull = ConvexHull(points);
        ASSERT_GE(hull.size(), 3u);
        EXPECT_GT(SignedArea(hull), 0.0);
        for (std::size_t i = 0; i < hull.size(); ++i) {  // strictly convex turns
            const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()],
                                  c = hull[(i + 2) % hull.size()];
            EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0);
        }
        for (const Eigen::Vector2d& p : points) {
            // Inside up to rounding: move the point a hair towards the centroid.
            Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
            for (const auto& h : hull) centroid += h / static_cast<double>(hull.size());
            EXPECT_TRUE(PointInRing(hull, p + 1e-9 * (centroid - p)));
        }
    }
}

TEST(ConvexHull, FewerThanThreeDistinctPointsComeBackDeduplicated) {
    EXPECT_TRUE(ConvexHull({}).empty());
    EXPECT_EQ(ConvexHull({{1, 1}, {1, 1}, {0, 0}}).size(), 2u);
}

}  // namespace
}  // namespace ariadne::geometry
