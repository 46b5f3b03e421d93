#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "mapping/RingIntersection.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;

/// Winding number of the closed path around p (p on no edge).
int Winding(const cl::Path& path, double px, double py) {
    int w = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto ax = static_cast<double>(path[i].X), ay = static_cast<double>(path[i].Y);
        const auto bx = static_cast<double>(path[(i + 1) % path.size()].X);
        const auto by = static_cast<double>(path[(i + 1) % path.size()].Y);
        const double side = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
        if (ay <= py && by > py && side > 0) ++w;
        if (ay > py && by <= py && side < 0) --w;
    }
    return w;
}

bool InsideAny(const cl::Paths& paths, double px, double py) {
    int w = 0;
    for (const cl::Path& p : paths) w += Winding(p, px, py);
    return w != 0;
}

double DistanceToPaths(const cl::Paths& paths, double px, double py) {
    double best = std::numeric_limits<double>::infinity();
    for (const cl::Path& path : paths) {
        for (std::size_t i = 0; i < path.size(); ++i) {
            const auto ax = static_cast<double>(path[i].X), ay = static_cast<double>(path[i].Y);
            const auto bx = static_cast<double>(path[(i + 1) % path.size()].X);
            const auto by = static_cast<double>(path[(i + 1) % path.size()].Y);
            const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
            const double t =
                l2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0.0;
            best = std::min(best, std::hypot(ax + t * dx - px, ay + t * dy - py));
        }
    }
    return best;
}

double Perimeter(const cl::Paths& paths) {
    double sum = 0.0;
    for (const cl::Path& p : paths) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            const cl::IntPoint &a = p[i], &b = p[(i + 1) % p.size()];
            sum += std::hypot(static_cast<double>(b.X - a.X), static_cast<double>(b.Y - a.Y));
        }
    }
    return sum;
}

double Area(const cl::Paths& paths) {
    double sum = 0.0;
    for (const cl::Path& p : paths) sum += cl::Area(p);
    return sum;
}

/// Clipper's a op b, non-zero rule.
cl::Paths ClipperResult(cl::ClipType op, const cl::Path& a, const cl::Path& b) {
    cl::Clipper clipper;
    clipper.AddPath(a, cl::ptSubject, true);
    clipper.AddPath(b, cl::ptClip, true);
    cl::Paths out;
    clipper.Execute(op, out, cl::pftNonZero, cl::pftNonZero);
    return out;
}

cl::Paths ClipperIntersection(const cl::Path& a, const cl::Path& b) {
    return ClipperResult(cl::ctIntersection, a, b);
}

/// A random star-shaped ring (simple) of n vertices around c with radii in [r0, r1], on the grid.
cl::Path Star(std::mt19937& rng, double cx, double cy, int n, double r0, double r1, bool cw) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(2 * std::numbers::pi * u(rng));
    std::sort(angles.begin(), angles.end());
    cl::Path path;
    for (double t : angles) {
        const double r = r0 + (r1 - r0) * u(rng);
        path.emplace_back(std::llround(cx + r * std::cos(t)), std::llround(cy + r * std::sin(t)));
    }
    if (cw) std::reverse(path.begin(), path.end());
    return path;
}

cl::Path Rect(cl::cInt x0, cl::cInt y0, cl::cInt x1, cl::cInt y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Checks a direct result against Clipper's (`want`): the same number of rings, counter-clockwise,
/// the area within the perimeter times one grid unit, every vertex within 2 units of Clipper's
/// boundary; and against the truth at 40 random points away from every boundary by more than
/// the rounding.
template <typename Truth>
void ExpectLikeClipper(const cl::Paths& got, const cl::Paths& want, const cl::Path& a,
                       const cl::Path& b, Truth&& truth, std::mt19937& rng, int round) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ASSERT_EQ(got.size(), want.size()) << "round " << round;
    for (const cl::Path& ring : got) EXPECT_GT(cl::Area(ring), 0.0) << "round " << round;
    EXPECT_NEAR(Area(got), Area(want), Perimeter(want) * 1.0 + 1.0) << "round " << round;
    for (const cl::Path& ring : got) {
        for (const cl::IntPoint& p : ring) {
            EXPECT_LE(DistanceToPaths(want, static_cast<double>(p.X), static_cast<double>(p.Y)),
                      2.0)
                << "round " << round;
        }
    }
    for (int k = 0; k < 40; ++k) {
        const double px = -12000 + 24000 * u(rng), py = -12000 + 24000 * u(rng);
        if (DistanceToPaths(got, px, py) < 3.0 || DistanceToPaths({a, b}, px, py) < 3.0) continue;
        ASSERT_EQ(InsideAny(got, px, py), truth(px, py))
            << "round " << round << " at " << px << ", " << py;
    }
}

