#pragma once

#include <functional>
#include <limits>
#include <string>

#include "geometry/Pose2.hpp"

namespace ariadne::planning {

/// The answer of a trajectory check from one pose to another (map frame).
struct Reachability {
    bool collision_free = false;  ///< a collision-free trajectory exists
    std::string reason;           ///< why not, when not (e.g. "table top 'desk' at 0.72 m")
    /// Length of the path the robot would really drive, m; NaN when the check does not know it
    /// (the planner then uses the straight-line length).
    double path_length_m = std::numeric_limits<double>::quiet_NaN();
    /// Total absolute heading change along that path, rad; NaN when unknown (the planner then
    /// uses turn-drive-turn along the straight line).
    double rotation_rad = std::numeric_limits<double>::quiet_NaN();
};

/// The injected trajectory check, e.g. the motion module's rollout with its collision check
/// against the 3D boxes. Called with poses in the map frame; must not keep references.
/// An empty function means "not checked": every view counts as directly reachable.
using ReachabilityCheck =
    std::function<Reachability(const geometry::Pose2& from, const geometry::Pose2& to)>;

}  // namespace ariadne::planning
