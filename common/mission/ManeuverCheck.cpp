#include "mission/ManeuverCheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace ariadne::mission {

std::vector<std::string> Validate(const StopOverConfig& config) {
    std::vector<std::string> errors;
    if (!(config.step_m > 0.0) || !std::isfinite(config.step_m)) {
        errors.push_back("stop_over.step_m must be finite and > 0");
    }
    if (!(config.min_first_leg_m >= 0.0) || !std::isfinite(config.min_first_leg_m)) {
        errors.push_back("stop_over.min_first_leg_m must be finite and >= 0");
    }

    return errors;
}

ManeuverCheck::ManeuverCheck(std::shared_ptr<const control::CollisionScene> scene,
                             const control::RolloutConfig& rollout,
                             const control::ManeuverConfig& maneuver,
                             const StopOverConfig& stop_over)
    : scene_(std::move(scene)), rollout_(rollout), maneuver_(maneuver), stop_over_(stop_over),
      drift_at_(std::make_shared<std::map<Key, control::DriftState>>()) {}

control::Maneuver ManeuverCheck::Plan(const geometry::Pose2& from,
                                      const geometry::Pose2& to) const {
    control::DriftState drift;
    if (const auto it = drift_at_->find({from.x_m, from.y_m, from.yaw_rad});
        it != drift_at_->end()) {
        drift = it->second;
    }
    control::Maneuver m = control::PlanManeuver(rollout_, maneuver_, *scene_, from, to,
                                                control::DriveDirection::kForward, drift);
    if (!m.collision_free && stop_over_.enabled) {
        if (auto stop = StopOver(from, to, drift)) {
            m = std::move(*stop);
        } else if (auto before = StopBefore(from, to, drift)) {
            m = std::move(*before);
        }
    }
    if (m.collision_free) {
        control::DriftState& kept = (*drift_at_)[{to.x_m, to.y_m, to.yaw_rad}];
        kept.margin_m = std::max(kept.margin_m, m.drift.margin_m);
        kept.heading_rad = std::max(kept.heading_rad, m.drift.heading_rad);
        kept.distance_m = std::max(kept.distance_m, m.drift.distance_m);
    }
    return m;
}

std::optional<control::Maneuver> ManeuverCheck::StopOver(const geometry::Pose2& from,
                                                         const geometry::Pose2& to,
                                                         const control::DriftState& drift) const {
    const Eigen::Vector2d a = from.Translation(), b = to.Translation();
    const double length = (b - a).norm();
    if (length < stop_over_.min_first_leg_m + stop_over_.step_m) return std::nullopt;
    // Free at all for a robot that knows where it is?
    control::RolloutConfig known = rollout_;
    known.drift_per_m = known.heading_drift_per_rad = known.heading_drift_per_m =
        known.heading_walk_per_sqrt_m = 0.0;
    if (!control::PlanManeuver(known, maneuver_, *scene_, from, to).collision_free) {
        return std::nullopt;
    }
    // The farthest stop the drive reaches free with the drift: bisection along the leg's line,
    // to step_m.
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    const auto stop_at = [&](double at_m) {
        const Eigen::Vector2d p = a + (at_m / length) * (b - a);
        return geometry::Pose2{p.x(), p.y(), heading};
    };
    const auto first_leg = [&](double at_m) {
        return control::PlanManeuver(rollout_, maneuver_, *scene_, from, stop_at(at_m),
                                     control::DriveDirection::kForward, drift);
    };
    double lo = stop_over_.min_first_leg_m, hi = length;
    if (!first_leg(lo).collision_free) return std::nullopt;
    while (hi - lo > stop_over_.step_m) {
        const double mid = 0.5 * (lo + hi);
        (first_leg(mid).collision_free ? lo : hi) = mid;
    }
    // A step short of there (the drift bound is all but used up at the farthest stop, so that
    // an odometry error beyond it would touch), and back in steps, the first stop whose rest is
    // free.
    for (double at_m = lo - stop_over_.step_m; at_m >= stop_over_.min_first_leg_m;
         at_m -= stop_over_.step_m) {
        const geometry::Pose2 stop = stop_at(at_m);
        control::Maneuver first = first_leg(at_m);
        if (!first.collision_free) continue;
        const control::Maneuver rest = control::PlanManeuver(rollout_, maneuver_, *scene_, stop, to);
        if (!rest.collision_free) continue;
        first.stop_over = true;
        first.path_length_m += rest.path_length_m;
        first.total_rotation_rad += rest.total_rotation_rad;
        first.turns += rest.turns;
        first.drift = rest.drift;
        char where[96];
        std::snprintf(where, sizeof where, "stops at (%.2f, %.2f) after %.1f m to re-localise",
                      stop.x_m, stop.y_m, at_m);
        first.reason = where;
        return first;
    }
    return std::nullopt;
}

std::optional<control::Maneuver> ManeuverCheck::StopBefore(const geometry::Pose2& from,
                                                           const geometry::Pose2& to,
                                                           const control::DriftState& drift) const {
    if (!stop_over_.before_a_leg || drift.distance_m < stop_over_.min_first_leg_m) {
        return std::nullopt;
    }
    control::Maneuver rest = control::PlanManeuver(rollout_, maneuver_, *scene_, from, to);
    if (!rest.collision_free) return std::nullopt;
    rest.goals.clear();  // the robot stays where the previous leg ended and scans
    rest.stop_over = true;
    char where[96];
    std::snprintf(where, sizeof where, "stops at (%.2f, %.2f) before the next leg to re-localise",
                  from.x_m, from.y_m);
    rest.reason = where;
    return rest;
}

planning::ReachabilityCheck ManeuverCheck::AsReachability() const {
    return [check = *this](const geometry::Pose2& from, const geometry::Pose2& to) {
        const control::Maneuver m = check.Plan(from, to);
        return planning::Reachability{m.collision_free, m.reason, m.path_length_m,
                                      m.total_rotation_rad};
    };
}

}  // namespace ariadne::mission
