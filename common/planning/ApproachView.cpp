#include "planning/ApproachView.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "geometry/Angles.hpp"
#include "planning/Format.hpp"
#include "planning/RobotFootprint.hpp"
#include "planning/Router.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

// A position on a route: the polyline robot, waypoints... at arc length arc_m.
struct RoutePoint {
    Eigen::Vector2d p_m;
    double arc_m = 0.0;
    std::size_t segment = 0;  // the route's segment it lies on (0: robot -> first waypoint)
    double heading_rad = 0.0;
};

// Gaining candidates refused only for the step limit, best bound score first.
std::vector<std::size_t> Targets(SlicePlan& plan, const geometry::Pose2& robot,
                                 const PlanningConfig& config) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < plan.candidates.size(); ++i) {
        Candidate& c = plan.candidates[i];
        if (c.status != CandidateStatus::kBeyondStepLimit) continue;
        c.bound_score = BoundScore(c.gain_rays, robot, c.T_map_view, config.score);
        out.push_back(i);
    }
    std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) {
        return plan.candidates[a].bound_score > plan.candidates[b].bound_score;
    });
    if (out.size() > config.approach.max_targets) out.resize(config.approach.max_targets);
    return out;
}

class Approach {
  public:
    Approach(SlicePlan& plan, SliceModel& model,
             const std::vector<geometry::OrientedBox>& obstacles, const geometry::Pose2& robot,
             const PlanningConfig& config, const ReachabilityCheck& check,
             const std::vector<Eigen::Vector2d>& scans_m, std::optional<double> min_target_score)
        : plan_(plan),
          model_(model),
          obstacles_(obstacles),
          robot_(robot),
          config_(config),
          check_(check),
          scans_m_(scans_m),
          min_target_score_(min_target_score),
          min_overlap_(static_cast<int>(
              std::ceil(config.min_overlap_fraction * model.Rater().Fan().window_rays - 1e-9))) {}

    bool Run();

  private:
    std::vector<Eigen::Vector2d> RouteTo(const Eigen::Vector2d& goal_m);
    std::vector<RoutePoint> Positions(const std::vector<Eigen::Vector2d>& polyline) const;
    bool Admissible(const Eigen::Vector2d& p) const;
    bool Rate(const RoutePoint& at, Candidate& view);
    std::size_t Reach(const std::vector<Eigen::Vector2d>& legs, Candidate& view);
    bool TryTarget(std::size_t target);

    SlicePlan& plan_;
    SliceModel& model_;
    const std::vector<geometry::OrientedBox>& obstacles_;
    const geometry::Pose2& robot_;
    const PlanningConfig& config_;
    const ReachabilityCheck& check_;
    const std::vector<Eigen::Vector2d>& scans_m_;
    const std::optional<double> min_target_score_;
    const int min_overlap_;
    std::optional<RouteField> field_;
    std::size_t checks_ = 0;
    std::size_t no_route_ = 0, no_position_ = 0, unreachable_ = 0, outscored_ = 0;
    std::vector<Eigen::Vector2d> waypoints_;  // of the view found
    std::string first_no_route_;              // the router's reason for the first target
    std::string first_unreachable_;           // the check's reason for the first refusal
};

// The polyline robot -> goal: the router's waypoints, or the straight line without a router.
std::vector<Eigen::Vector2d> Approach::RouteTo(const Eigen::Vector2d& goal_m) {
    std::vector<Eigen::Vector2d> polyline{robot_.Translation()};
    if (!config_.router.enabled) {
        polyline.push_back(goal_m);
        return polyline;
    }
    if (!field_) {
        field_.emplace(model_.Slice().polygons, model_.Grid(), obstacles_, robot_.Translation(),
                       config_.robot, config_.router, std::nullopt, model_.ObstacleOutlines());
    }
    const Route route = field_->RouteTo(goal_m);
    if (!route.found) {
        if (first_no_route_.empty()) first_no_route_ = route.reason;
        return {};
    }
    polyline.insert(polyline.end(), route.waypoints_m.begin(), route.waypoints_m.end());
    return polyline;
}

