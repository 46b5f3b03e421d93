// The ring search visits every viewpoint in the annulus asked for (a superset is allowed, never
// a miss), nearest rings first, and stops when told.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "evaluation/ViewpointGrid.hpp"

namespace ariadne::evaluation::test {
namespace {

TEST(ViewpointGrid, VisitsEveryViewpointOfTheAnnulus) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 13.0);
    std::vector<Eigen::Vector3d> viewpoints;
    for (int i = 0; i < 400; ++i) viewpoints.emplace_back(u(rng), 0.5 * u(rng), 0.85);
    for (double cell : {0.25, 0.5, 1.3}) {
        const ViewpointGrid grid(viewpoints, cell);
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::Vector2d p(1.5 * u(rng), u(rng));  // also outside the viewpoints' box
            const double min_m = 0.1 * (trial % 30), max_m = min_m + 0.3 * (trial % 17);
            std::set<std::pair<double, double>> seen_xy;
            grid.VisitRings(p, min_m, max_m, [&](const Eigen::Vector3d& v) {
                seen_xy.insert({v.x(), v.y()});
                return false;
            });
            for (const Eigen::Vector3d& v : viewpoints) {
                const double d = (v.head<2>() - p).norm();
                if (d >= min_m && d <= max_m) {
                    EXPECT_TRUE(seen_xy.count({v.x(), v.y()}))
                        << "cell " << cell << " p " << p.transpose() << " d " << d;
                }
            }
        }
    }
}

TEST(ViewpointGrid, StopsAtTheFirstAcceptedViewpointNearestRingFirst) {
    std::vector<Eigen::Vector3d> viewpoints;
    for (int i = 0; i < 10; ++i) viewpoints.emplace_back(0.5 + i, 0.5, 0.85);
    const ViewpointGrid grid(viewpoints, 1.0);
    int visits = 0;
    double first_x = -1.0;
    EXPECT_TRUE(grid.VisitRings({0.5, 0.5}, 0.0, 100.0, [&](const Eigen::Vector3d& v) {
        if (visits++ == 0) first_x = v.x();
        return v.x() > 3.0;
    }));
    EXPECT_DOUBLE_EQ(first_x, 0.5);
    EXPECT_EQ(visits, 4);  // x = 0.5, 1.5, 2.5, then 3.5 is accepted
    EXPECT_FALSE(grid.AnyInFront({20.0, 0.5, 1.0}, {1.0, 0.0, 0.0}));  // all lie behind
    EXPECT_TRUE(grid.AnyInFront({5.0, 0.5, 1.0}, {1.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace ariadne::evaluation::test
