#include "mission/ManeuverCheck.hpp"

#include <algorithm>
#include <utility>

namespace ariadne::mission {

ManeuverCheck::ManeuverCheck(std::shared_ptr<const control::CollisionScene> scene,
                             const control::RolloutConfig& rollout,
                             const control::ManeuverConfig& maneuver)
    : scene_(std::move(scene)), rollout_(rollout), maneuver_(maneuver),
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
    if (m.collision_free) {
        control::DriftState& kept = (*drift_at_)[{to.x_m, to.y_m, to.yaw_rad}];
        kept.margin_m = std::max(kept.margin_m, m.drift.margin_m);
        kept.heading_rad = std::max(kept.heading_rad, m.drift.heading_rad);
        kept.distance_m = std::max(kept.distance_m, m.drift.distance_m);
    }
    return m;
}

planning::ReachabilityCheck ManeuverCheck::AsReachability() const {
    return [check = *this](const geometry::Pose2& from, const geometry::Pose2& to) {
        const control::Maneuver m = check.Plan(from, to);
        return planning::Reachability{m.collision_free, m.reason, m.path_length_m,
                                      m.total_rotation_rad};
    };
}

}  // namespace ariadne::mission
