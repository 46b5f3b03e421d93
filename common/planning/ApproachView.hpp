#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"
#include "planning/PlanResult.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/Reachability.hpp"
#include "planning/SliceModel.hpp"

namespace ariadne::planning {

/// Distance from p to the nearest of points (map frame), m; +inf when there are none.
double DistanceToNearest(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points);

/// An approach view (beyond the paper; config.approach): called when the slice has no reachable
/// view within config.max_view_step_m of the scan positions that sees unseen edges, but some
/// candidates beyond that limit do (status kBeyondStepLimit). They are taken as targets, best
/// bound score first; each is routed to over the slice's free space (RouteField) and positions
/// along its route are tried from the farthest one back: a position must lie at least
/// approach.min_progress_m along the route, within the step limit of some scan, with room for
/// the robot (as a drawn candidate), and see enough seen edges to register
/// (min_overlap_fraction). Its heading looks along the route (the fan ahead, where the unknown
/// lies) when that fan overlaps enough, else the best overlapping half turn. Each leg of the
/// route to it is checked with `check`. The first position that passes is appended to
/// plan.candidates as kChosen with approach = true, and plan.chosen, plan.waypoints_m and
/// plan.approach_target are set; false (plan.reason extended by why) when none passes.
/// With min_target_score (approach.compete_with_views: the score of the reachable view chosen),
/// a target counts only if its own score along its route, V exp(-c1 d) exp(-c2 rotation) with
/// d and the rotation those of the routed polyline, is higher.
bool PlanApproachView(SlicePlan& plan, SliceModel& model,
                      const std::vector<geometry::OrientedBox>& obstacles,
                      const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                      const ReachabilityCheck& check,
                      const std::vector<Eigen::Vector2d>& scan_positions_m,
                      std::optional<double> min_target_score = std::nullopt);

}  // namespace ariadne::planning
