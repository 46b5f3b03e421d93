#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Rollout.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::mission {

/// Backing out (docs/mission.md, "Backing out"): when no view can be reached from where the
/// robot stands, it backs up straight along its heading, scans there and plans again. Two
/// cases: trapped, when its grown body already touches an obstacle (a box that grew after it
/// arrived, a map edge), so every forward drive swings a front corner deeper and the escape rule
/// refuses it; cornered, when nothing is touched but there is no room to turn out. Backing up
/// leaves the contact in the first case and makes room in the second.
struct BackOffConfig {
    /// Straight back-ups tried in this order (the first collision-free one is driven), m;
    /// each > 0. Empty disables backing off.
    std::vector<double> distances_m = {0.8, 0.4};
    /// Back-offs in a row without a view chosen between them; then the mission ends as the
    /// planner said. >= 0
    int max_in_a_row = 2;
    /// Also back up when cornered (the body touches nothing), not only when trapped. Over 5
    /// seeds x 4 worlds this raised castle_hall from 93.5 to 99.1 % and made missions longer
    /// (docs/mission.md).
    bool also_when_not_trapped = true;
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const BackOffConfig& config);

/// The verdict of PlanBackOff.
struct BackOffPlan {
    bool trapped = false;                   ///< the grown body touches something at the start
    std::optional<geometry::Pose2> T_map_goal;  ///< the back-up to drive (reverse), if any
    double distance_m = 0.0;                ///< its length, m
    std::string reason;                     ///< why there is none (or which one was chosen)
};

/// The first of config.distances_m whose straight back-up from T_map_robot (map frame) is
/// collision-free by the mission's rollout in reverse on `scene` (the escape rule applies to
/// what the start touches); nothing when none is, or when the robot is not trapped (its body
/// grown by the rollout's margins touches nothing at the start) and also_when_not_trapped is
/// off.
BackOffPlan PlanBackOff(const BackOffConfig& config, const control::RolloutConfig& rollout,
                        const control::CollisionScene& scene, const geometry::Pose2& T_map_robot);

}  // namespace ariadne::mission
