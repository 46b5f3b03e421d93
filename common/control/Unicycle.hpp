#pragma once

#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// Moves a pose along a circular arc (exact unicycle kinematics for constant speeds): the robot
/// travels ds_m along its heading while turning by dyaw_rad. Pose in any fixed frame; ds_m may be
/// negative (wheel slip can push the body backwards), the yaw of the result is wrapped to (-pi,
/// pi].
geometry::Pose2 MoveAlongArc(const geometry::Pose2& T_world_robot, double ds_m, double dyaw_rad);

/// Exact unicycle step: constant forward speed v_mps and yaw rate omega_radps held for dt_s.
geometry::Pose2 IntegrateUnicycle(const geometry::Pose2& T_world_robot, double v_mps,
                                  double omega_radps, double dt_s);

}  // namespace ariadne::control
