#include "control/IndiveriController.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::control {

std::vector<std::string> Validate(const IndiveriConfig& config) {
    std::vector<std::string> errors;
    if (!(config.gamma_1ps > 0.0)) errors.push_back("indiveri.gamma_1ps must be > 0");
    if (!(config.h > 1.0)) errors.push_back("indiveri.h must be > 1");
    if (!(config.beta > 2.0 && config.beta < config.h + 1.0)) {
        errors.push_back(
            "indiveri.beta must satisfy 2 < beta < h + 1 (h = " + std::to_string(config.h) + ")");
    }
    if (!(config.position_tolerance_m > 0.0)) {
        errors.push_back("indiveri.position_tolerance_m must be > 0");
    }
    if (!(config.yaw_tolerance_rad > 0.0 && config.yaw_tolerance_rad < std::numbers::pi)) {
        errors.push_back("indiveri.yaw_tolerance_rad must be in (0, pi)");
    }
    if (!(config.min_speed_mps >= 0.0)) errors.push_back("indiveri.min_speed_mps must be >= 0");
    if (!(config.align_gain_1ps > 0.0)) errors.push_back("indiveri.align_gain_1ps must be > 0");
    return errors;
}

PolarError ToPolar(const geometry::Pose2& T_goal_robot) {
    PolarError err;
    const double x = T_goal_robot.x_m;
    const double y = T_goal_robot.y_m;
    err.e_m = std::hypot(x, y);
    // atan2 returns -pi for (-0, negative): wrap so that theta and alpha live in (-pi, pi].
    err.theta_rad = geometry::WrapToPi(std::atan2(-y, -x));
    err.phi_rad = geometry::WrapToPi(T_goal_robot.yaw_rad);
    err.alpha_rad = geometry::WrapToPi(err.theta_rad - err.phi_rad);
    return err;
}

double SinOverX(double x) {
    // Below 1e-4 the series 1 - x^2/6 + x^4/120 is exact in double precision.
    if (std::abs(x) < 1e-4) {
        const double x2 = x * x;
        return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0);
    }
    return std::sin(x) / x;
}

IndiveriOutput ComputeIndiveri(const IndiveriConfig& config, const geometry::Pose2& T_goal_robot) {
    IndiveriOutput out;
    out.error = ToPolar(T_goal_robot);
    const PolarError& err = out.error;
    if (err.e_m <= config.position_tolerance_m) {
        if (std::abs(err.phi_rad) <= config.yaw_tolerance_rad) {
            out.mode = ControlMode::kReached;
            return out;
        }
        out.mode = ControlMode::kAlign;
        out.omega_radps = -config.align_gain_1ps * err.phi_rad;
        return out;
    }
    out.mode = ControlMode::kTrack;
    const double a = err.alpha_rad;
    // u = gamma e (Indiveri), floored by min_speed: c depends on the pose only, so any positive
    // u traces the same path; the floor only makes the exponential approach end in finite time.
    out.u_mps = std::max(config.gamma_1ps * err.e_m, config.min_speed_mps);
    out.curvature_1pm =
        (std::sin(a) + config.h * err.theta_rad * SinOverX(a) + config.beta * a) / err.e_m;
    out.omega_radps = out.u_mps * out.curvature_1pm;
    return out;
}

}  // namespace ariadne::control
