#pragma once

#include <functional>

#include "geometry/Pose2.hpp"
#include "mission/Explorer.hpp"
#include "mission/RouteCutConfig.hpp"

namespace ariadne::mission {

/// Whether the drive from one pose to the next is free (the mission's check of one leg).
using LegCheck = std::function<bool(const geometry::Pose2& from, const geometry::Pose2& to)>;

/// Cuts the route at max_route_m along the straight lines through the goals from T_map_robot:
/// the new last goal lies there on its leg, heading along it, when `check` finds the drive to it
/// from the leg's start free; otherwise the route is cut at the end of that leg if it is a
/// waypoint, and kept whole if it is the view. The next scan is taken there and registration
/// corrects the odometry drift; the planner may choose the same view again. Returns whether
/// it cut.
bool CutRoute(const geometry::Pose2& T_map_robot, const RouteCutConfig& config,
              const LegCheck& check, ViewChoice* choice);

}  // namespace ariadne::mission
