#pragma once

#include <string>
#include <vector>

#include "geometry/Angles.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// Gains and stop rule of Indiveri's closed-loop, time-invariant, globally stable controller
/// (G. Indiveri, "Kinematic time-invariant control of a 2D nonholonomic vehicle", CDC 1999).
struct IndiveriConfig {
    double gamma_1ps = 1.0;              ///< speed gain: u = gamma e, 1/s, > 0
    double h = 2.0;                      ///< weight of theta in the Lyapunov function, > 1
    double beta = 2.9;                   ///< damping of alpha, 2 < beta < h + 1
    double position_tolerance_m = 0.01;  ///< e at or below this ends the approach, m
    double yaw_tolerance_rad =
        geometry::DegToRad(0.5);  ///< heading error accepted at the goal, rad
    double min_speed_mps = 0.05;  ///< floor on u while e > tolerance (finite drive time), m/s
    double align_gain_1ps = 1.5;  ///< in-place final alignment omega = -k yaw error, 1/s
};

/// Empty when the gains satisfy Indiveri's conditions; otherwise one message per bad field.
std::vector<std::string> Validate(const IndiveriConfig& config);

/// The robot's pose relative to the goal in Indiveri's polar coordinates. The goal frame has its
/// origin at the goal and its x axis along the desired final heading.
struct PolarError {
    double e_m = 0.0;        ///< distance robot-goal, e = sqrt(x^2 + y^2), m
    double theta_rad = 0.0;  ///< direction robot->goal in the goal frame, atan2(-y, -x), (-pi, pi]
    double alpha_rad = 0.0;  ///< that direction seen from the robot, theta - phi, (-pi, pi]
    double phi_rad = 0.0;    ///< heading error: robot yaw in the goal frame, (-pi, pi]
};

/// Polar error of the robot pose T_goal_robot (robot in the goal frame).
PolarError ToPolar(const geometry::Pose2& T_goal_robot);

/// sin(x) / x, exact to double precision including x -> 0 (Taylor series there).
double SinOverX(double x);

/// What the law asks for: follow the path, turn in place to the final heading, or stand.
enum class ControlMode { kTrack, kAlign, kReached };

/// Unsaturated output of the law for one pose.
struct IndiveriOutput {
    ControlMode mode = ControlMode::kReached;
    double u_mps = 0.0;          ///< forward speed, >= 0 always (forward only), m/s
    double curvature_1pm = 0.0;  ///< path curvature c = omega / u (kTrack only), 1/m
    double omega_radps = 0.0;    ///< yaw rate, u c in kTrack, -k phi in kAlign, rad/s
    PolarError error;
};

/// Indiveri's law at the pose T_goal_robot: u = gamma e and
/// c = sin(a)/e + h theta sin(a)/(e a) + beta a / e, omega = u c (kTrack). Within
/// position_tolerance_m the law is singular (theta undefined at e = 0): the robot then turns in
/// place until the heading is within yaw_tolerance_rad (kAlign), then stands (kReached).
IndiveriOutput ComputeIndiveri(const IndiveriConfig& config, const geometry::Pose2& T_goal_robot);

}  // namespace ariadne::control
