#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mapping/PolygonCleaning.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;

constexpr double kDistance = 10.0;  // the union's default: 1 mm at 10^4 units per metre

cl::Path Cleaned(const cl::Path& path) {
    cl::Path out = path;
    cl::CleanPolygon(out, kDistance);
    return out;
}

/// A ring of n vertices round a circle of `radius` units, each moved by up to `jitter` units;
/// some (with probability `odd`) replaced by a point of trouble: one next to the previous vertex,
/// one nearly on the line between its neighbours, or a spike back along the last edge.
cl::Path RandomRing(std::mt19937& rng, int n, double radius, double jitter, double odd) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
    std::uniform_int_distribution<int> kind(0, 2);
    std::uniform_real_distribution<double> near(0.0, 2.0 * kDistance);
    cl::Path path;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * i / n;
        cl::IntPoint p(std::llround(radius * std::cos(a) + jitter * u(rng)),
                       std::llround(radius * std::sin(a) + jitter * u(rng)));
        if (!path.empty() && unit(rng) < odd) {
            const cl::IntPoint& last = path.back();
            switch (kind(rng)) {
                case 0:  // within about 2 distances of the previous vertex
                    p = cl::IntPoint(last.X + std::llround(near(rng) * u(rng)),
                                     last.Y + std::llround(near(rng) * u(rng)));
                    break;
                case 1: {  // half way to the next circle point, off the chord by up to 2 distances
                    const double b = 2.0 * std::numbers::pi * (i + 1) / n;
                    const double mx = 0.5 * (static_cast<double>(last.X) + radius * std::cos(b));
                    const double my = 0.5 * (static_cast<double>(last.Y) + radius * std::sin(b));
                    p = cl::IntPoint(std::llround(mx + near(rng) * u(rng)),
                                     std::llround(my + near(rng) * u(rng)));
                    break;
                }
                default:  // back along the previous edge, near it
                    if (path.size() >= 2) {
                        const cl::IntPoint& before = path[path.size() - 2];
                        p = cl::IntPoint(std::llround(0.5 * static_cast<double>(before.X + last.X) +
                                                      near(rng) * u(rng)),
                                         std::llround(0.5 * static_cast<double>(before.Y + last.Y) +
                                                      near(rng) * u(rng)));
                    }
                    break;
            }
        }
        path.push_back(p);
    }
    return path;
}

/// Whenever the check says so, CleanPolygon leaves the ring exactly as it is, over thousands of
/// seeded rings full of close, nearly collinear and back-tracking vertices; the check also
/// passes clean rings often enough to matter, and CleanPolygonWhereNeeded always equals
/// CleanPolygon.
TEST(PolygonCleaning, KeepsEveryVertexOnlyWhereCleanPolygonChangesNothing) {
    std::mt19937 rng(7);
    int kept = 0, changed = 0, refused_unchanged = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        const int n = 3 + trial % 40;
        const double radius = trial % 3 == 0 ? 60.0 : trial % 3 == 1 ? 500.0 : 50000.0;
        const double odd = trial % 4 == 0 ? 0.0 : 0.1 * (trial % 4);
        const cl::Path path = RandomRing(rng, n, radius, trial % 5 == 0 ? 0.0 : 8.0, odd);
        const cl::Path cleaned = Cleaned(path);
        const bool keeps = CleaningKeepsEveryVertex(path, kDistance);
        if (keeps) {
            ++kept;
            ASSERT_EQ(cleaned, path) << "trial " << trial;
        } else if (cleaned == path) {
            ++refused_unchanged;
        }
        if (cleaned != path) ++changed;
        cl::Path where_needed = path;
        CleanPolygonWhereNeeded(where_needed, kDistance);
        ASSERT_EQ(where_needed, cleaned) << "trial " << trial;
    }
    EXPECT_GT(kept, 1000);
    EXPECT_GT(changed, 3000);
    // A sufficient condition: it may refuse rings CleanPolygon keeps, but not most of them.
    EXPECT_LT(refused_unchanged, kept);
}

/// Cases with the answer worked out: the thresholds at one distance either side.
TEST(PolygonCleaning, AnalyticCases) {
    const cl::Path square{{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}};
    EXPECT_TRUE(CleaningKeepsEveryVertex(square, kDistance));
    EXPECT_EQ(Cleaned(square), square);

    // A vertex 9 units off the line between its neighbours goes; one 11 units off stays, but its
    // triangle's least height is the one over the 1000-unit side, so the check must see 11.
    const cl::Path bent_in{{0, 0}, {500, 9}, {1000, 0}, {1000, 1000}, {0, 1000}};
    EXPECT_FALSE(CleaningKeepsEveryVertex(bent_in, kDistance));
    EXPECT_NE(Cleaned(bent_in), bent_in);
    const cl::Path bent_out{{0, 0}, {500, -11}, {1000, 0}, {1000, 1000}, {0, 1000}};
    EXPECT_TRUE(CleaningKeepsEveryVertex(bent_out, kDistance));
    EXPECT_EQ(Cleaned(bent_out), bent_out);

    // A vertex 6 units from the next one.
    const cl::Path close{{0, 0}, {1000, 0}, {1006, 0}, {1000, 1000}, {0, 1000}};
    EXPECT_FALSE(CleaningKeepsEveryVertex(close, kDistance));
    EXPECT_NE(Cleaned(close), close);

    // A spike: out along the bottom and back; the far end's neighbours lie 5 units apart.
    const cl::Path spike{{0, 0}, {2000, 0}, {1000, 5}, {1000, 1000}, {0, 1000}};
    EXPECT_FALSE(CleaningKeepsEveryVertex(spike, kDistance));

    // Too few vertices, and coordinates beyond 2^30 (where 64-bit products could overflow).
    EXPECT_FALSE(CleaningKeepsEveryVertex({{0, 0}, {1000, 0}}, kDistance));
    const cl::cInt far = cl::cInt{1} << 31;
    const cl::Path huge{{far, 0}, {far + 1000, 0}, {far, 1000}};
    EXPECT_FALSE(CleaningKeepsEveryVertex(huge, kDistance));
    cl::Path huge_cleaned = huge;
    CleanPolygonWhereNeeded(huge_cleaned, kDistance);
    EXPECT_EQ(huge_cleaned, Cleaned(huge));
}

}  // namespace
}  // namespace ariadne::mapping
