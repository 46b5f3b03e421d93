#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/Angles.hpp"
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

/// Near() never misses an edge within the tolerance (it may return more); NearUnsorted() gives the
/// same edges.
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
        std::vector<std::size_t> near, unsorted;
        std::size_t found = 0;
        for (int q = 0; q < 300; ++q) {
            const Vector2d a(coord(rng), coord(rng));
            const Vector2d b = a + Vector2d(step(rng), step(rng));
            index.Near(a, b, near);
            EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
            index.NearUnsorted(a, b, unsorted);  // the same edges, maybe repeated, in any order
            std::sort(unsorted.begin(), unsorted.end());
            unsorted.erase(std::unique(unsorted.begin(), unsorted.end()), unsorted.end());
            EXPECT_EQ(unsorted, near);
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

/// NearAlong() never misses an edge within the tolerance whose direction lies within the angle of
/// the query's, either way along and round the wrap at 180°; it leaves out most of the others.
TEST(EdgeIndex, NearAlongReturnsEveryNearlyParallelEdgeWithinTheTolerance) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> coord(-5.0, 5.0), unit(0.0, 1.0);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    const auto segment = [&](const Vector2d& a, double yaw, double length) {
        return geometry::LabeledSegment{a, a + length * Vector2d(std::cos(yaw), std::sin(yaw)),
                                        geometry::EdgeLabel::kSeen};
    };
    for (double max_angle : {geometry::DegToRad(2.0), geometry::DegToRad(10.0)}) {
        // Edges near the query lines, half at angles just inside and just outside the bound.
        std::vector<geometry::LabeledSegment> edges;
        std::vector<std::pair<Vector2d, double>> queries;  // start, yaw
        for (int q = 0; q < 200; ++q) {
            const Vector2d a(coord(rng), coord(rng));
            const double yaw = q < 20 ? std::numbers::pi * (q % 4) / 2.0 : angle(rng);  // axes too
            queries.emplace_back(a, yaw);
            for (int i = 0; i < 10; ++i) {
                const double off = max_angle * (2.0 * unit(rng) - 1.0) * 1.2;
                const double flip = unit(rng) < 0.5 ? 0.0 : std::numbers::pi;  // either way along
                edges.push_back(
                    segment(a + 0.1 * unit(rng) * Vector2d(std::cos(yaw), std::sin(yaw)),
                            yaw + off + flip, 0.05 + 0.3 * unit(rng)));
                edges.push_back(segment(a + 0.3 * Vector2d(unit(rng), unit(rng)), angle(rng),
                                        0.05 + 0.3 * unit(rng)));  // and clutter at any angle
            }
        }
        const EdgeIndex index(edges, 0.005);
        std::vector<std::size_t> along, near;
        std::size_t kept = 0, parallel = 0, listed = 0;
        for (const auto& [a, yaw] : queries) {
            const geometry::LabeledSegment query = segment(a, yaw, 0.3);
            along.resize(index.NearAlong(query.a, query.b, max_angle, along));
            std::sort(along.begin(), along.end());
            index.NearUnsorted(query.a, query.b, near);
            listed += near.size();
            const Vector2d u = (query.b - query.a).normalized();
            for (std::size_t i = 0; i < edges.size(); ++i) {
                const Vector2d d = (edges[i].b - edges[i].a).normalized();
                const double sin_apart = std::abs(u.x() * d.y() - u.y() * d.x());
                if (SegmentDistance(query.a, query.b, edges[i].a, edges[i].b) > 0.005 ||
                    sin_apart > std::sin(max_angle))
                    continue;
                ++parallel;
                EXPECT_TRUE(std::binary_search(along.begin(), along.end(), i)) << "edge " << i;
            }
            kept += along.size();
        }
        EXPECT_GT(parallel, 500u);
        EXPECT_LT(kept, listed * 3 / 4);  // and it leaves out edges at other angles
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

/// The parity of RayCrossings per ring is PointInRing, for points all over (and beyond) the grid,
/// whichever side the ray runs to.
TEST(EdgeIndex, RayCrossingParityTellsWhetherARingHoldsThePoint) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<geometry::Ring2> rings;
    std::vector<geometry::LabeledSegment> edges;
    std::vector<std::size_t> owner;
    for (int r = 0; r < 12; ++r) {  // star-shaped rings of 5-60 vertices
        const Vector2d c(40 * unit(rng), 25 * unit(rng));
        const int n = 5 + static_cast<int>(55 * unit(rng));
        geometry::Ring2 ring;
        for (int i = 0; i < n; ++i) {
            const double t = 2 * M_PI * i / n, radius = 1 + 9 * unit(rng);
            ring.push_back(c + radius * Vector2d(std::cos(t), std::sin(t)));
        }
        for (int i = 0; i < n; ++i) {
            edges.push_back({ring[i], ring[(i + 1) % n], geometry::EdgeLabel::kSeen});
            owner.push_back(rings.size());
        }
        rings.push_back(ring);
    }
    const EdgeIndex index(edges, 0.0);
    std::vector<std::size_t> crossings;
    int inside = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vector2d p(-15 + 70 * unit(rng), -15 + 55 * unit(rng));
        index.RayCrossings(p, crossings);
        std::vector<int> parity(rings.size(), 0);
        for (std::size_t e : crossings) parity[owner[e]] ^= 1;
        for (std::size_t r = 0; r < rings.size(); ++r) {
            EXPECT_EQ(parity[r] == 1, geometry::PointInRing(rings[r], p)) << k << " " << r;
            inside += parity[r];
        }
    }
    EXPECT_GT(inside, 500);
}

}  // namespace
}  // namespace ariadne::mapping