/// Random pairs of star-shaped rings (3-60 vertices, either orientation, overlapping in every
/// way), the pillar views the union meets. Where the rings are in general position the direct
/// intersection is checked against the truth at sample points (inside exactly where inside both
/// rings, away from the boundaries by more than the rounding) and against Clipper's intersection:
/// the same number of rings, the area within the perimeter times one grid unit, and every vertex
/// within two units of Clipper's boundary.
TEST(RingIntersection, MatchesTheTruthAndClipperOnRandomStarRings) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int direct = 0, with_crossings = 0, several = 0;
    for (int round = 0; round < 2000; ++round) {
        const int na = 3 + static_cast<int>(57 * u(rng)), nb = 3 + static_cast<int>(57 * u(rng));
        const cl::Path a =
            Star(rng, 0, 0, na, 500 + 3000 * u(rng), 4000 + 3000 * u(rng), u(rng) < 0.5);
        const cl::Path b = Star(rng, 8000 * (u(rng) - 0.5), 8000 * (u(rng) - 0.5), nb,
                                500 + 3000 * u(rng), 4000 + 3000 * u(rng), u(rng) < 0.5);
        const std::optional<cl::Paths> got = IntersectRings(a, b);
        if (!got) continue;
        ++direct;
        const cl::Paths want = ClipperIntersection(a, b);
        with_crossings += got->size() != 1 || (got->front() != a && got->front() != b);
        several += got->size() > 1;
        ExpectLikeClipper(
            *got, want, a, b,
            [&](double x, double y) { return Winding(a, x, y) != 0 && Winding(b, x, y) != 0; }, rng,
            round);
    }
    // The cases must really be exercised: most random pairs are in general position, most of
    // those cross, and some intersections fall apart into several rings.
    EXPECT_GT(direct, 1800);
    EXPECT_GT(with_crossings, 1000);
    EXPECT_GT(several, 50);
}

/// The same for differences: a minus b, with b prepared as a complement. Where b lies wholly
/// inside a the difference has a hole and is left to Clipper.
TEST(RingIntersection, DifferencesMatchTheTruthAndClipperOnRandomStarRings) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int direct = 0, with_crossings = 0, several = 0, holes_refused = 0;
    for (int round = 0; round < 2000; ++round) {
        const int na = 3 + static_cast<int>(57 * u(rng)), nb = 3 + static_cast<int>(57 * u(rng));
        const double ra = 500 + 6000 * u(rng), rb = 300 + 6000 * u(rng);
        const cl::Path a = Star(rng, 0, 0, na, ra, ra + 3000 * u(rng), u(rng) < 0.5);
        const cl::Path b = Star(rng, 8000 * (u(rng) - 0.5), 8000 * (u(rng) - 0.5), nb, rb,
                                rb + 3000 * u(rng), u(rng) < 0.5);
        const std::optional<cl::Paths> got = IntersectRings(
            IntersectionRing(a), IntersectionRing(b, IntersectionRing::Region::kComplement));
        const cl::Paths want = ClipperResult(cl::ctDifference, a, b);
        if (!got) {
            holes_refused += want.size() == 2 && (cl::Area(want[0]) < 0) != (cl::Area(want[1]) < 0);
            continue;
        }
        ++direct;
        with_crossings += got->size() != 1 || got->front() != a;
        several += got->size() > 1;
        ExpectLikeClipper(
            *got, want, a, b,
            [&](double x, double y) { return Winding(a, x, y) != 0 && Winding(b, x, y) == 0; }, rng,
            round);
    }
    EXPECT_GT(direct, 1500);
    EXPECT_GT(with_crossings, 800);
    EXPECT_GT(several, 50);
    EXPECT_GT(holes_refused, 10);
}