// Positions every sample_step_m along the polyline from min_progress_m on, within the step limit.
std::vector<RoutePoint> Approach::Positions(const std::vector<Eigen::Vector2d>& polyline) const {
    std::vector<RoutePoint> out;
    double arc0 = 0.0;
    const double step = config_.approach.sample_step_m;
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const Eigen::Vector2d d = polyline[i + 1] - polyline[i];
        const double length = d.norm();
        if (length < 1e-9) continue;
        const double heading = std::atan2(d.y(), d.x());
        for (double s = std::ceil(arc0 / step) * step - arc0; s <= length; s += step) {
            const RoutePoint at{polyline[i] + (s / length) * d, arc0 + s, i, heading};
            if (at.arc_m >= config_.approach.min_progress_m &&
                DistanceToNearest(at.p_m, scans_m_) <= config_.max_view_step_m) {
                out.push_back(at);
            }
        }
        arc0 += length;
    }
    return out;
}

// As for a drawn candidate: inside the map, room for the robot (to turn, by default).
bool Approach::Admissible(const Eigen::Vector2d& p) const {
    const double radius = config_.view_needs_turning_room ? CircumscribedClearance(config_.robot)
                                                          : InscribedClearance(config_.robot);
    if (!model_.Grid().Contains(p) || model_.Grid().AnyEdgeWithin(p, radius)) return false;
    return std::none_of(obstacles_.begin(), obstacles_.end(),
                        [&](const auto& box) { return DistanceToFootprint(box, p) < radius; });
}

// The fan looking along the route if it overlaps enough, else the best overlapping half turn.
bool Approach::Rate(const RoutePoint& at, Candidate& view) {
    ViewRater& rater = model_.Rater();
    const RayFan& fan = rater.Fan();
    const double start = geometry::WrapToPi(at.heading_rad - 0.5 * std::numbers::pi);
    int k = static_cast<int>(std::lround(start / fan.step_rad));
    k = ((k % fan.num_rays) + fan.num_rays) % fan.num_rays;
    ViewRating rating = rater.RateWindow(at.p_m, k);
    rating.window_start = k;
    rating.heading_rad = geometry::WrapToPi(k * fan.step_rad + 0.5 * std::numbers::pi);
    if (rating.overlap_rays < min_overlap_) rating = rater.Rate(at.p_m, min_overlap_);
    if (rating.overlap_rays < min_overlap_) return false;
    view.T_map_view = {at.p_m.x(), at.p_m.y(), rating.heading_rad};
    view.gain_rays = rating.gain_rays;
    view.overlap_rays = rating.overlap_rays;
    view.window_start = rating.window_start;
    return CheckFootprint(view.T_map_view, config_.robot, model_.Grid(), obstacles_) ==
           FootprintHit::kNone;
}

// Checks each leg (waypoints head to the next one, the last leg ends at the view's heading).
// Returns 0 when every leg is free, else the 1-based index of the first that is not.
std::size_t Approach::Reach(const std::vector<Eigen::Vector2d>& legs, Candidate& view) {
    double length = 0.0, rotation = 0.0;
    geometry::Pose2 from = robot_;
    for (std::size_t i = 0; i < legs.size(); ++i) {
        geometry::Pose2 to = view.T_map_view;
        if (i + 1 < legs.size()) {
            const Eigen::Vector2d d = legs[i + 1] - legs[i];
            to = {legs[i].x(), legs[i].y(), std::atan2(d.y(), d.x())};
        }
        Reachability leg;
        if (check_) {
            if (checks_ >= config_.approach.max_checks) return i + 1;
            ++checks_;
            ++plan_.reachability_checks;
            leg = check_(from, to);
            if (!leg.collision_free) {
                if (first_unreachable_.empty()) {
                    first_unreachable_ = "leg " + std::to_string(i + 1) + "/" +
                                         std::to_string(legs.size()) + ": " +
                                         (leg.reason.empty() ? "collision" : leg.reason);
                }
                return i + 1;
            }
        }
        length +=
            std::isfinite(leg.path_length_m) ? leg.path_length_m : PolylineLength(from, {}, to);
        rotation += std::isfinite(leg.rotation_rad) ? leg.rotation_rad
                                                    : TurnDriveTurnRotation(from, {}, to);
        from = to;
    }
    view.path_length_m =
        std::max(length, (view.T_map_view.Translation() - robot_.Translation()).norm());
    view.rotation_rad =
        std::max(rotation, std::abs(geometry::AngleDiff(view.T_map_view.yaw_rad, robot_.yaw_rad)));
    view.score = Score(view.gain_rays, view.path_length_m, view.rotation_rad, config_.score);
    view.routed = legs.size() > 1;
    return 0;
}

