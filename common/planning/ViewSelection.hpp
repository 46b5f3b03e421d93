#pragma once

#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"
#include "planning/PlanResult.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/Reachability.hpp"
#include "planning/SliceModel.hpp"

namespace ariadne::planning {

/// Picks the best reachable view among plan.candidates still kNotChecked (rated, free, with
/// enough gain and overlap, bound_score set) and marks what became of each.
///
/// Candidates are tried in order of score (paper, section 3), lazily: the bound score (straight
/// distance, |theta - theta_r|) is an upper bound of the real one, so a candidate is checked only
/// when its bound beats every real score found so far; a checked candidate gets its real score
/// (the check's path length and total rotation) and goes back into the queue; the first
/// candidate whose real score tops the queue wins. With direct paths reported as straight lines
/// this is exactly the paper's "first collision-free candidate in score order". When the direct
/// trajectory is not collision-free, the candidate is routed through waypoints over the free
/// polygon (RouteField, built on first need) and each leg is checked (beyond the paper).
/// Sets plan.chosen, plan.waypoints_m, plan.reachability_checks, plan.budget_exhausted and the
/// status; without a check (empty function) every view is taken as directly reachable.
void SelectView(SlicePlan& plan, const SliceModel& model,
                const std::vector<geometry::OrientedBox>& obstacles,
                const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                const ReachabilityCheck& check);

}  // namespace ariadne::planning
