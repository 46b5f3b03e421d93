#include "mission/BackOff.hpp"

#include <cmath>
#include <cstdio>

namespace ariadne::mission {
namespace {

std::string Metres(double d) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f m", d);
    return text;
}

}  // namespace

std::vector<std::string> Validate(const BackOffConfig& config) {
    std::vector<std::string> errors;
    for (std::size_t i = 0; i < config.distances_m.size(); ++i) {
        const double d = config.distances_m[i];
        if (!(d > 0.0 && std::isfinite(d))) {
            errors.push_back("back_off.distances_m[" + std::to_string(i) + "] must be > 0, is " +
                             std::to_string(d));
        }
    }
    if (config.max_in_a_row < 0) errors.push_back("back_off.max_in_a_row must be >= 0");
    return errors;
}

BackOffPlan PlanBackOff(const BackOffConfig& config, const control::RolloutConfig& rollout,
                        const control::CollisionScene& scene, const geometry::Pose2& T_map_robot) {
    BackOffPlan plan;
    std::string refusals;
    for (const double d : config.distances_m) {
        const geometry::Pose2 goal = geometry::Compose(T_map_robot, geometry::Pose2{-d, 0.0, 0.0});
        const control::RolloutResult r =
            control::Rollout(rollout, scene, T_map_robot, goal, control::DriveDirection::kReverse);
        if (r.start_contacts == 0 && !config.also_when_not_trapped) {
            plan.reason = "not trapped: the body touches nothing where it stands";
            return plan;
        }
        plan.trapped = r.start_contacts > 0;
        if (r.collision_free) {
            plan.T_map_goal = goal;
            plan.distance_m = d;
            plan.reason = (plan.trapped ? "trapped (" + std::to_string(r.start_contacts) +
                                              " obstacles touched at the start)"
                                        : std::string("cornered (nothing touched)")) +
                          ": backing up " + Metres(d);
            return plan;
        }
        refusals += (refusals.empty() ? "" : "; ") + Metres(d) + ": " + r.reason;
    }
    plan.reason = config.distances_m.empty() ? "backing off disabled"
                                             : "no back-up is free (" + refusals + ")";
    return plan;
}

}  // namespace ariadne::mission
