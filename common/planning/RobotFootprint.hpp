#pragma once

#include <Eigen/Core>
#include <optional>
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

/// The obstacle point nearest to a position: on a map edge or an obstacle box's outline.
struct NearestObstacle {
    double distance_m = 0.0;                            ///< from the position, m
    Eigen::Vector2d point_m = Eigen::Vector2d::Zero();  ///< map frame
};

/// The half-plane of points x with (x - origin_m) . normal <= 0 (normal need not be unit).
struct HalfPlane {
    Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
};

/// The point of a map edge or of an obstacle box's outline nearest to p within max_m, only
/// among points in `side` when given; nullopt when none is that close. A point inside a box
/// gets the nearest point of its outline.
std::optional<NearestObstacle> NearestObstacleWithin(
    const Eigen::Vector2d& p, double max_m, const EdgeGrid& grid,
    const std::vector<geometry::OrientedBox>& boxes,
    const std::optional<HalfPlane>& side = std::nullopt);

/// True when a disc of radius_m around p is free of edges and boxes and p lies inside the map.
bool DiscIsFree(const Eigen::Vector2d& p, double radius_m, const EdgeGrid& grid,
                const std::vector<geometry::OrientedBox>& boxes);

}  // namespace ariadne::planning
