#include "planning/ViewSelection.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <queue>

#include "geometry/Angles.hpp"
#include "planning/Format.hpp"
#include "planning/Router.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

struct Entry {
    double key;         // bound score, or the real score once checked
    bool exact;         // key is the real score
    std::size_t index;  // into plan.candidates
};

// Highest key first; on equal keys a checked entry, then the earlier drawn candidate.
struct Lower {
    bool operator()(const Entry& a, const Entry& b) const {
        if (a.key != b.key) return a.key < b.key;
        if (a.exact != b.exact) return !a.exact;
        return a.index > b.index;
    }
};

enum class Outcome { kReachable, kUnreachable, kBudget };

class Selector {
  public:
    Selector(SlicePlan& plan, const SliceModel& model,
             const std::vector<geometry::OrientedBox>& obstacles, const geometry::Pose2& robot,
             const PlanningConfig& config, const ReachabilityCheck& check)
        : plan_(plan),
          model_(model),
          obstacles_(obstacles),
          robot_(robot),
          config_(config),
          check_(check) {}

    void Run();

  private:
    Outcome Evaluate(Candidate& c, std::size_t index);
    Outcome TryRoute(Candidate& c, std::size_t index, const std::string& direct_reason);
    planning::Route RouteTo(const Eigen::Vector2d& goal);
    bool BudgetLeft() const { return plan_.reachability_checks < config_.max_reachability_checks; }
    Reachability Check(const geometry::Pose2& from, const geometry::Pose2& to) {
        ++plan_.reachability_checks;
        return check_(from, to);
    }
    void SetRealScore(Candidate& c, double length_m, double rotation_rad);
    void MarkTheRest(std::priority_queue<Entry, std::vector<Entry>, Lower>& queue);

    SlicePlan& plan_;
    const SliceModel& model_;
    const std::vector<geometry::OrientedBox>& obstacles_;
    const geometry::Pose2& robot_;
    const PlanningConfig& config_;
    const ReachabilityCheck& check_;
    std::optional<RouteField> field_;
    bool full_window_ = false;  // field_ covers all the router may use
    std::map<std::size_t, std::vector<Eigen::Vector2d>> routes_;
};

// The check's numbers are floored at the straight-line ones so the bound stays a bound.
void Selector::SetRealScore(Candidate& c, double length_m, double rotation_rad) {
    const double straight = (c.T_map_view.Translation() - robot_.Translation()).norm();
    const double least_turn = std::abs(geometry::AngleDiff(c.T_map_view.yaw_rad, robot_.yaw_rad));
    c.path_length_m = std::max(length_m, straight);
    c.rotation_rad = std::max(rotation_rad, least_turn);
    c.score = Score(c.gain_rays, c.path_length_m, c.rotation_rad, config_.score);
}

Outcome Selector::Evaluate(Candidate& c, std::size_t index) {
    const geometry::Pose2& goal = c.T_map_view;
    routes_[index] = {goal.Translation()};
    if (!check_) {
        SetRealScore(c, PolylineLength(robot_, {}, goal), TurnDriveTurnRotation(robot_, {}, goal));
        return Outcome::kReachable;
    }
    const Reachability direct = Check(robot_, goal);
    if (direct.collision_free) {
        SetRealScore(c,
                     std::isfinite(direct.path_length_m) ? direct.path_length_m
                                                         : PolylineLength(robot_, {}, goal),
                     std::isfinite(direct.rotation_rad) ? direct.rotation_rad
                                                        : TurnDriveTurnRotation(robot_, {}, goal));
        return Outcome::kReachable;
    }
    const std::string reason = "direct: " + (direct.reason.empty() ? "collision" : direct.reason);
    if (!config_.router.enabled) {
        c.reason = reason;
        return Outcome::kUnreachable;
    }
    return TryRoute(c, index, reason);
}

// The raster grows with need: it covers the robot and the goal with a margin for detours, and
// only when no route is found there the whole window the router may use.
planning::Route Selector::RouteTo(const Eigen::Vector2d& goal) {
    const auto build = [&](const std::optional<Eigen::AlignedBox2d>& window) {
        field_.emplace(model_.Slice().polygons, model_.Grid(), obstacles_, robot_.Translation(),
                       config_.robot, config_.router, window, model_.ObstacleOutlines());
        full_window_ = !window;
    };
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(config_.router.window_margin_m);
    Eigen::AlignedBox2d needed(robot_.Translation().cwiseMin(goal) - margin,
                               robot_.Translation().cwiseMax(goal) + margin);
    if (!field_) {
        build(needed);
    } else if (!full_window_ && !field_->Window().contains(goal)) {
        build(needed.extend(field_->Window()));
    }
    planning::Route route = field_->RouteTo(goal);
    if (!route.found && !full_window_) {
        build(std::nullopt);
        route = field_->RouteTo(goal);
    }
    return route;
}

