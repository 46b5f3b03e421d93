#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mapping/GridRound.hpp"

namespace ariadne::mapping {
namespace {

/// RoundHalfAway is std::llround: on halves, next to halves, on integers and at random, both signs.
TEST(GridRound, RoundHalfAwayIsLlround) {
    std::vector<double> values{0.0,
                               -0.0,
                               0.5,
                               -0.5,
                               1.5,
                               -1.5,
                               2.5,
                               -2.5,
                               0.49999999999999994,
                               -0.49999999999999994,
                               4503599627370495.5,
                               -4503599627370495.5,
                               4503599627370497.0,
                               1e15 + 0.5,
                               -1e15 - 0.5,
                               9.2e18,
                               -9.2e18};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2e9, 2e9);
    std::uniform_int_distribution<long long> n(-2000000000LL, 2000000000LL);
    for (int i = 0; i < 100000; ++i) {
        values.push_back(u(rng));
        const double k = static_cast<double>(n(rng));
        values.push_back(k + 0.5);
        values.push_back(std::nextafter(k + 0.5, 0.0));
        values.push_back(std::nextafter(k + 0.5, k + 1.0));
        values.push_back(k);
    }
    for (double v : values) EXPECT_EQ(RoundHalfAway(v), std::llround(v)) << v;
}

}  // namespace
}  // namespace ariadne::mapping
