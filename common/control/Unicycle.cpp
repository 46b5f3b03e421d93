#include "control/Unicycle.hpp"

#include <cmath>

#include "control/IndiveriController.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {

geometry::Pose2 MoveAlongArc(const geometry::Pose2& T_world_robot, double ds_m, double dyaw_rad) {
    // The chord of an arc of length ds turning by dyaw has length ds * sin(dyaw/2)/(dyaw/2) and
    // points along the mean heading; SinOverX keeps this exact and smooth at dyaw -> 0.
    const double half = 0.5 * dyaw_rad;
    const double chord_m = ds_m * SinOverX(half);
    const double heading = T_world_robot.yaw_rad + half;
    return {T_world_robot.x_m + chord_m * std::cos(heading),
            T_world_robot.y_m + chord_m * std::sin(heading),
            geometry::WrapToPi(T_world_robot.yaw_rad + dyaw_rad)};
}

geometry::Pose2 IntegrateUnicycle(const geometry::Pose2& T_world_robot, double v_mps,
                                  double omega_radps, double dt_s) {
    return MoveAlongArc(T_world_robot, v_mps * dt_s, omega_radps * dt_s);
}

}  // namespace ariadne::control
