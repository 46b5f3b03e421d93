#include "geometry/OrientedBox.hpp"

#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "geometry/Angles.hpp"

namespace ariadne::geometry {
namespace {

OrientedBox Box(double cx, double cy, double hx, double hy, double yaw_deg, double z0 = 0.0,
                double z1 = 1.0) {
    return {Eigen::Vector2d(cx, cy), Eigen::Vector2d(hx, hy), DegToRad(yaw_deg), z0, z1};
}

TEST(OrientedBox, ContainsRespectsYawAndHeight) {
    const OrientedBox b = Box(1.0, 1.0, 2.0, 0.5, 90.0, 0.0, 0.9);
    EXPECT_TRUE(Contains(b, {1.0, 2.9, 0.5}));    // along the rotated long axis
    EXPECT_FALSE(Contains(b, {2.9, 1.0, 0.5}));   // across it
    EXPECT_FALSE(Contains(b, {1.0, 1.0, 1.0}));   // above it
    EXPECT_TRUE(Contains(b, {1.0, 1.0, 1.0}, 0.2));
}

TEST(OrientedBox, RotatedSquaresOverlapOnlyWhenSatSaysSo) {
    // Two unit squares, one rotated by 45 deg: they touch when the centre distance is 1 + sqrt(0.5)... 
    // along x: half width 0.5 plus half diagonal sqrt(2)/2.
    const double touch = 0.5 + std::sqrt(2.0) / 2.0;
    EXPECT_TRUE(FootprintsOverlap(Box(0, 0, 0.5, 0.5, 0), Box(touch - 1e-6, 0, 0.5, 0.5, 45)));
    EXPECT_FALSE(FootprintsOverlap(Box(0, 0, 0.5, 0.5, 0), Box(touch + 1e-6, 0, 0.5, 0.5, 45)));
}

TEST(OrientedBox, OverlapAgreesWithPointSampling) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(-2.0, 2.0), half(0.1, 1.0), yaw(-180.0, 180.0);
    int disagreements = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const OrientedBox a = Box(pos(rng), pos(rng), half(rng), half(rng), yaw(rng));
        const OrientedBox b = Box(pos(rng), pos(rng), half(rng), half(rng), yaw(rng));
        bool sampled = false;
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int k = 0; k < 4000 && !sampled; ++k) {
            const Eigen::Vector2d local(u(rng) * a.half_extent.x(), u(rng) * a.half_extent.y());
            const Eigen::Vector2d p = a.center_xy + Eigen::Rotation2Dd(a.yaw_rad) * local;
            sampled = Contains(b, {p.x(), p.y(), 0.5});
        }
        // Sampling can miss a thin overlap, never invent one.
        if (sampled) {
            EXPECT_TRUE(FootprintsOverlap(a, b));
        }
        if (sampled != FootprintsOverlap(a, b)) ++disagreements;
    }
    EXPECT_LE(disagreements, 6);
}

TEST(OrientedBox, VerticalSeparationMeansNoIntersection) {
    EXPECT_FALSE(Intersects(Box(0, 0, 1, 1, 0, 0.0, 0.9), Box(0, 0, 1, 1, 0, 1.0, 1.1)));
    EXPECT_TRUE(Intersects(Box(0, 0, 1, 1, 0, 0.0, 0.9), Box(0, 0, 1, 1, 0, 0.8, 1.1)));
}

TEST(OrientedBox, SegmentCrossingAndAreas) {
    const OrientedBox b = Box(0, 0, 1, 0.5, 0, 0, 2);
    EXPECT_TRUE(FootprintIntersectsSegment(b, {-3, 0}, {3, 0}));
    EXPECT_TRUE(FootprintIntersectsSegment(b, {0.1, 0.1}, {0.2, 0.2}));  // inside
    EXPECT_FALSE(FootprintIntersectsSegment(b, {-3, 1}, {3, 1}));
    EXPECT_DOUBLE_EQ(FootprintArea(b), 2.0);
    EXPECT_DOUBLE_EQ(Volume(b), 4.0);
}

}  // namespace
}  // namespace ariadne::geometry
