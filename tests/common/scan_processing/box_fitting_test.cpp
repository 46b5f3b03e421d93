#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "scan_processing/BoxFitting.hpp"

namespace ariadne::scan_processing {
namespace {

TEST(BoxFitting, RecoversRotatedRectanglesFromTheirOutline) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        const double yaw = (u(rng) - 0.5) * std::numbers::pi * 0.98;
        const double length = 0.3 + 2.0 * u(rng), width = 0.1 + 0.9 * u(rng) * length;
        const Eigen::Vector2d centre(10 * u(rng) - 5, 10 * u(rng) - 5);
        const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-ax.y(), ax.x());
        std::vector<Eigen::Vector2d> points;
        for (int k = 0; k < 200; ++k) {  // points on the outline and inside
            const double s = u(rng) - 0.5, t = u(rng) - 0.5;
            points.push_back(centre + length * s * ax + width * t * ay);
            if (k % 4 == 0)
                points.push_back(centre + length * (s < 0 ? -0.5 : 0.5) * ax + width * t * ay);
            if (k % 4 == 1)
                points.push_back(centre + length * s * ax + width * (t < 0 ? -0.5 : 0.5) * ay);
        }
        const geometry::OrientedBox box = FitFootprintBox(points, 0.0, 1.0, 0.0);
        EXPECT_NEAR(box.half_extent.x(), 0.5 * length, 0.03 * length) << trial;
        EXPECT_NEAR(box.half_extent.y(), 0.5 * width, 0.03 * length) << trial;
        EXPECT_GE(box.half_extent.x(), box.half_extent.y());
        EXPECT_LE(std::abs(box.yaw_rad), std::numbers::pi / 2 + 1e-12);
        if (length > 1.3 * width) {  // the heading is only defined for elongated rectangles
            double d = std::fmod(std::abs(box.yaw_rad - yaw), std::numbers::pi);
            EXPECT_LT(std::min(d, std::numbers::pi - d), 0.05) << trial;
        }
        for (const auto& p : points) {
            EXPECT_TRUE(geometry::Contains(box, Eigen::Vector3d(p.x(), p.y(), 0.5), 1e-5)) << trial;
        }
    }
}

TEST(BoxFitting, MarginAndDegenerateInputs) {
    const geometry::OrientedBox single = FitFootprintBox({{1.0, 2.0}}, 0.0, 0.5, 0.02);
    EXPECT_NEAR(single.half_extent.x(), 0.02, 1e-6);
    EXPECT_NEAR((single.center_xy - Eigen::Vector2d(1.0, 2.0)).norm(), 0.0, 1e-6);
    const geometry::OrientedBox line = FitFootprintBox({{0, 0}, {1, 1}, {2, 2}}, 0.0, 0.5, 0.0);
    EXPECT_NEAR(line.half_extent.x(), std::sqrt(2.0), 1e-5);
    EXPECT_NEAR(line.half_extent.y(), 0.0, 1e-5);
    EXPECT_NEAR(line.yaw_rad, std::numbers::pi / 4, 1e-5);
    const geometry::OrientedBox empty = FitFootprintBox({}, 0.0, 0.5, 0.02);
    EXPECT_EQ(empty.half_extent, Eigen::Vector2d::Zero());
    // A given heading: the box holds the points along those axes.
    const geometry::OrientedBox fixed = FitBoxWithYaw({{0, 0}, {1, 0}, {0, 2}}, 0.0, 0.0, 1.0, 0.0);
    EXPECT_NEAR(fixed.half_extent.x(), 0.5, 1e-12);
    EXPECT_NEAR(fixed.half_extent.y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace ariadne::scan_processing
