#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "ReferenceUnion.hpp"
#include "mapping/HolePieces.hpp"
#include "mapping/LabeledUnion.hpp"

namespace ariadne::mapping {
namespace {

using geometry::EdgeLabel;
using geometry::LabeledPolygon;
using geometry::LabeledRing;
constexpr EdgeLabel S = EdgeLabel::kSeen;
constexpr EdgeLabel U = EdgeLabel::kUnseen;

/// A CCW ring of the axis-aligned rectangle, every edge labelled `label`.
LabeledRing Box(double x0, double y0, double x1, double y1, EdgeLabel label) {
    return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {label, label, label, label}};
}

/// The same rectangle as a hole (CW).
LabeledRing Hole(double x0, double y0, double x1, double y1, EdgeLabel label) {
    return Reversed(Box(x0, y0, x1, y1, label));
}

std::size_t HoleCount(const UnionResult& r) {
    std::size_t n = 0;
    for (const auto& p : r.polygons) n += p.holes.size();
    return n;
}

/// What the union of two polygons must be, in both orders, by hole pieces and by the reference.
struct Expected {
    double area_m2 = 0.0;
    std::size_t polygons = 0;
    std::size_t holes = 0;
    double unseen_m = 0.0;
};

void ExpectUnion(const LabeledPolygon& a, const LabeledPolygon& b, const Expected& e) {
    for (const bool pieces : {true, false}) {
        for (const bool swapped : {false, true}) {
            const std::string what = std::string(pieces ? "pieces" : "reference") +
                                     (swapped ? ", B first" : ", A first");
            const std::vector<LabeledPolygon> inputs =
                swapped ? std::vector<LabeledPolygon>{b, a} : std::vector<LabeledPolygon>{a, b};
            const UnionResult r = pieces ? LabeledUnion(inputs, UnionConfig{})
                                         : test::ReferenceUnion(inputs, UnionConfig{});
            EXPECT_NEAR(r.area_m2, e.area_m2, 1e-6) << what;
            EXPECT_EQ(r.polygons.size(), e.polygons) << what;
            EXPECT_EQ(HoleCount(r), e.holes) << what;
            EXPECT_NEAR(r.unseen_length_m, e.unseen_m, 1e-3) << what;
            EXPECT_EQ(r.holes_unplaced, 0u) << what;
        }
    }
}

// Kind 1: a hole of A, minus B's free space, is the overlap of the two holes.
TEST(HolePieces, OverlappingHolesLeaveTheirOverlap) {
    const LabeledPolygon a{Box(0, 0, 10, 10, S), {Hole(2, 2, 4, 4, S)}};
    const LabeledPolygon b{Box(0, 0, 10, 10, S), {Hole(3, 3, 5, 5, U)}};
    ExpectUnion(a, b, {99.0, 1, 1, 2.0});  // the hole [3,4]^2: two sides of B's hole unseen
}

// Kind 2: a hole of B across A's outer ring keeps only its part outside A.
TEST(HolePieces, AHoleAcrossTheOtherOuterRingKeepsItsOutsidePart) {
    const LabeledPolygon a{Box(0, 0, 10, 10, S), {}};
    const LabeledPolygon b{Box(5, 0, 15, 10, S), {Hole(8, 4, 12, 6, U)}};
    ExpectUnion(a, b, {146.0, 1, 1, 6.0});  // [10,12] x [4,6]; its side on x = 10 is A's, seen
}

// Kind 3: two outer rings enclose a courtyard that neither polygon has as a hole.
TEST(HolePieces, OuterRingsThatEncloseACourtyardMakeAHole) {
    LabeledPolygon u;  // a U open upwards
    u.outer.vertices = {{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {3, 3}, {3, 10}, {0, 10}};
    u.outer.labels.assign(8, S);
    const LabeledPolygon lid{Box(0, 8, 10, 12, U), {}};
    // Hole [3,7] x [3,8]; unseen: the lid's top (10), its sides above y = 10 (2 x 2) and its
    // bottom between the U's arms (4).
    ExpectUnion(u, lid, {100.0, 1, 1, 18.0});
}

// A polygon inside the other's hole is an island, its own hole inside it.
TEST(HolePieces, APolygonInsideAHoleIsAnIslandWithItsHole) {
    const LabeledPolygon a{Box(0, 0, 10, 10, S), {Hole(2, 2, 8, 8, U)}};
    const LabeledPolygon b{Box(4, 4, 6, 6, S), {Hole(4.5, 4.5, 5.5, 5.5, S)}};
    ExpectUnion(a, b, {67.0, 2, 2, 24.0});
}

// A hole under the other polygon's free space vanishes.
TEST(HolePieces, AHoleUnderFreeSpaceIsFilled) {
    const LabeledPolygon a{Box(0, 0, 10, 10, S), {Hole(2, 2, 4, 4, U)}};
    const LabeledPolygon b{Box(1, 1, 5, 5, S), {}};
    ExpectUnion(a, b, {100.0, 1, 0, 0.0});
}

// The plan: which hole goes where, with the first polygon owning a shared hole's overlap.
TEST(HolePieces, PlanGivesEachHoleItsFate) {
    std::vector<LabeledPolygon> inputs{
        {Box(0, 0, 10, 10, S), {Hole(2, 2, 4, 4, S), Hole(6, 6, 7, 7, S)}},
        {Box(0, 0, 20, 10, S), {Hole(3, 3, 5, 5, S), Hole(12, 2, 14, 4, S), Hole(9, 8, 11, 9, S)}}};
    const HolePiecePlan plan = PlanHolePieces(inputs, 0.02);
    ASSERT_EQ(plan.pieces.size(), 5u);
    // A's first hole meets B's hole: hole minus B's free space, B's outer holds the box.
    EXPECT_EQ(plan.pieces[0].fate, PieceFate::kClipped);
    EXPECT_EQ(plan.pieces[0].box_stand_ins, 1u);
    ASSERT_EQ(plan.pieces[0].holes.size(), 1u);
    EXPECT_EQ(plan.pieces[0].holes[0].hole, 0u);
    // A's second hole lies in B's free space.
    EXPECT_EQ(plan.pieces[1].fate, PieceFate::kEmpty);
    // B's first hole lies inside A's outer ring: A's pieces hold its overlap, the rest is free.
    EXPECT_EQ(plan.pieces[2].fate, PieceFate::kEmpty);
    // B's second hole is away from A: whole.
    EXPECT_EQ(plan.pieces[3].fate, PieceFate::kWhole);
    // B's third hole crosses A's outer ring: minus A's outer region.
    EXPECT_EQ(plan.pieces[4].fate, PieceFate::kClipped);
    EXPECT_EQ(plan.pieces[4].outers, std::vector<std::size_t>{0});
    EXPECT_TRUE(plan.indexed[0] && plan.indexed[2] && plan.indexed[4]);
    EXPECT_FALSE(plan.indexed[1] || plan.indexed[3]);
}

// Three maps of the same pillars, each seeing every pillar as a triangle of its own (shifted,
// turned, resized, with random labels): holes of different maps overlap in every way, as in merged
// scans. Hole pieces must give the reference union.
TEST(HolePieces, TrianglePillarsOfThreeMapsGiveTheReferenceUnion) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const UnionConfig config;
    std::size_t clipped = 0;
    for (int round = 0; round < 20; ++round) {
        std::vector<Eigen::Vector2d> pillars;
        for (int k = 0; k < 15; ++k) pillars.emplace_back(5.5 + 14 * u(rng), 1 + 18 * u(rng));
        std::vector<LabeledPolygon> inputs;
        for (int m = 0; m < 3; ++m) {
            const double x0 = m == 0 ? 0.0 : 4 * u(rng);
            LabeledPolygon p{Box(x0, 0, x0 + 20, 20, u(rng) < 0.5 ? S : U), {}};
            std::vector<std::pair<Eigen::Vector2d, double>> circles;  // keeps one map's holes apart
            for (const Eigen::Vector2d& pillar : pillars) {
                const Eigen::Vector2d c =
                    pillar + 0.3 * Eigen::Vector2d(u(rng) - 0.5, u(rng) - 0.5);
                const double r = 0.1 + 0.35 * u(rng), t = 6.3 * u(rng);
                if (std::any_of(circles.begin(), circles.end(), [&](const auto& o) {
                        return (o.first - c).norm() < o.second + r + 0.05;
                    })) {
                    continue;
                }
                circles.emplace_back(c, r);
                LabeledRing tri;
                for (int i = 0; i < 3; ++i) {  // clockwise
                    tri.vertices.emplace_back(c.x() + r * std::cos(t - 2.1 * i),
                                              c.y() + r * std::sin(t - 2.1 * i));
                    tri.labels.push_back(u(rng) < 0.5 ? S : U);
                }
                p.holes.push_back(std::move(tri));
            }
            inputs.push_back(std::move(p));
        }
        const UnionResult a = LabeledUnion(inputs, config);
        const UnionResult b = test::ReferenceUnion(inputs, config);
        clipped += a.pieces_clipped;
        EXPECT_NEAR(a.area_m2, b.area_m2, 1e-6 * b.area_m2) << "round " << round;
        EXPECT_NEAR(a.seen_length_m, b.seen_length_m, 0.01) << "round " << round;
        EXPECT_NEAR(a.unseen_length_m, b.unseen_length_m, 0.01) << "round " << round;
        EXPECT_EQ(HoleCount(a), HoleCount(b)) << "round " << round;
        EXPECT_EQ(a.holes_unplaced, 0u);
        EXPECT_LE(test::MislabelledLength(a, inputs, config), 0.0) << "round " << round;
    }
    EXPECT_GT(clipped, 100u);
}

}  // namespace
}  // namespace ariadne::mapping
