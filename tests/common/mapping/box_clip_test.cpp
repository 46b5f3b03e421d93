#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "mapping/BoxClip.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;

/// Area of the part of the nonzero-filled path inside the box, grid units^2.
double AreaInBox(const cl::Path& path, const GridBox& b) {
    cl::Clipper clipper;
    clipper.AddPath(path, cl::ptSubject, true);
    clipper.AddPath({{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}}, cl::ptClip, true);
    cl::Paths out;
    clipper.Execute(cl::ctIntersection, out, cl::pftNonZero, cl::pftNonZero);
    double area = 0.0;
    for (const cl::Path& p : out) area += cl::Area(p);
    return area;
}

/// Winding number of the closed path around p (p on no edge).
int Winding(const cl::Path& path, double px, double py) {
    int w = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const cl::IntPoint& a = path[i];
        const cl::IntPoint& b = path[(i + 1) % path.size()];
        const auto ax = static_cast<double>(a.X), ay = static_cast<double>(a.Y);
        const auto bx = static_cast<double>(b.X), by = static_cast<double>(b.Y);
        const double side = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
        if (ay <= py && by > py && side > 0) ++w;
        if (ay > py && by <= py && side < 0) --w;
    }
    return w;
}

/// Distance from p to the nearest edge of the closed path.
double DistanceToPath(const cl::Path& path, double px, double py) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path.size(); ++i) {
        const double ax = static_cast<double>(path[i].X), ay = static_cast<double>(path[i].Y);
        const double bx = static_cast<double>(path[(i + 1) % path.size()].X);
        const double by = static_cast<double>(path[(i + 1) % path.size()].Y);
        const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
        const double t = l2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, 0.0, 1.0) : 0;
        best = std::min(best, std::hypot(ax + t * dx - px, ay + t * dy - py));
    }
    return best;
}

/// Random star-shaped and self-crossing rings of 5-200 vertices against random boxes: inside the
/// box the clipped path has the same winding numbers and (up to the rounded crossings) the same
/// area; outside it nothing.
TEST(BoxClip, KeepsEveryWindingNumberInsideTheBox) {
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int clipped = 0;
    for (int round = 0; round < 300; ++round) {
        const int n = 5 + static_cast<int>(195 * u(rng));
        const bool star = round % 3 != 0;
        cl::Path path;
        for (int i = 0; i < n; ++i) {
            const double t = 2 * M_PI * (star ? i / static_cast<double>(n) : 3.0 * u(rng));
            const double r = 1000 + 9000 * u(rng);
            path.emplace_back(std::llround(r * std::cos(t)), std::llround(r * std::sin(t)));
        }
        const auto x0 = static_cast<cl::cInt>(-8000 + 12000 * u(rng));
        const auto y0 = static_cast<cl::cInt>(-8000 + 12000 * u(rng));
        const GridBox box{x0, y0, x0 + 500 + static_cast<cl::cInt>(6000 * u(rng)),
                          y0 + 500 + static_cast<cl::cInt>(6000 * u(rng))};
        const BoxClipPath prepared(path);
        const cl::Path part = prepared.Clip(box);
        clipped += part.size() < path.size() ? 1 : 0;
        for (const cl::IntPoint& p : part) {
            EXPECT_TRUE(p.X >= box.x0 && p.X <= box.x1 && p.Y >= box.y0 && p.Y <= box.y1);
        }
        // Rounding a crossing to the grid moves a clipped edge by up to half a unit: points
        // farther than one unit from every edge keep their winding number exactly, and the area
        // changes by at most half a unit times the length of the edges.
        double length = 0.0;
        for (int k = 0; k < 50; ++k) {
            const double px = static_cast<double>(box.x0) +
                              (0.01 + 0.98 * u(rng)) * static_cast<double>(box.x1 - box.x0);
            const double py = static_cast<double>(box.y0) +
                              (0.01 + 0.98 * u(rng)) * static_cast<double>(box.y1 - box.y0);
            if (DistanceToPath(path, px, py) > 1.0) {
                EXPECT_EQ(Winding(path, px, py), Winding(part, px, py)) << round;
            }
        }
        for (std::size_t i = 0; i < path.size(); ++i) {
            const cl::IntPoint& a = path[i];
            const cl::IntPoint& b = path[(i + 1) % path.size()];
            length += std::hypot(static_cast<double>(b.X - a.X), static_cast<double>(b.Y - a.Y));
        }
        EXPECT_NEAR(AreaInBox(part, box), AreaInBox(path, box), 0.5 * length) << round;
    }
    EXPECT_GT(clipped, 100);
}

TEST(BoxClip, APathAwayFromTheBoxGivesNothingAndOneInsideItselfBack) {
    const cl::Path square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const BoxClipPath prepared(square);
    EXPECT_TRUE(prepared.Clip({20, 20, 30, 30}).empty());
    EXPECT_EQ(prepared.Clip({-5, -5, 15, 15}), square);
    // A box inside the square: the square clipped to it is the box (winding 1 everywhere).
    EXPECT_NEAR(std::abs(cl::Area(prepared.Clip({2, 3, 6, 8}))), 20.0, 1e-9);
}

}  // namespace
}  // namespace ariadne::mapping
