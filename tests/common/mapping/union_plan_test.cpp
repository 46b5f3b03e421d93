#include <gtest/gtest.h>

#include <random>

#include "mapping/LabeledUnion.hpp"
#include "mapping/UnionPlan.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
using geometry::Ring2;

Ring2 Square(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

Eigen::AlignedBox2d Box(const Ring2& ring) {
    Eigen::AlignedBox2d box;
    for (const Vector2d& v : ring) box.extend(v);
    return box;
}

bool Near(const Ring2& p, const Ring2& q, double margin) {
    const bool pq = RegionsNear(p, Box(p), q, Box(q), margin);
    EXPECT_EQ(pq, RegionsNear(q, Box(q), p, Box(p), margin)) << "not symmetric";
    return pq;
}

TEST(UnionPlan, RegionsNearFollowsTheGapBetweenBoundaries) {
    const Ring2 a = Square(0, 0, 1, 1);
    // Grown by 0.2 each, the regions reach 0.4 towards each other.
    EXPECT_FALSE(Near(a, Square(1.45, 0, 2, 1), 0.2));
    EXPECT_TRUE(Near(a, Square(1.35, 0, 2, 1), 0.2));
    EXPECT_TRUE(Near(a, Square(1.0, 0.5, 2, 1.5), 0.2));  // touching along an edge
    // Corner to corner along the diagonal: gap sqrt(2) * 0.25 = 0.354.
    EXPECT_FALSE(Near(a, Square(1.25, 1.25, 2, 2), 0.15));
    EXPECT_TRUE(Near(a, Square(1.25, 1.25, 2, 2), 0.18));
}

TEST(UnionPlan, RegionsWhoseBoxesOverlapCanStillBeFarApart) {
    // Two thin triangles along the diagonal of one box, on opposite sides of it.
    const Ring2 lower{{0, 0}, {10, 0}, {10, 1}};
    const Ring2 upper{{0, 1}, {0, 10}, {9, 10}};
    ASSERT_TRUE(Box(lower).intersects(Box(upper)));
    EXPECT_FALSE(Near(lower, upper, 0.1));
    EXPECT_TRUE(Near(lower, upper, 4.0));
}

TEST(UnionPlan, CrossingRingsAreNearEvenWithNoVertexNearTheOther) {
    const Ring2 bar = Square(-5, -0.1, 5, 0.1);
    const Ring2 post = Square(-0.1, -5, 0.1, 5);
    EXPECT_TRUE(Near(bar, post, 0.001));
    EXPECT_TRUE(Near(bar, post, 0.0));
}

TEST(UnionPlan, ARingInsideAnotherIsNearWhateverTheGap) {
    const Ring2 outer = Square(0, 0, 10, 10);
    const Ring2 inner = Square(4.5, 4.5, 5.5, 5.5);
    EXPECT_TRUE(Near(outer, inner, 0.001));
    EXPECT_FALSE(Near(Square(20, 20, 30, 30), inner, 0.001));
}

TEST(UnionPlan, SegmentNearRegionSeesInsideCrossingAndGap) {
    const Ring2 ring = Square(0, 0, 1, 1);
    const auto near = [&](Vector2d a, Vector2d b, double margin) {
        return SegmentNearRegion(a, b, ring, Box(ring), margin);
    };
    EXPECT_TRUE(near({0.4, 0.4}, {0.6, 0.6}, 0.0));  // wholly inside
    EXPECT_TRUE(near({-3, 0.5}, {3, 0.5}, 0.0));     // crosses, both ends far
    EXPECT_TRUE(near({1.15, -3}, {1.15, 3}, 0.2));   // 0.15 off the right side
    EXPECT_FALSE(near({1.25, -3}, {1.25, 3}, 0.2));  // 0.25 off it
    EXPECT_FALSE(near({1.1, 1.1}, {3, -0.9}, 0.1));  // off the corner by 0.141
    EXPECT_TRUE(near({1.1, 1.1}, {3, -0.9}, 0.15));
}

geometry::LabeledPolygon WithHoles(const Ring2& outer, const std::vector<Ring2>& holes) {
    geometry::LabeledPolygon p;
    p.outer.vertices = outer;
    for (const Ring2& h : holes) {
        geometry::LabeledRing ring;
        ring.vertices.assign(h.rbegin(), h.rend());  // holes clockwise
        p.holes.push_back(ring);
    }
    return p;
}

TEST(UnionPlan, HoleNearAnOuterRingOnlyByItsBoxStaysLocal) {
    // A triangular hole whose box reaches the slanted outer edge of the other polygon, while the
    // triangle itself keeps 1.4 m away from it.
    const Ring2 tri{{4, 4}, {6, 4}, {4, 6}};
    const auto a = WithHoles(Square(0, 0, 10, 10), {tri});
    geometry::LabeledPolygon b;
    b.outer.vertices = {{6.5, 5.5}, {12, 0}, {12, 12}};
    const UnionPlan plan = PlanUnion({a, b}, 0.1);
    ASSERT_EQ(plan.holes.size(), 1u);
    EXPECT_TRUE(plan.global_holes.empty());
    ASSERT_EQ(plan.local.size(), 1u);
    EXPECT_FALSE(plan.local[0].covered);
    // Moved onto the edge, it must go global.
    const auto c = WithHoles(Square(0, 0, 10, 10), {{{5, 5}, {7, 5}, {5, 7}}});
    const UnionPlan touching = PlanUnion({c, b}, 0.1);
    EXPECT_EQ(touching.global_holes.size(), 1u);
    EXPECT_TRUE(touching.local.empty());
}

TEST(UnionPlan, ClustersJoinHolesOfDifferentPolygonsOnlyWhenTheirRegionsMeet) {
    const Ring2 big = Square(0, 0, 20, 20);
    const auto a = WithHoles(big, {Square(2, 2, 3, 3), Square(10, 10, 11, 11)});
    const auto b = WithHoles(big, {Square(3.05, 2, 4, 3), Square(10, 12, 11, 13)});
    const UnionPlan plan = PlanUnion({a, b}, 0.1);
    EXPECT_TRUE(plan.global_holes.empty());
    // {a0, b0} meet (0.05 apart); a1 and b1 are 1 m apart: three clusters.
    ASSERT_EQ(plan.local.size(), 3u);
    std::size_t shared = 0;
    for (const HoleCluster& c : plan.local) {
        if (c.owners.size() == 2) {
            ++shared;
            EXPECT_EQ(c.holes.size(), 2u);
        }
    }
    EXPECT_EQ(shared, 1u);
}

TEST(UnionPlan, LocalAndGlobalUnionAgreeOnRandomHoles) {
    // Three maps of the same pillars, each seeing every pillar as a triangle of its own (shifted,
    // turned, resized): holes of different maps overlap in every way, as in merged scans.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int round = 0; round < 20; ++round) {
        std::vector<Vector2d> pillars;
        for (int k = 0; k < 15; ++k) pillars.emplace_back(5.5 + 14 * u(rng), 1 + 18 * u(rng));
        std::vector<geometry::LabeledPolygon> inputs;
        std::size_t shared_clusters = 0;
        for (int m = 0; m < 3; ++m) {
            std::vector<Ring2> holes;
            for (const Vector2d& pillar : pillars) {
                const Vector2d c = pillar + 0.3 * Vector2d(u(rng) - 0.5, u(rng) - 0.5);
                const double r = 0.1 + 0.35 * u(rng), t = 6.3 * u(rng);
                Ring2 tri;
                for (int i = 0; i < 3; ++i)
                    tri.emplace_back(c.x() + r * std::cos(t + 2.1 * i),
                                     c.y() + r * std::sin(t + 2.1 * i));
                if (geometry::SignedArea(tri) < 0) std::swap(tri[1], tri[2]);
                bool clear = true;
                for (const Ring2& h : holes) clear = clear && !Near(h, tri, 0.05);
                if (clear) holes.push_back(tri);
            }
            const double x0 = m == 0 ? 0.0 : 4 * u(rng);
            inputs.push_back(WithHoles(Square(x0, 0, x0 + 20, 20), holes));
        }
        for (const HoleCluster& c : PlanUnion(inputs, 0.05).local)
            shared_clusters += c.owners.size() > 1 ? 1 : 0;
        EXPECT_GT(shared_clusters, 3u);
        UnionConfig local, global;
        local.hole_pieces = global.hole_pieces = false;  // the sweep path
        global.local_holes = false;
        const UnionResult a = LabeledUnion(inputs, local);
        const UnionResult b = LabeledUnion(inputs, global);
        // Hole pieces (the default) give the same union.
        const UnionResult c = LabeledUnion(inputs, UnionConfig{});
        EXPECT_NEAR(c.area_m2, b.area_m2, 1e-6 * b.area_m2) << "round " << round;
        EXPECT_NEAR(c.seen_length_m, b.seen_length_m, 0.01) << "round " << round;
        EXPECT_NEAR(c.unseen_length_m, b.unseen_length_m, 0.01) << "round " << round;
        EXPECT_EQ(c.holes_unplaced, 0u);
        EXPECT_NEAR(a.area_m2, b.area_m2, 1e-6 * b.area_m2) << "round " << round;
        EXPECT_NEAR(a.seen_length_m, b.seen_length_m, 0.01) << "round " << round;
        EXPECT_EQ(a.holes_unplaced, 0u);
        EXPECT_GT(a.local_clusters, 5u);
    }
}

}  // namespace
}  // namespace ariadne::mapping
