#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "geometry/Polygon2.hpp"
#include "mapping/EdgeIndex.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;

double SegmentDistance(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
    if (geometry::SegmentsIntersect(a, b, c, d)) return 0.0;
    return std::min({geometry::DistanceToSegment(a, c, d), geometry::DistanceToSegment(b, c, d),
                     geometry::DistanceToSegment(c, a, b), geometry::DistanceToSegment(d, a, b)});
}

/// Near() never misses an edge within the tolerance (it may return more).
TEST(EdgeIndex, NearReturnsEveryEdgeWithinTheTolerance) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> coord(-20.0, 20.0), step(-2.0, 2.0), unit(0.0, 1.0);
    for (double tolerance : {0.005, 0.1}) {
        std::vector<geometry::LabeledSegment> edges;
        for (int i = 0; i < 2000; ++i) {
            const Vector2d a(coord(rng), coord(rng));
            const double scale = unit(rng) < 0.05 ? 10.0 : 1.0;  // a few long walls
            edges.push_back(
                {a, a + scale * Vector2d(step(rng), step(rng)), geometry::EdgeLabel::kSeen});
        }
        const EdgeIndex index(edges, tolerance);
        std::vector<std::size_t> near;
        std::size_t found = 0;
        for (int q = 0; q < 300; ++q) {
            const Vector2d a(coord(rng), coord(rng));
            const Vector2d b = a + Vector2d(step(rng), step(rng));
            index.Near(a, b, near);
            EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
            for (std::size_t i = 0; i < edges.size(); ++i) {
                if (SegmentDistance(a, b, edges[i].a, edges[i].b) <= tolerance) {
                    EXPECT_TRUE(std::binary_search(near.begin(), near.end(), i)) << "edge " << i;
                    ++found;
                }
            }
            EXPECT_LT(near.size(), edges.size() / 4);  // and it does prune
        }
        EXPECT_GT(found, 50u);
    }
}

TEST(EdgeIndex, EmptyIndexAndQueriesOutsideItsExtent) {
    const EdgeIndex empty({}, 0.01);
    std::vector<std::size_t> near{7};
    empty.Near({0, 0}, {1, 1}, near);
    EXPECT_TRUE(near.empty());
    const EdgeIndex one({{{0, 0}, {1, 0}, geometry::EdgeLabel::kUnseen}}, 0.01, 0.25);
    EXPECT_DOUBLE_EQ(one.cell_m(), 0.25);
    one.Near({50, 50}, {60, 60}, near);
    EXPECT_TRUE(near.empty());
    one.Near({0.5, -0.005}, {0.7, -0.005}, near);
    EXPECT_EQ(near, std::vector<std::size_t>{0});
}

}  // namespace
}  // namespace ariadne::mapping
