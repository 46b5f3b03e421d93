#pragma once

#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include "control/CollisionScene.hpp"
#include "control/Maneuver.hpp"
#include "control/Rollout.hpp"
#include "geometry/Pose2.hpp"
#include "mission/StopOverConfig.hpp"
#include "planning/Reachability.hpp"

namespace ariadne::mission {

/// The mission's check of one leg: a forward maneuver (control::PlanManeuver) on a fixed scene,
/// with the odometry drift carried along a route. The planner checks a route leg by leg, each
/// from where the previous ended, so the drift at a leg's end is remembered by its end pose and
/// a later leg from that pose starts with it (the largest, if several legs ended there); a leg
/// from anywhere else starts without drift (the robot's pose, just registered). Copies share
/// what they remember. Not thread-safe.
///
/// A stop-over (StopOverConfig): a leg that is free for a robot that knows where it is (the
/// rollout without drift) but not with the drift grown along it, typically a door at the end of
/// a long leg, may stop on the way: at the farthest point of the leg's straight line that the
/// drive reaches free with the drift (found to step_m by bisection), or back from there in
/// steps of step_m, the first stop from which the rest is free starting without drift. The robot scans there (Maneuver::stop_over),
/// registration resets the drift, and the next plan goes on. With before_a_leg, a route leg
/// that the drift gathered on the way to its start alone blocks (a door entered from a pass's
/// entry point after metres of driving) makes the robot stop at that start instead, when the
/// leg is free from a scan taken there: the maneuver is free, has no goals and is a stop-over.
class ManeuverCheck {
  public:
    ManeuverCheck(std::shared_ptr<const control::CollisionScene> scene,
                  const control::RolloutConfig& rollout, const control::ManeuverConfig& maneuver,
                  const StopOverConfig& stop_over = StopOverConfig{.enabled = false});

    /// The maneuver from `from` to `to`; remembers its drift at `to` when it is free.
    control::Maneuver Plan(const geometry::Pose2& from, const geometry::Pose2& to) const;

    /// Plan() as the planner's ReachabilityCheck.
    planning::ReachabilityCheck AsReachability() const;

  private:
    /// The stop-over of a leg the drift alone blocks, if there is one.
    std::optional<control::Maneuver> StopOver(const geometry::Pose2& from,
                                              const geometry::Pose2& to,
                                              const control::DriftState& drift) const;
    /// The stop at `from` for a leg the drift gathered before it alone blocks, if it helps.
    std::optional<control::Maneuver> StopBefore(const geometry::Pose2& from,
                                                const geometry::Pose2& to,
                                                const control::DriftState& drift) const;

    using Key = std::tuple<double, double, double>;
    std::shared_ptr<const control::CollisionScene> scene_;
    control::RolloutConfig rollout_;
    control::ManeuverConfig maneuver_;
    StopOverConfig stop_over_;
    std::shared_ptr<std::map<Key, control::DriftState>> drift_at_;
};

}  // namespace ariadne::mission
