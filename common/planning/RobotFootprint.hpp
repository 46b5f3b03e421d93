#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/PlanningConfig.hpp"

namespace ariadne::planning {

/// The robot's footprint at T_map_robot, grown by the clearance margin on every side, as a box
/// in the map frame from the floor to the robot's height.
geometry::OrientedBox FootprintAt(const geometry::Pose2& T_map_robot,
                                  const RobotShapeConfig& robot);

/// Radius around the robot's origin that its inflated footprint covers at every heading, m: no
/// heading fits where an obstacle is nearer than this.
double InscribedClearance(const RobotShapeConfig& robot);

/// Radius around the robot's origin that its inflated footprint sweeps when turning on the spot, m.
double CircumscribedClearance(const RobotShapeConfig& robot);

/// Distance from p to the box's footprint in the plane (0 inside), m.
double DistanceToFootprint(const geometry::OrientedBox& box, const Eigen::Vector2d& p);

/// What a footprint at a pose collides with.
enum class FootprintHit { kNone, kEdge, kBox };

/// Checks the inflated footprint at T_map_robot against the map's edges and the obstacle boxes.
FootprintHit CheckFootprint(const geometry::Pose2& T_map_robot, const RobotShapeConfig& robot,
                            const EdgeGrid& grid, const std::vector<geometry::OrientedBox>& boxes);

/// True when a disc of radius_m around p is free of edges and boxes and p lies inside the map.
bool DiscIsFree(const Eigen::Vector2d& p, double radius_m, const EdgeGrid& grid,
                const std::vector<geometry::OrientedBox>& boxes);

}  // namespace ariadne::planning