bool Approach::TryTarget(std::size_t target) {
    const std::vector<Eigen::Vector2d> polyline =
        RouteTo(plan_.candidates[target].T_map_view.Translation());
    if (polyline.size() < 2) {
        ++no_route_;
        return false;
    }
    if (min_target_score_) {  // the target's score along its route must beat the chosen view's
        const Candidate& t = plan_.candidates[target];
        const std::vector<Eigen::Vector2d> via(polyline.begin() + 1, polyline.end() - 1);
        const double score = Score(t.gain_rays, PolylineLength(robot_, via, t.T_map_view),
                                   TurnDriveTurnRotation(robot_, via, t.T_map_view),
                                   config_.score);
        if (!(score > *min_target_score_)) {
            ++outscored_;
            return false;
        }
    }
    const std::vector<RoutePoint> positions = Positions(polyline);
    std::size_t tried = 0;
    // A position on segment s is reached through the route's waypoints 1..s, each heading to
    // the next, then itself: legs 1..s are the same for every position from segment s on. When
    // leg k <= s is not free, no position on segments k and beyond can be reached, so the search
    // goes on before waypoint k (in front of a door the drift margin does not let it pass, the
    // robot scans, and registration resets the drift).
    std::size_t below_segment = polyline.size();
    for (auto at = positions.rbegin();
         at != positions.rend() && tried < config_.approach.max_views_per_target; ++at) {
        if (at->segment >= below_segment || !Admissible(at->p_m)) continue;
        Candidate view;
        if (!Rate(*at, view)) continue;
        ++tried;
        std::vector<Eigen::Vector2d> legs(polyline.begin() + 1,
                                          polyline.begin() + static_cast<long>(at->segment) + 1);
        legs.push_back(at->p_m);
        const std::size_t failed = Reach(legs, view);
        if (failed > 0 && failed <= at->segment) below_segment = failed;
        if (failed > 0) continue;
        view.approach = true;
        view.status = CandidateStatus::kChosen;
        view.reason = "approach view " + FormatNumber(at->arc_m) + " m along the route to " +
                      "candidate " + std::to_string(target) +
                      " (V = " + std::to_string(plan_.candidates[target].gain_rays) +
                      "), which lies beyond the step limit";
        waypoints_ = std::move(legs);
        plan_.candidates.push_back(std::move(view));
        return true;
    }
    ++(tried == 0 ? no_position_ : unreachable_);
    return false;
}

bool Approach::Run() {
    std::vector<std::size_t> targets = Targets(plan_, robot_, config_);
    if (min_target_score_) {  // a bound below the chosen view's score cannot beat it
        std::erase_if(targets, [&](std::size_t t) {
            return !(plan_.candidates[t].bound_score > *min_target_score_);
        });
    }
    for (const std::size_t target : targets) {
        if (!TryTarget(target)) continue;
        plan_.chosen = plan_.candidates.size() - 1;
        plan_.approach_target = target;
        plan_.waypoints_m = waypoints_;
        plan_.candidates[target].reason += "; target of the approach view";
        return true;
    }
    plan_.reason +=
        "; approach: " + std::to_string(targets.size()) + " views beyond the step limit tried, " +
        std::to_string(no_route_) + " without route" +
        (min_target_score_ ? ", " + std::to_string(outscored_) + " outscored along their route"
                           : std::string()) +
        (first_no_route_.empty() ? "" : " (" + first_no_route_ + ")") + ", " +
        std::to_string(no_position_) + " without a registrable position on the way, " +
        std::to_string(unreachable_) + " not reachable (" + std::to_string(checks_) + " checks" +
        (first_unreachable_.empty() ? "" : "; first: " + first_unreachable_) + ")";
    return false;
}

}  // namespace

double DistanceToNearest(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points) {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& q : points) best = std::min(best, (p - q).norm());
    return best;
}

bool PlanApproachView(SlicePlan& plan, SliceModel& model,
                      const std::vector<geometry::OrientedBox>& obstacles,
                      const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                      const ReachabilityCheck& check,
                      const std::vector<Eigen::Vector2d>& scan_positions_m,
                      std::optional<double> min_target_score) {
    if (!config.approach.enabled || scan_positions_m.empty()) return false;
    return Approach(plan, model, obstacles, T_map_robot, config, check, scan_positions_m,
                    min_target_score)
        .Run();
}

}  // namespace ariadne::planning
