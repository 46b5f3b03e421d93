#pragma once

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace ariadne::test {

/// Expects T_actual within trans_tol_m and rot_tol_rad of T_expected (small_gicp's
/// compare_transformation): the error is that of T_expected^-1 * T_actual.
inline void ExpectPoseNear(const Eigen::Isometry3d& T_expected, const Eigen::Isometry3d& T_actual,
                           double rot_tol_rad, double trans_tol_m) {
    const Eigen::Isometry3d delta = T_expected.inverse() * T_actual;
    const double cos_angle = std::clamp((delta.linear().trace() - 1.0) / 2.0, -1.0, 1.0);
    EXPECT_LE(std::acos(cos_angle), rot_tol_rad) << "rotation error too large";
    EXPECT_LE(delta.translation().norm(), trans_tol_m) << "translation error too large";
}

}  // namespace ariadne::test
