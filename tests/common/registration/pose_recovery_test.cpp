// The wide search after a failed scan-to-map registration (RecoverPose via ScanRegistrar): the
// guess's error bound from the odometry's drift, and the guess kept when the error lies beyond
// it. Recovery itself is tested on the two-rooms door case (facing_test.cpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/PoseRecovery.hpp"
#include "registration/ScanRegistrar.hpp"

namespace ariadne::registration {
namespace {

using ::testing::HasSubstr;

TEST(GuessUncertainty, BoundFollowsTheDriftModel) {
    const OdometryDriftModel m;  // 0.01 m/m, 0.01 rad/rad, 0.004 rad/m, 0.0141 rad/sqrt(m), 3 sigma
    const GuessBound zero = BoundGuessError(0.0, 0.0, m);
    EXPECT_EQ(zero.translation_m, 0.0);
    EXPECT_EQ(zero.yaw_rad, 0.0);
    const GuessBound b = BoundGuessError(9.0, 3.0, m);
    const double yaw = 0.01 * 3.0 + 0.004 * 9.0 + 3.0 * 0.0141 * 3.0;  // 0.1929 rad
    EXPECT_NEAR(b.yaw_rad, yaw, 1e-12);
    EXPECT_NEAR(b.translation_m, 0.01 * 9.0 + 0.5 * yaw * 9.0, 1e-12);  // 0.958 m
    EXPECT_EQ(b.distance_m, 9.0);
    EXPECT_EQ(b.turn_rad, 3.0);
    EXPECT_TRUE(Validate(PoseRecoveryConfig{}).empty());
    PoseRecoveryConfig bad;
    bad.translation_step_m = 0.0;
    EXPECT_THAT(Validate(bad), ::testing::Contains(HasSubstr("steps must be > 0")));
}

/// An office guess 1.1 m and 8 deg off right after the map's scan (1.05 m of odometry: bound
/// 4 cm / 3.0 deg, so the search covers its minimum window, 0.3 m): no start passes, the guess is
/// kept and the scan stays out of the map.
TEST(PoseRecovery, GuessBeyondTheOdometryBoundIsKept) {
    std::mt19937 rng(7);
    const test::Scene scene = test::OfficeScene();
    const geometry::ScannerGeometry g;
    const Eigen::Isometry3d a = test::PlanarPose(-1.0, 0.5, 0.2),
                            b = test::PlanarPose(-0.2, 0.3, 0.5);
    ScanRegistrarConfig config;
    config.icp.min_inlier_fraction = 0.1;
    ScanRegistrar registrar(config);
    registrar.AddScan(test::SimulateCloud(scene, g, a, 0.01, rng), a);
    const std::size_t map_size = registrar.Map().size();
    const Eigen::Isometry3d guess =
        test::PlanarPose(0.0, 0.0, geometry::DegToRad(8.0)) * test::PlanarPose(0.0, 1.1, 0.0) * b;
    const ScanRegistration r =
        registrar.AddScan(test::SimulateCloud(scene, g, b, 0.01, rng), guess);
    ASSERT_TRUE(r.recovery.attempted) << r.message;
    EXPECT_FALSE(r.recovery.recovered);
    EXPECT_FALSE(r.registered);
    EXPECT_TRUE(r.T_map_robot.isApprox(guess));
    EXPECT_EQ(registrar.Map().size(), map_size);
    EXPECT_NEAR(r.recovery.searched_translation_m, config.recovery.min_translation_m, 1e-12);
    EXPECT_THAT(r.message, HasSubstr("the guess is kept"));
}

}  // namespace
}  // namespace ariadne::registration
