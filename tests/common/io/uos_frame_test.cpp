#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/Transform3.hpp"
#include "io/UosFrame.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::io {
namespace {

TEST(UosFrame, AxesMapForwardLeftUp) {
    // 3DTK: x right, y up, z forward (cm). Ours: x forward, y left, z up (m).
    EXPECT_TRUE(UosPointToOurs({0, 0, 100}).isApprox(Eigen::Vector3d(1, 0, 0)));
    EXPECT_TRUE(UosPointToOurs({100, 0, 0}).isApprox(Eigen::Vector3d(0, -1, 0)));
    EXPECT_TRUE(UosPointToOurs({0, 100, 0}).isApprox(Eigen::Vector3d(0, 0, 1)));
    EXPECT_NEAR(UosToOursAxes().determinant(), -1.0, 1e-12);  // handedness flips
}

TEST(UosFrame, PointRoundTrip) {
    const Eigen::Vector3d p(1.25, -3.5, 0.75);
    EXPECT_TRUE(UosPointToOurs(OursPointToUos(p)).isApprox(p));
}

TEST(UosFrame, TransformConversionCommutesWithPoints) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 20; ++i) {
        const Eigen::Isometry3d T =
            geometry::FromXyzRpy(3 * u(rng), 3 * u(rng), u(rng), u(rng), u(rng), 3 * u(rng));
        const Eigen::Matrix4d T_uos = OursTransformToUos(T);
        EXPECT_NEAR((T_uos.topLeftCorner<3, 3>().determinant()), 1.0, 1e-12);
        const Eigen::Vector3d p(u(rng), u(rng), u(rng));
        const Eigen::Vector4d p_uos = T_uos * OursPointToUos(p).homogeneous();
        EXPECT_TRUE(UosPointToOurs(p_uos.head<3>()).isApprox(T * p, 1e-12));
        EXPECT_TRUE(UosTransformToOurs(T_uos).isApprox(T, 1e-12));
    }
}

TEST(UosFrame, EulerToMatrix4MatchesThreeDtkFormula) {
    // 3DTK globals.icc writes the column-major entries element by element; check a few of them.
    const Eigen::Vector3d th(0.3, -0.2, 0.5);
    const Eigen::Matrix4d M = EulerToMatrix4({1, 2, 3}, th);
    const double sx = std::sin(th.x()), cx = std::cos(th.x()), sy = std::sin(th.y()),
                 cy = std::cos(th.y());
    const double sz = std::sin(th.z()), cz = std::cos(th.z());
    const auto cm = ToColumnMajor(M);
    EXPECT_NEAR(cm[0], cy * cz, 1e-12);
    EXPECT_NEAR(cm[1], sx * sy * cz + cx * sz, 1e-12);
    EXPECT_NEAR(cm[2], -cx * sy * cz + sx * sz, 1e-12);
    EXPECT_NEAR(cm[4], -cy * sz, 1e-12);
    EXPECT_NEAR(cm[6], cx * sy * sz + sx * cz, 1e-12);
    EXPECT_NEAR(cm[8], sy, 1e-12);
    EXPECT_NEAR(cm[9], -sx * cy, 1e-12);
    EXPECT_NEAR(cm[10], cx * cy, 1e-12);
    EXPECT_NEAR(cm[12], 1.0, 1e-12);
    EXPECT_NEAR(cm[14], 3.0, 1e-12);
    EXPECT_TRUE(FromColumnMajor(cm).isApprox(M));
}

TEST(UosFrame, EulerRoundTripIncludingGimbalLock) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector3d th(2 * u(rng), u(rng), 2 * u(rng));
        const UosEuler e = Matrix4ToEuler(EulerToMatrix4({4, 5, 6}, th));
        EXPECT_TRUE(
            EulerToMatrix4(e.t_cm, e.theta_rad).isApprox(EulerToMatrix4({4, 5, 6}, th), 1e-9));
    }
    const Eigen::Matrix4d locked = EulerToMatrix4({0, 0, 0}, {0.4, std::numbers::pi / 2, 0.1});
    const UosEuler e = Matrix4ToEuler(locked);
    EXPECT_TRUE(EulerToMatrix4(e.t_cm, e.theta_rad).isApprox(locked, 1e-9));
}

TEST(UosFrame, PoseDegreesRoundTrip) {
    const Eigen::Isometry3d T = geometry::FromXyzRpy(1.5, -0.25, 0.1, 0.02, -0.03, 0.7);
    const UosEuler pose = OursToUosPoseDeg(T);
    EXPECT_TRUE(UosPoseToOurs(pose.t_cm, pose.theta_rad).isApprox(T, 1e-12));
}

}  // namespace
}  // namespace ariadne::io
