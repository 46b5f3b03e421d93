// Convex regions of the object map (mission/ConvexRegion.hpp), against analytic truths and
// seeded random point sets.
#include "mission/ConvexRegion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/ConvexHull.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::mission {
namespace {

ConvexRegion Square(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

double Area(const ConvexRegion& r) { return geometry::SignedArea(r); }

// Inside or within tol_m of the boundary.
bool InsideWithin(const ConvexRegion& r, const Eigen::Vector2d& p, double tol_m) {
    for (std::size_t i = 0; i < r.size(); ++i) {
        const Eigen::Vector2d a = r[i], b = r[(i + 1) % r.size()];
        const double cross = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
        if (cross < -tol_m * (b - a).norm()) return false;
    }
    return true;
}

TEST(GrownHull, OfASquareIsTheSquareGrownByTheMargin) {
    const ConvexRegion grown = GrownHull(Square(0, 0, 1, 1), 0.1);
    // The octagons circumscribe the discs: between the rounded (1.2^2 - (4 - pi) 0.01) and the
    // square (1.44) grown by 0.1.
    EXPECT_GT(Area(grown), 1.44 - (4.0 - M_PI) * 0.01 - 1e-9);
    EXPECT_LE(Area(grown), 1.44 + 1e-9);
    EXPECT_TRUE(ContainsPoint(grown, {-0.099, 0.5}));
    EXPECT_FALSE(ContainsPoint(grown, {-0.2, 0.5}));
}

TEST(IntersectConvex, TwoSquaresOverlapInTheirCommonRectangle) {
    const ConvexRegion both = IntersectConvex(Square(0, 0, 2, 2), Square(1, 0.5, 3, 4));
    EXPECT_NEAR(Area(both), 1.0 * 1.5, 1e-12);
    EXPECT_TRUE(IntersectConvex(Square(0, 0, 1, 1), Square(2, 2, 3, 3)).empty());
    // A square turned 45 deg inside a larger one: itself.
    const double h = std::sqrt(0.5);
    const ConvexRegion diamond = {{0, -h}, {h, 0}, {0, h}, {-h, 0}};
    EXPECT_NEAR(Area(IntersectConvex(diamond, Square(-1, -1, 1, 1))), 1.0, 1e-12);
}

TEST(CutDisc, RemovesTheCapTheDiscReachesButKeepsWhatWasMeasured) {
    const ConvexRegion box = Square(1, -1, 3, 1);
    // A disc of 0.5 m centred 0.8 m left of the box: the strip x < 1.3 goes.
    const ConvexRegion cut = CutDisc(box, {0.8, 0.0}, 0.5, {});
    EXPECT_NEAR(Area(cut), 1.7 * 2.0, 1e-12);
    // Returns on the box's far side set the direction; one at x = 1.1 limits the cut there.
    const ConvexRegion far = CutDisc(box, {0.8, 0.0}, 0.5, {{2.9, -0.5}, {2.9, 0.5}});
    EXPECT_NEAR(Area(far), 1.7 * 2.0, 1e-12);
    const ConvexRegion held = CutDisc(box, {0.8, 0.0}, 0.5, {{1.1, 0.0}, {2.9, 0.0}});
    EXPECT_NEAR(Area(held), 1.9 * 2.0, 1e-12);
    // A robot standing inside what the box could not rule out, its returns at x > 2.5: the
    // box is cut to x >= 2.0 + 0.5.
    const ConvexRegion inside = CutDisc(box, {2.0, 0.0}, 0.5, geometry::ConvexHull({{2.6, -0.9}, {2.6, 0.9}, {3, 0}}));
    EXPECT_NEAR(Area(inside), 0.5 * 2.0, 1e-12);
    // Out of reach, the centre inside without returns, or inside the returns: unchanged.
    EXPECT_NEAR(Area(CutDisc(box, {0.0, 0.0}, 0.5, {})), 4.0, 1e-12);
    EXPECT_NEAR(Area(CutDisc(box, {2.0, 0.0}, 0.5, {})), 4.0, 1e-12);
    EXPECT_NEAR(Area(CutDisc(box, {2.0, 0.0}, 0.5, geometry::ConvexHull({{1.5, -1}, {2.5, -1}, {2, 1}}))), 4.0, 1e-12);
}

TEST(CutDisc, NoPointOfTheDiscStaysInsideAndMeasuredPointsStayFromManyRandomCases) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int round = 0; round < 300; ++round) {
        std::vector<Eigen::Vector2d> points;
        for (int i = 0; i < 12; ++i) points.push_back({u(rng), u(rng)});
        const ConvexRegion region = geometry::ConvexHull(points);
        const Eigen::Vector2d c(2.0 * u(rng), 2.0 * u(rng));
        const double r = 0.2 + 0.5 * (u(rng) + 1.0);
        if (ContainsPoint(region, c)) continue;
        const ConvexRegion cut = CutDisc(region, c, r, {});
        EXPECT_LE(Area(cut), Area(region) + 1e-12);
        for (const Eigen::Vector2d& v : cut) EXPECT_GE((v - c).norm(), r - 1e-9);
        const std::vector<Eigen::Vector2d> hold = {region[round % region.size()],
                                                   region[(round + 1) % region.size()]};
        const ConvexRegion kept = CutDisc(region, c, r, hold);
        for (const Eigen::Vector2d& h : hold) EXPECT_TRUE(InsideWithin(kept, h, 1e-9));
    }
}

}  // namespace
}  // namespace ariadne::mission
