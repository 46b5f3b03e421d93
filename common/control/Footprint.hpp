#pragma once

#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// The robot's body as a box: ARIADNE is 0.8 m long, 0.6 m wide and 0.9 m high. The box's centre
/// sits at (offset_x_m, offset_y_m) in the robot frame (origin under the axle midpoint).
struct RobotFootprint {
    double length_m = 0.8;    ///< along the robot's x axis, m
    double width_m = 0.6;     ///< along the robot's y axis, m
    double height_m = 0.9;    ///< from the floor, m
    double offset_x_m = 0.0;  ///< box centre ahead of the robot origin, m
    double offset_y_m = 0.0;  ///< box centre left of the robot origin, m
};

/// Empty when the footprint is usable; otherwise one message per bad field.
std::vector<std::string> Validate(const RobotFootprint& footprint);

/// The robot's body at pose T_world_robot as a box in the world frame, z from 0 to height_m,
/// grown by inflation_m on every side in the plane.
geometry::OrientedBox FootprintBox(const RobotFootprint& footprint,
                                   const geometry::Pose2& T_world_robot, double inflation_m = 0.0);

/// Largest distance from the robot origin to a corner of the footprint grown by inflation_m, m:
/// a rotation by dyaw moves no point of the body farther than this times |dyaw|.
double CornerRadius(const RobotFootprint& footprint, double inflation_m = 0.0);

}  // namespace ariadne::control
