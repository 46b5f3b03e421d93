#include "control/Footprint.hpp"

#include <cmath>

namespace ariadne::control {

std::vector<std::string> Validate(const RobotFootprint& footprint) {
    std::vector<std::string> errors;
    if (!(footprint.length_m > 0.0)) errors.push_back("footprint.length_m must be > 0");
    if (!(footprint.width_m > 0.0)) errors.push_back("footprint.width_m must be > 0");
    if (!(footprint.height_m > 0.0)) errors.push_back("footprint.height_m must be > 0");
    if (!std::isfinite(footprint.offset_x_m) || !std::isfinite(footprint.offset_y_m)) {
        errors.push_back("footprint.offset_x_m/offset_y_m must be finite");
    }
    return errors;
}

geometry::OrientedBox FootprintBox(const RobotFootprint& footprint,
                                   const geometry::Pose2& T_world_robot, double inflation_m) {
    geometry::OrientedBox box;
    box.center_xy = geometry::TransformPoint(
        T_world_robot, Eigen::Vector2d(footprint.offset_x_m, footprint.offset_y_m));
    box.half_extent = Eigen::Vector2d(0.5 * footprint.length_m + inflation_m,
                                      0.5 * footprint.width_m + inflation_m);
    box.yaw_rad = T_world_robot.yaw_rad;
    box.z_min_m = 0.0;
    box.z_max_m = footprint.height_m;
    return box;
}

double CornerRadius(const RobotFootprint& footprint, double inflation_m) {
    const double hx = 0.5 * footprint.length_m + inflation_m;
    const double hy = 0.5 * footprint.width_m + inflation_m;
    return std::hypot(std::abs(footprint.offset_x_m) + hx, std::abs(footprint.offset_y_m) + hy);
}

}  // namespace ariadne::control
