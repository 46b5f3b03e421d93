#include "control/Maneuver.hpp"

#include <cmath>

namespace ariadne::control {

namespace {

/// The goals in a row from `from`, each rolled out from the previous one's planned pose.
Maneuver RollOut(const RolloutConfig& rollout, const CollisionScene& scene,
                 const geometry::Pose2& from, std::vector<geometry::Pose2> goals,
                 DriveDirection direction, int turns, const DriftState& drift) {
    Maneuver m;
    m.turns = turns;
    m.drift = drift;
    geometry::Pose2 at = from;
    for (std::size_t i = 0; i < goals.size(); ++i) {
        const RolloutResult r = Rollout(rollout, scene, at, goals[i], direction, m.drift);
        m.drift = r.drift;
        m.path_length_m += r.path_length_m;
        m.total_rotation_rad += r.total_rotation_rad;
        if (!r.collision_free) {
            m.reason = goals.size() == 1 ? r.reason
                                         : "goal " + std::to_string(i + 1) + "/" +
                                               std::to_string(goals.size()) + ": " + r.reason;
            return m;
        }
        at = goals[i];
    }
    m.collision_free = true;
    m.goals = std::move(goals);
    return m;
}

}  // namespace

std::vector<std::string> Validate(const ManeuverConfig& config) {
    std::vector<std::string> errors;
    if (!std::isfinite(config.min_turn_rad) || config.min_turn_rad < 0.0) {
        errors.push_back("maneuver.min_turn_rad must be finite and >= 0 (got " +
                         std::to_string(config.min_turn_rad) + ")");
    }
    return errors;
}

Maneuver PlanManeuver(const RolloutConfig& rollout, const ManeuverConfig& config,
                      const CollisionScene& scene, const geometry::Pose2& T_map_from,
                      const geometry::Pose2& T_map_to, DriveDirection direction,
                      const DriftState& drift) {
    Maneuver direct = RollOut(rollout, scene, T_map_from, {T_map_to}, direction, 0, drift);
    if (direct.collision_free || direction == DriveDirection::kReverse ||
        (!config.turn_first && !config.turn_last)) {
        return direct;
    }
    const Eigen::Vector2d leg = T_map_to.Translation() - T_map_from.Translation();
    // Too short a leg has no bearing to face: the law turns in place there already.
    if (leg.norm() <= rollout.controller.law.position_tolerance_m) return direct;
    const double bearing = std::atan2(leg.y(), leg.x());
    const bool turn_at_start =
        config.turn_first &&
        std::abs(geometry::AngleDiff(bearing, T_map_from.yaw_rad)) > config.min_turn_rad;
    const bool turn_at_end =
        std::abs(geometry::AngleDiff(T_map_to.yaw_rad, bearing)) > config.min_turn_rad;
    const geometry::Pose2 facing{T_map_from.x_m, T_map_from.y_m, bearing};
    const geometry::Pose2 arrived{T_map_to.x_m, T_map_to.y_m, bearing};
    std::string tried;
    if (turn_at_start) {
        Maneuver m = RollOut(rollout, scene, T_map_from, {facing, T_map_to}, direction, 1, drift);
        if (m.collision_free) return m;
        tried = "; turning first: " + m.reason;
    }
    if (config.turn_last && turn_at_end) {
        std::vector<geometry::Pose2> goals;
        if (turn_at_start) goals.push_back(facing);
        goals.push_back(arrived);
        goals.push_back(T_map_to);
        const int turns = turn_at_start ? 2 : 1;
        Maneuver m = RollOut(rollout, scene, T_map_from, std::move(goals), direction, turns, drift);
        if (m.collision_free) return m;
        tried += "; turning on the spot at both ends: " + m.reason;
    }
    direct.reason += tried;
    return direct;
}

}  // namespace ariadne::control
