#include "mission/RouteCut.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace ariadne::mission {

namespace {

double StraightLength(const geometry::Pose2& T_map_robot, const std::vector<geometry::Pose2>& goals) {
    double length_m = 0.0;
    Eigen::Vector2d at = T_map_robot.Translation();
    for (const geometry::Pose2& g : goals) {
        length_m += (g.Translation() - at).norm();
        at = g.Translation();
    }
    return length_m;
}

void Note(ViewChoice* choice, const char* what, double at_m, double of_m) {
    char text[112];
    std::snprintf(text, sizeof text, "; route cut %s after %.1f m of %.1f m (max_route_m)", what,
                  at_m, of_m);
    choice->how += text;
}

}  // namespace

std::vector<std::string> Validate(const RouteCutConfig& config) {
    std::vector<std::string> errors;
    if (std::isnan(config.max_route_m)) errors.push_back("route_cut.max_route_m must be a number");
    if (!std::isfinite(config.min_remainder_m) || config.min_remainder_m < 0.0) {
        errors.push_back("route_cut.min_remainder_m must be finite and >= 0 (got " +
                         std::to_string(config.min_remainder_m) + ")");
    }
    return errors;
}

bool CutRoute(const geometry::Pose2& T_map_robot, const RouteCutConfig& config,
              const LegCheck& check, ViewChoice* choice) {
    if (!(config.max_route_m > 0.0) || choice->goals.empty()) return false;
    const double total_m = StraightLength(T_map_robot, choice->goals);
    if (total_m < config.max_route_m + config.min_remainder_m) return false;
    geometry::Pose2 from = T_map_robot;
    double travelled_m = 0.0;
    for (std::size_t i = 0; i < choice->goals.size(); ++i) {
        const geometry::Pose2 to = choice->goals[i];
        const Eigen::Vector2d leg = to.Translation() - from.Translation();
        const double leg_m = leg.norm();
        if (travelled_m + leg_m < config.max_route_m) {
            travelled_m += leg_m;
            from = to;
            continue;
        }
        const Eigen::Vector2d at = from.Translation() + (config.max_route_m - travelled_m) / leg_m * leg;
        const geometry::Pose2 stop{at.x(), at.y(), std::atan2(leg.y(), leg.x())};
        if (check && check(from, stop)) {
            choice->goals.resize(i);
            choice->goals.push_back(stop);
            Note(choice, ("on leg " + std::to_string(i + 1)).c_str(), config.max_route_m, total_m);
            return true;
        }
        if (i + 1 == choice->goals.size()) return false;  // the view: no waypoint to stop at
        choice->goals.resize(i + 1);
        Note(choice, ("at waypoint " + std::to_string(i + 1)).c_str(), travelled_m + leg_m,
             total_m);
        return true;
    }
    return false;
}

}  // namespace ariadne::mission