Outcome Selector::TryRoute(Candidate& c, std::size_t index, const std::string& direct_reason) {
    const planning::Route route = RouteTo(c.T_map_view.Translation());
    if (!route.found || route.waypoints_m.size() < 2) {
        c.reason = direct_reason +
                   "; route: " + (route.found ? "the only route is the direct line" : route.reason);
        return Outcome::kUnreachable;
    }
    double length = 0.0, rotation = 0.0;
    geometry::Pose2 from = robot_;
    const std::size_t legs = route.waypoints_m.size();
    for (std::size_t i = 0; i < legs; ++i) {
        geometry::Pose2 to = c.T_map_view;
        if (i + 1 < legs) {
            const Eigen::Vector2d next = route.waypoints_m[i + 1] - route.waypoints_m[i];
            to = {route.waypoints_m[i].x(), route.waypoints_m[i].y(),
                  std::atan2(next.y(), next.x())};
        }
        if (!BudgetLeft()) return Outcome::kBudget;
        const Reachability leg = Check(from, to);
        if (!leg.collision_free) {
            c.reason = direct_reason + "; route leg " + std::to_string(i + 1) + "/" +
                       std::to_string(legs) + ": " +
                       (leg.reason.empty() ? "collision" : leg.reason);
            return Outcome::kUnreachable;
        }
        length +=
            std::isfinite(leg.path_length_m) ? leg.path_length_m : PolylineLength(from, {}, to);
        rotation += std::isfinite(leg.rotation_rad) ? leg.rotation_rad
                                                    : TurnDriveTurnRotation(from, {}, to);
        from = to;
    }
    c.routed = true;
    routes_[index] = route.waypoints_m;
    SetRealScore(c, length, rotation);
    return Outcome::kReachable;
}

void Selector::Run() {
    std::priority_queue<Entry, std::vector<Entry>, Lower> queue;
    for (std::size_t i = 0; i < plan_.candidates.size(); ++i) {
        const Candidate& c = plan_.candidates[i];
        if (c.status == CandidateStatus::kNotChecked) queue.push({c.bound_score, false, i});
    }
    while (!queue.empty()) {
        const Entry top = queue.top();
        if (top.exact) {
            plan_.chosen = top.index;
            break;
        }
        if (check_ && !BudgetLeft()) {
            plan_.budget_exhausted = true;
            break;
        }
        queue.pop();
        Candidate& c = plan_.candidates[top.index];
        const Outcome outcome = Evaluate(c, top.index);
        if (outcome == Outcome::kReachable) {
            queue.push({c.score, true, top.index});
        } else if (outcome == Outcome::kUnreachable) {
            c.status = CandidateStatus::kUnreachable;
        } else {
            plan_.budget_exhausted = true;
            c.status = CandidateStatus::kCheckBudgetExhausted;
            c.reason = "the reachability check budget ran out while routing";
            break;
        }
    }
    MarkTheRest(queue);
}

void Selector::MarkTheRest(std::priority_queue<Entry, std::vector<Entry>, Lower>& queue) {
    std::vector<Entry> rest;
    for (; !queue.empty(); queue.pop()) rest.push_back(queue.top());
    if (!plan_.chosen) {  // the budget ran out: the best checked view so far, if any
        for (const Entry& e : rest) {
            if (e.exact) {
                plan_.chosen = e.index;
                break;
            }
        }
    }
    const double chosen_score = plan_.chosen ? plan_.candidates[*plan_.chosen].score : 0.0;
    for (const Entry& e : rest) {
        Candidate& c = plan_.candidates[e.index];
        if (plan_.chosen && e.index == *plan_.chosen) continue;
        if (e.exact) {
            c.status = CandidateStatus::kReachable;
            c.reason = "reachable, score " + FormatNumber(c.score) + " below the chosen " +
                       FormatNumber(chosen_score);
        } else if (plan_.budget_exhausted) {
            c.status = CandidateStatus::kCheckBudgetExhausted;
            c.reason = "not checked: the reachability check budget ran out";
        } else {
            c.status = CandidateStatus::kNotChecked;
            c.reason = "upper bound " + FormatNumber(c.bound_score) + " below the chosen score " +
                       FormatNumber(chosen_score);
        }
    }
    if (plan_.chosen) {
        Candidate& c = plan_.candidates[*plan_.chosen];
        c.status = CandidateStatus::kChosen;
        c.reason = plan_.budget_exhausted
                       ? "best reachable view found before the check budget ran out"
                       : "highest score among reachable views";
        plan_.waypoints_m = routes_[*plan_.chosen];
    }
}

}  // namespace

void SelectView(SlicePlan& plan, const SliceModel& model,
                const std::vector<geometry::OrientedBox>& obstacles,
                const geometry::Pose2& T_map_robot, const PlanningConfig& config,
                const ReachabilityCheck& check) {
    Selector(plan, model, obstacles, T_map_robot, config, check).Run();
}

}  // namespace ariadne::planning
