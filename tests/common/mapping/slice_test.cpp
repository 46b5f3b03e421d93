#include "mapping/Slice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

geometry::PointCloud Cloud(const std::vector<Vector3d>& points) {
    geometry::PointCloud cloud;
    cloud.points = points;
    return cloud;
}

TEST(Slice, OnlyPointsInsideTheBandAreKept) {
    const auto cloud = Cloud({{2, 0, 0.0},
                              {2, 0.1, 0.4499},
                              {2, 0.2, 0.45},
                              {2, 0.3, 0.5},
                              {2, 0.4, 0.55},
                              {2, 0.5, 0.5501},
                              {2, 0.6, 0.75},
                              {2, 0.7, 2.5}});
    const Slice2D slice = ExtractSlice(cloud, SliceViewpoint{}, SliceSpec{}, SliceConfig{});
    ASSERT_EQ(slice.size(), 3u);
    EXPECT_EQ(slice.rejected_height, 5u);
    for (const auto& p : slice.points_m) EXPECT_NEAR(p.x(), 2.0, 1e-12);
}

TEST(Slice, OtherHeightsAndThicknesses) {
    const auto cloud = Cloud({{2, 0, 0.9}, {2, 0.1, 1.05}, {2, 0.2, 1.1}, {2, 0.3, 0.5}});
    const Slice2D slice = ExtractSlice(cloud, SliceViewpoint{}, SliceSpec{1.0, 0.1}, SliceConfig{});
    EXPECT_EQ(slice.size(), 3u);
    EXPECT_EQ(slice.spec.height_m, 1.0);
}

TEST(Slice, PointsOutsideTheFanAreRejected) {
    SliceConfig config;
    const auto cloud = Cloud({{-1, 0, 0.5}, {-0.05, 1, 0.5}, {-0.2, 1, 0.5}, {1, -0.01, 0.5}});
    const Slice2D half = ExtractSlice(cloud, SliceViewpoint{}, SliceSpec{}, config);
    EXPECT_EQ(half.size(), 2u);  // 92.9 deg lies within the 5 deg margin, 101 deg does not
    EXPECT_EQ(half.rejected_fan, 2u);
    SliceViewpoint full;
    full.fan_rad = 2 * kPi;
    EXPECT_EQ(ExtractSlice(cloud, full, SliceSpec{}, config).size(), 4u);
}

TEST(Slice, RangeLimitsAndNonFinitePointsAreRejected) {
    SliceConfig config;
    config.max_range_m = 10.0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto cloud = Cloud({{0.05, 0, 0.5}, {11, 0, 0.5}, {5, 0, 0.5}, {nan, 0, 0.5}});
    const Slice2D slice = ExtractSlice(cloud, SliceViewpoint{}, SliceSpec{}, config);
    EXPECT_EQ(slice.size(), 1u);
    EXPECT_EQ(slice.rejected_range, 2u);
    EXPECT_EQ(slice.rejected_invalid, 1u);
}

TEST(Slice, PointsAreSortedByBearingAroundTheViewpoint) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<Vector3d> points;
    for (int i = 0; i < 500; ++i) points.emplace_back(u(rng), u(rng), 0.5);
    SliceViewpoint v{{0.5, -0.3}, 2.0, 2 * kPi};
    const Slice2D slice = ExtractSlice(Cloud(points), v, SliceSpec{}, SliceConfig{});
    ASSERT_GT(slice.size(), 400u);
    for (std::size_t i = 0; i < slice.size(); ++i) {
        const Eigen::Vector2d d = slice.points_m[i] - v.position_m;
        EXPECT_NEAR(slice.range_m[i], d.norm(), 1e-12);
        EXPECT_NEAR(
            geometry::AngleDiff(std::atan2(d.y(), d.x()) - v.heading_rad, slice.bearing_rad[i]),
            0.0, 1e-12);
        if (i > 0) {
            EXPECT_LE(slice.bearing_rad[i - 1], slice.bearing_rad[i]);
        }
    }
}

TEST(Slice, ViewpointOfARobotPose) {
    const geometry::Pose2 T{1.0, 2.0, 0.5 * kPi};
    const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), geometry::ScannerGeometry{});
    EXPECT_NEAR(v.position_m.x(), 1.0, 1e-12);
    EXPECT_NEAR(v.position_m.y(), 2.15, 1e-12);
    EXPECT_NEAR(v.heading_rad, 0.5 * kPi, 1e-12);
    EXPECT_NEAR(v.fan_rad, kPi, 1e-12);
}

/// A pitched scan of a room: the slice holds wall points of the band only, none of the floor,
/// ceiling or other heights, and none from behind the scanner.
TEST(Slice, PitchedScanOfARoomGivesWallPointsInTheBand) {
    test::Scene scene;
    test::AddLoop(scene, {{-3, -2}, {3, -2}, {3, 2}, {-3, 2}});
    std::mt19937 rng(5);
    const geometry::ScannerGeometry g;
    const geometry::Pose2 T{-1.0, 0.2, 0.3};
    const auto cloud = test::SimulateScan(scene, T, g, 0.005, rng);
    const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), g);
    const Slice2D slice = ExtractSlice(cloud, v, SliceSpec{}, SliceConfig{});
    ASSERT_GT(slice.size(), 200u);
    EXPECT_GT(slice.rejected_height, cloud.size() / 2);
    for (const auto& p : slice.points_m) {
        double nearest = 1e9;
        for (const auto& w : scene.walls)
            nearest = std::min(nearest, geometry::DistanceToSegment(p, w.a, w.b));
        EXPECT_LT(nearest, 0.03);
    }
    for (double b : slice.bearing_rad) EXPECT_LE(std::abs(b), 0.5 * kPi + geometry::DegToRad(5.0));
}

}  // namespace
}  // namespace ariadne::mapping