TEST(RingIntersection, DifferenceCases) {
    const IntersectionRing big(Rect(0, 0, 100, 100));
    const auto minus = [&](const cl::Path& b) {
        return IntersectRings(big, IntersectionRing(b, IntersectionRing::Region::kComplement));
    };
    EXPECT_FALSE(minus(Rect(10, 10, 20, 30)).has_value());  // a hole: left to Clipper
    ASSERT_TRUE(minus(Rect(-10, -10, 200, 200)).has_value());
    EXPECT_TRUE(minus(Rect(-10, -10, 200, 200))->empty());  // all of it taken away
    ASSERT_TRUE(minus(Rect(300, 300, 400, 400)).has_value());
    EXPECT_DOUBLE_EQ(Area(*minus(Rect(300, 300, 400, 400))), 10000.0);  // boxes apart
    const cl::Path l_shape = {{-50, -50}, {-10, -50}, {-10, -20},
                              {-20, -20}, {-20, 200}, {-50, 200}};
    EXPECT_DOUBLE_EQ(Area(*minus(l_shape)), 10000.0);  // boxes meet, rings not
    // A band across the square cuts it in two: 100 x 40 left below and above.
    const std::optional<cl::Paths> two = minus(Rect(-5, 40, 105, 60));
    ASSERT_TRUE(two.has_value());
    EXPECT_EQ(two->size(), 2u);
    EXPECT_DOUBLE_EQ(Area(*two), 8000.0);
    // The complement's own orientation does not matter.
    cl::Path band = Rect(-5, 40, 105, 60);
    std::reverse(band.begin(), band.end());
    EXPECT_DOUBLE_EQ(Area(*minus(band)), 8000.0);
    // The minuend may not be a complement.
    EXPECT_FALSE(IntersectRings(
                     IntersectionRing(Rect(0, 0, 1, 1), IntersectionRing::Region::kComplement), big)
                     .has_value());
}

/// Near the limit of 2^30 units the arithmetic stays exact: a pair moved there by whole units
/// gives the moved result exactly (the crossings round the same way), and rings spanning almost
/// 2^31 units give Clipper's intersection.
TEST(RingIntersection, TheArithmeticIsExactUpToTheCoordinateLimit) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const cl::cInt limit = cl::cInt{1} << 30;
    const auto moved = [](cl::Path path, cl::cInt dx, cl::cInt dy) {
        for (cl::IntPoint& p : path) p = cl::IntPoint(p.X + dx, p.Y + dy);
        return path;
    };
    int compared = 0;
    for (int round = 0; round < 200; ++round) {
        const cl::Path a = Star(rng, 0, 0, 20, 2000, 7000, false);
        const cl::Path b =
            Star(rng, 3000 * (u(rng) - 0.5), 3000 * (u(rng) - 0.5), 20, 2000, 7000, true);
        const cl::cInt dx = (round % 2 ? 1 : -1) * (limit - 20000);
        const cl::cInt dy = (round % 3 ? -1 : 1) * (limit - 20000);
        const std::optional<cl::Paths> here = IntersectRings(a, b);
        const std::optional<cl::Paths> there = IntersectRings(moved(a, dx, dy), moved(b, dx, dy));
        ASSERT_EQ(here.has_value(), there.has_value());
        if (!here) continue;
        ASSERT_EQ(here->size(), there->size());
        for (std::size_t r = 0; r < here->size(); ++r)
            EXPECT_EQ(moved((*here)[r], dx, dy), (*there)[r]) << "round " << round;
        ++compared;
    }
    EXPECT_GT(compared, 150);
    int wide = 0;
    for (int round = 0; round < 200; ++round) {
        const double r0 = 0.5 * static_cast<double>(limit);
        const cl::Path a = Star(rng, 0, 0, 12, r0, 0.99 * static_cast<double>(limit), false);
        const cl::Path b = Star(rng, 0, 0, 12, r0, 0.99 * static_cast<double>(limit), false);
        const std::optional<cl::Paths> got = IntersectRings(a, b);
        if (!got) continue;
        const cl::Paths want = ClipperIntersection(a, b);
        ASSERT_EQ(got->size(), want.size()) << "round " << round;
        EXPECT_NEAR(Area(*got), Area(want), Perimeter(want) * 1.0 + 1.0) << "round " << round;
        ++wide;
    }
    EXPECT_GT(wide, 150);
}

