#pragma once

#include "geometry/Pose2.hpp"
#include "mission/Explorer.hpp"

namespace ariadne::mission {

/// Drives at most about max_route_m before the next scan: the goals after the first waypoint at
/// which the straight distance through the goals from T_map_robot reaches max_route_m are
/// dropped (the next scan is taken there and registration corrects the odometry drift; the
/// planner may choose the same view again). A lone goal is kept whatever its distance;
/// max_route_m <= 0 keeps every route. Returns whether it cut.
bool CutRoute(const geometry::Pose2& T_map_robot, double max_route_m, ViewChoice* choice);

}  // namespace ariadne::mission
