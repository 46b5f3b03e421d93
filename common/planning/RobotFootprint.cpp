#include "planning/RobotFootprint.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::planning {

geometry::OrientedBox FootprintAt(const geometry::Pose2& T_map_robot,
                                  const RobotShapeConfig& robot) {
    geometry::OrientedBox box;
    const Eigen::Vector2d forward(std::cos(T_map_robot.yaw_rad), std::sin(T_map_robot.yaw_rad));
    box.center_xy = T_map_robot.Translation() + robot.center_offset_x_m * forward;
    box.half_extent = {0.5 * robot.length_m + robot.clearance_margin_m,
                       0.5 * robot.width_m + robot.clearance_margin_m};
    box.yaw_rad = T_map_robot.yaw_rad;
    box.z_min_m = 0.0;
    box.z_max_m = robot.height_m;
    return box;
}

double InscribedClearance(const RobotShapeConfig& robot) {
    const double half_min = 0.5 * std::min(robot.length_m, robot.width_m);
    return std::max(0.0, half_min - std::abs(robot.center_offset_x_m)) + robot.clearance_margin_m;
}

double CircumscribedClearance(const RobotShapeConfig& robot) {
    const double half_x = 0.5 * robot.length_m + robot.clearance_margin_m;
    const double half_y = 0.5 * robot.width_m + robot.clearance_margin_m;
    return std::hypot(half_x + std::abs(robot.center_offset_x_m), half_y);
}

double DistanceToFootprint(const geometry::OrientedBox& box, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - box.center_xy;
    const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    return (local.cwiseAbs() - box.half_extent).cwiseMax(0.0).norm();
}

FootprintHit CheckFootprint(const geometry::Pose2& T_map_robot, const RobotShapeConfig& robot,
                            const EdgeGrid& grid, const std::vector<geometry::OrientedBox>& boxes) {
    const geometry::OrientedBox footprint = FootprintAt(T_map_robot, robot);
    for (const auto& box : boxes) {
        if (geometry::FootprintsOverlap(footprint, box)) return FootprintHit::kBox;
    }
    return grid.AnyEdgeIntersects(footprint) ? FootprintHit::kEdge : FootprintHit::kNone;
}

bool DiscIsFree(const Eigen::Vector2d& p, double radius_m, const EdgeGrid& grid,
                const std::vector<geometry::OrientedBox>& boxes) {
    for (const auto& box : boxes) {
        if (DistanceToFootprint(box, p) < radius_m) return false;
    }
    return !grid.AnyEdgeWithin(p, radius_m) && grid.Contains(p);
}

}  // namespace ariadne::planning
