#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "PlanningFixtures.hpp"
#include "planning/CandidateSampler.hpp"

namespace ariadne::planning {
namespace {

// An L of 6 x 2 and 2 x 4 m with a 1 m square hole: every 0.5 m bin is wholly in or out.
geometry::LabeledPolygon LWithHole() {
    geometry::LabeledPolygon l;
    l.outer = test::MakeRing({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 6}, {0, 6}});
    l.holes.push_back(test::Rectangle(4.0, 0.5, 5.0, 1.5, /*clockwise=*/true));
    return l;
}

constexpr double kBin = 0.5;

// Pearson's chi-square of the counts in the 0.5 m bins inside the L against the uniform law.
double ChiSquare(const std::vector<Eigen::Vector2d>& points, const geometry::LabeledPolygon& l,
                 int& dof) {
    std::vector<int> counts(12 * 12, 0);
    for (const auto& p : points) {
        const int c = static_cast<int>(p.x() / kBin), r = static_cast<int>(p.y() / kBin);
        ++counts[r * 12 + c];
    }
    int bins = 0;
    for (int i = 0; i < 144; ++i) {
        const Eigen::Vector2d centre((i % 12 + 0.5) * kBin, (i / 12 + 0.5) * kBin);
        bins += geometry::PointInPolygon(l, centre);
    }
    const double expected = static_cast<double>(points.size()) / bins;
    double chi2 = 0.0;
    for (int i = 0; i < 144; ++i) {
        const Eigen::Vector2d centre((i % 12 + 0.5) * kBin, (i / 12 + 0.5) * kBin);
        if (!geometry::PointInPolygon(l, centre)) {
            EXPECT_EQ(counts[i], 0) << "points outside the map or in the hole, bin " << i;
            continue;
        }
        chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
    }
    dof = bins - 1;
    return chi2;
}

// The 99.9 % quantile of chi-square with k degrees of freedom (Wilson-Hilferty).
double ChiSquareQuantile999(int k) {
    const double z = 3.0902, a = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

TEST(CandidateSampler, UniformOverTheInteriorByChiSquare) {
    const auto l = LWithHole();
    // Cell sizes that do and do not align with the L, so both the wholly-inside cells and the
    // rejection in boundary cells are exercised.
    for (const double cell : {0.0, 0.37, 1.3}) {
        const EdgeGrid grid(SliceEdges({l}), cell);
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            UniformRng rng(seed);
            const auto points = SampleUniform(grid, 40'000, rng);
            ASSERT_EQ(points.size(), 40'000u);
            int dof = 0;
            const double chi2 = ChiSquare(points, l, dof);
            EXPECT_EQ(dof, 75);
            EXPECT_LT(chi2, ChiSquareQuantile999(dof)) << "cell " << cell << " seed " << seed;
        }
    }
}

TEST(CandidateSampler, TheChiSquareTestCatchesANonUniformDraw) {
    // Negative control: picking one of the L's two rectangles with equal odds (not by area)
    // and a point in it must fail the same test.
    const auto l = LWithHole();
    UniformRng rng(1);
    std::vector<Eigen::Vector2d> points;
    while (points.size() < 40'000) {
        const bool bottom = rng.Uniform01() < 0.5;
        const Eigen::Vector2d p =
            bottom ? Eigen::Vector2d(6 * rng.Uniform01(), 2 * rng.Uniform01())
                   : Eigen::Vector2d(2 * rng.Uniform01(), 2 + 4 * rng.Uniform01());
        if (geometry::PointInPolygon(l, p)) points.push_back(p);
    }
    int dof = 0;
    const double chi2 = ChiSquare(points, l, dof);
    EXPECT_GT(chi2, ChiSquareQuantile999(dof));
}

TEST(CandidateSampler, SeparatePolygonsGetPointsInProportionToArea) {
    geometry::LabeledPolygon small, large;
    small.outer = test::Rectangle(0, 0, 2, 2);   // 4 m^2
    large.outer = test::Rectangle(5, 0, 11, 2);  // 12 m^2
    const EdgeGrid grid(SliceEdges({small, large}));
    UniformRng rng(4);
    const auto points = SampleUniform(grid, 20'000, rng);
    int in_small = 0;
    for (const auto& p : points) in_small += p.x() < 3.0;
    // Binomial(20000, 1/4): standard deviation 61; allow 4.5 sigma.
    EXPECT_NEAR(in_small, 5000, 275);
}

TEST(CandidateSampler, SameSeedSameDrawOtherSeedOtherDraw) {
    const EdgeGrid grid(SliceEdges({LWithHole()}));
    UniformRng a(42), b(42), c(43);
    const auto pa = SampleUniform(grid, 200, a), pb = SampleUniform(grid, 200, b),
               pc = SampleUniform(grid, 200, c);
    ASSERT_EQ(pa.size(), 200u);
    for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i], pb[i]);
    int equal = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) equal += pa[i] == pc[i];
    EXPECT_EQ(equal, 0);
    EXPECT_NE(DeriveSeed(1, 0), DeriveSeed(1, 1));
}

TEST(CandidateSampler, NoAreaNoPoints) {
    const EdgeGrid grid({});
    UniformRng rng(1);
    EXPECT_TRUE(SampleUniform(grid, 10, rng).empty());
}

}  // namespace
}  // namespace ariadne::planning
