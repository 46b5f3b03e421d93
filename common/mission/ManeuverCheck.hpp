#pragma once

#include <map>
#include <memory>
#include <tuple>

#include "control/CollisionScene.hpp"
#include "control/Maneuver.hpp"
#include "control/Rollout.hpp"
#include "geometry/Pose2.hpp"
#include "planning/Reachability.hpp"

namespace ariadne::mission {

/// The mission's check of one leg: a forward maneuver (control::PlanManeuver) on a fixed scene,
/// with the odometry drift carried along a route. The planner checks a route leg by leg, each
/// from where the previous ended, so the drift at a leg's end is remembered by its end pose and
/// a later leg from that pose starts with it (the largest, if several legs ended there); a leg
/// from anywhere else starts without drift (the robot's pose, just registered). Copies share
/// what they remember. Not thread-safe.
class ManeuverCheck {
  public:
    ManeuverCheck(std::shared_ptr<const control::CollisionScene> scene,
                  const control::RolloutConfig& rollout, const control::ManeuverConfig& maneuver);

    /// The maneuver from `from` to `to`; remembers its drift at `to` when it is free.
    control::Maneuver Plan(const geometry::Pose2& from, const geometry::Pose2& to) const;

    /// Plan() as the planner's ReachabilityCheck.
    planning::ReachabilityCheck AsReachability() const;

  private:
    using Key = std::tuple<double, double, double>;
    std::shared_ptr<const control::CollisionScene> scene_;
    control::RolloutConfig rollout_;
    control::ManeuverConfig maneuver_;
    std::shared_ptr<std::map<Key, control::DriftState>> drift_at_;
};

}  // namespace ariadne::mission
