#pragma once

#include <cstdint>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"
#include "planning/PlanResult.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/Reachability.hpp"
#include "planning/SliceModel.hpp"

namespace ariadne::planning {

/// The plan of one slice (paper, section 3): draws config.num_candidates positions uniformly
/// over the slice's free polygon (stream `seed`), leaves out those whose inflated footprint
/// would hit an edge or an obstacle box, rates the rest with the simulated laser (V(p), theta),
/// drops views below the gain threshold or with too little overlap for registration (too few
/// rays on seen edges, or farther than max_view_step_m from every scan position), and picks
/// the best reachable one (SelectView). Returns early, saying why, for an empty map, a robot
/// outside the slice, or a map with no unseen edge (termination).
SlicePlan PlanSlice(SliceModel& model, const std::vector<geometry::OrientedBox>& obstacles,
                    const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                    const ReachabilityCheck& check, std::uint64_t seed,
                    const std::vector<Eigen::Vector2d>& scan_positions_m = {});

}  // namespace ariadne::planning