TEST(RingIntersection, ContainedDisjointAndSeveralRings) {
    const cl::Path big = Rect(0, 0, 100, 100), small = Rect(10, 10, 20, 30);
    ASSERT_TRUE(IntersectRings(big, small).has_value());
    EXPECT_EQ(IntersectRings(big, small)->size(), 1u);
    EXPECT_DOUBLE_EQ(Area(*IntersectRings(big, small)), 200.0);
    EXPECT_DOUBLE_EQ(Area(*IntersectRings(small, big)), 200.0);
    EXPECT_TRUE(IntersectRings(small, Rect(50, 50, 60, 60))->empty());  // boxes apart
    const cl::Path l_shape = {{0, 0}, {100, 0}, {100, 10}, {10, 10}, {10, 100}, {0, 100}};
    EXPECT_TRUE(IntersectRings(l_shape, Rect(50, 50, 60, 60))->empty());  // boxes meet, rings not
    // A band across a U: two rings, 10 x 20 each.
    const cl::Path u_shape = {{0, 0},   {50, 0},  {50, 100}, {40, 100},
                              {40, 10}, {10, 10}, {10, 100}, {0, 100}};
    const std::optional<cl::Paths> two = IntersectRings(Rect(-5, 40, 55, 60), u_shape);
    ASSERT_TRUE(two.has_value());
    EXPECT_EQ(two->size(), 2u);
    EXPECT_DOUBLE_EQ(Area(*two), 400.0);
    // Clockwise input gives the same, counter-clockwise output.
    cl::Path reversed = u_shape;
    std::reverse(reversed.begin(), reversed.end());
    const std::optional<cl::Paths> again = IntersectRings(Rect(-5, 40, 55, 60), reversed);
    ASSERT_TRUE(again.has_value());
    EXPECT_DOUBLE_EQ(Area(*again), 400.0);
}

/// One edge of the triangle leaves the notched square and comes back: the walk along that ring
/// goes once round it from the second crossing to the first, both on that edge.
TEST(RingIntersection, AnEdgeThatLeavesAndComesBackTakesTheWholeRingBetween) {
    const cl::Path notched = {{0, 0},   {100, 0},  {100, 100}, {60, 100},
                              {50, 60}, {40, 100}, {0, 100}};
    const cl::Path triangle = {{50, 10}, {90, 80}, {10, 80}};
    for (const bool swap : {false, true}) {
        const std::optional<cl::Paths> got =
            swap ? IntersectRings(triangle, notched) : IntersectRings(notched, triangle);
        ASSERT_TRUE(got.has_value());
        ASSERT_EQ(got->size(), 1u);
        EXPECT_EQ(got->front().size(), 6u);  // three corners, two crossings, the notch's tip
        EXPECT_DOUBLE_EQ(Area(*got), 2800.0 - 100.0);  // the triangle less the notch below y = 80
    }
}

/// Whatever is not in general position is left to Clipper.
TEST(RingIntersection, RingsNotInGeneralPositionAreLeftToClipper) {
    const cl::Path a = Rect(0, 0, 100, 100);
    EXPECT_FALSE(IntersectRings(a, a).has_value());                         // the same ring
    EXPECT_FALSE(IntersectRings(a, Rect(100, 0, 200, 100)).has_value());    // a shared edge
    EXPECT_FALSE(IntersectRings(a, Rect(50, 0, 150, 50)).has_value());      // overlapping edges
    EXPECT_FALSE(IntersectRings(a, Rect(100, 100, 200, 200)).has_value());  // a shared vertex
    EXPECT_FALSE(
        IntersectRings(a, cl::Path{{50, 100}, {80, 150}, {20, 150}}).has_value());  // on an edge
    EXPECT_FALSE(IntersectRings(a, Rect(50, 50, 100, 150)).has_value());  // an edge along an edge
    // Crossings closer than two grid units to a vertex, or to each other.
    EXPECT_FALSE(IntersectRings(a, cl::Path{{99, 50}, {200, 49}, {200, 51}}).has_value());
    EXPECT_FALSE(
        IntersectRings(a, cl::Path{{50, 99}, {51, 200}, {50, 101}, {49, 200}}).has_value());
    // A ring crossing itself (a bow tie) or with a spike.
    const cl::Path bow_tie = {{20, 20}, {80, 80}, {80, 20}, {20, 80}};
    EXPECT_FALSE(IntersectRings(bow_tie, Rect(10, 10, 90, 90)).has_value());
    const cl::Path spike = {{20, 20}, {80, 20}, {80, 80}, {80, 60}, {20, 80}};
    EXPECT_FALSE(IntersectRings(spike, Rect(10, 10, 90, 90)).has_value());
    // Fewer than three distinct vertices, no area, coordinates beyond 2^30.
    EXPECT_FALSE(IntersectRings(cl::Path{{0, 0}, {10, 0}, {10, 0}}, a).has_value());
    EXPECT_FALSE(IntersectRings(cl::Path{{0, 0}, {10, 0}, {20, 0}}, a).has_value());
    const cl::cInt far = cl::cInt{1} << 31;
    EXPECT_FALSE(IntersectRings(Rect(far, far, far + 10, far + 10), a).has_value());
}

}  // namespace
}  // namespace ariadne::mapping
