// Boxes covering a convex region for the planner (mission/CoveringBoxes.hpp): seeded random
// convex regions, and a door jamb's region whose least-area box closes part of the door.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/ConvexHull.hpp"
#include "mission/BoxGeometry.hpp"
#include "mission/CoveringBoxes.hpp"

namespace ariadne::mission {
namespace {

using Eigen::Vector2d;

bool InBox(const geometry::OrientedBox& b, const Vector2d& p, double slack_m = 1e-9) {
    const Vector2d d = p - b.center_xy;
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    return std::abs(c * d.x() + s * d.y()) <= b.half_extent.x() + slack_m &&
           std::abs(-s * d.x() + c * d.y()) <= b.half_extent.y() + slack_m;
}

double DistanceToRegion(const ConvexRegion& r, const Vector2d& p) {
    bool inside = true;
    double best = 1e300;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const Vector2d a = r[i], b = r[(i + 1) % r.size()], e = b - a;
        if (e.x() * (p - a).y() - e.y() * (p - a).x() < 0.0) inside = false;  // CCW: left
        const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (a + t * e - p).norm());
    }
    return inside ? 0.0 : best;
}

ConvexRegion RandomRegion(std::mt19937& rng) {
    std::uniform_real_distribution<double> c(-5.0, 5.0), r(0.05, 1.5), a(0.0, 2.0 * M_PI);
    const Vector2d centre(c(rng), c(rng));
    const double stretch = r(rng) / r(rng);
    std::vector<Vector2d> points;
    for (int i = 0; i < 12; ++i) {
        const double t = a(rng), rho = r(rng);
        points.push_back(centre + Vector2d(rho * std::cos(t) * std::min(stretch, 5.0),
                                           rho * std::sin(t)));
    }
    return geometry::ConvexHull(points);
}

// Every point of the region lies in a box, every point of a box within a strip of the region,
// and the boxes cover no more area than the least-area box: 200 seeded regions.
TEST(CoveringBoxes, CoverTheRegionWithinAStripOfIt) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    constexpr double kStripM = 0.05, kTolM = 0.01;
    for (int trial = 0; trial < 200; ++trial) {
        const ConvexRegion region = RandomRegion(rng);
        ASSERT_GE(region.size(), 3u);
        const geometry::OrientedBox box = LeastAreaBox(region, 0.0, 0.0, 1.0);
        const auto boxes = CoveringBoxes(region, box, kStripM, kTolM);
        ASSERT_FALSE(boxes.empty());
        double area = 0.0;
        for (const auto& b : boxes) {
            area += 4.0 * b.half_extent.x() * b.half_extent.y();
            EXPECT_DOUBLE_EQ(b.z_min_m, 0.0);
            EXPECT_DOUBLE_EQ(b.z_max_m, 1.0);
        }
        EXPECT_LE(area, 4.0 * box.half_extent.x() * box.half_extent.y() * (1.0 + 1e-9) + 1e-7);
        for (int k = 0; k < 400; ++k) {  // points of the region (its vertices' convex mixes)
            const std::size_t i = rng() % region.size(), j = rng() % region.size(),
                              l = rng() % region.size();
            double a = unit(rng), b = unit(rng);
            if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
            const Vector2d p = region[i] + a * (region[j] - region[i]) + b * (region[l] - region[i]);
            EXPECT_TRUE(std::any_of(boxes.begin(), boxes.end(),
                                    [&](const auto& bx) { return InBox(bx, p, 1e-7); }))
                << "trial " << trial << " point " << p.transpose();
        }
        for (const auto& b : boxes) {  // the boxes' points stay near the region
            for (int k = 0; k < 50; ++k) {
                const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
                const Vector2d local((2.0 * unit(rng) - 1.0) * b.half_extent.x(),
                                     (2.0 * unit(rng) - 1.0) * b.half_extent.y());
                const Vector2d p = b.center_xy + Vector2d(c * local.x() - s * local.y(),
                                                          s * local.x() + c * local.y());
                EXPECT_LE(DistanceToRegion(region, p), kStripM + kTolM + 1e-9) << "trial " << trial;
            }
        }
    }
}

// A door jamb's region as office_floor seed 3 mapped it (the jamb at x = 4.0, its shadow
// slanting into the room): its least-area box turns with the slant and closes 0.15 m of the
// door west of the region; the covering boxes stay within a strip of the region's own edge.
TEST(CoveringBoxes, LeaveTheDoorThePolygonLeaves) {
    const ConvexRegion jamb = geometry::ConvexHull(std::vector<Vector2d>{
        {3.97, 5.86}, {4.02, 5.66}, {4.07, 5.66}, {4.16, 5.73}, {4.32, 6.07}, {4.33, 6.11},
        {4.29, 6.13}, {4.15, 6.16}, {4.02, 6.16}, {3.97, 6.06}});
    const geometry::OrientedBox box = LeastAreaBox(jamb, 0.0, 0.0, 2.8);
    double box_west = 1e9;
    for (const Vector2d& c : geometry::FootprintCorners(box)) box_west = std::min(box_west, c.x());
    const auto boxes = CoveringBoxes(jamb, box, 0.05, 0.01);
    double west = 1e9;
    for (const auto& b : boxes) {
        for (const Vector2d& c : geometry::FootprintCorners(b)) west = std::min(west, c.x());
    }
    EXPECT_LT(box_west, 3.85) << "the least-area box closes part of the door";
    EXPECT_GE(west, 3.97 - 0.05) << "the covering boxes leave it";
    EXPECT_GT(boxes.size(), 1u);
}

TEST(CoveringBoxes, ARectangleOrTooFewVerticesStaysOneBox) {
    const ConvexRegion rectangle{{0.0, 0.0}, {1.6, 0.0}, {1.6, 0.8}, {0.0, 0.8}};
    const geometry::OrientedBox box = LeastAreaBox(rectangle, 0.0, 0.0, 0.75);
    ASSERT_EQ(CoveringBoxes(rectangle, box, 0.05, 0.01).size(), 1u);
    EXPECT_EQ(CoveringBoxes(ConvexRegion{{0.0, 0.0}, {1.0, 0.0}}, box, 0.05, 0.01).size(), 1u);
    EXPECT_EQ(CoveringBoxes(rectangle, box, 0.0, 0.01).size(), 1u);
}

}  // namespace
}  // namespace ariadne::mission
