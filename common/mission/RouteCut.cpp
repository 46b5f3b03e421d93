#include "mission/RouteCut.hpp"

#include <cstdio>

namespace ariadne::mission {

bool CutRoute(const geometry::Pose2& T_map_robot, double max_route_m, ViewChoice* choice) {
    if (!(max_route_m > 0.0)) return false;
    Eigen::Vector2d at = T_map_robot.Translation();
    double travelled_m = 0.0;
    for (std::size_t i = 0; i + 1 < choice->goals.size(); ++i) {
        travelled_m += (choice->goals[i].Translation() - at).norm();
        at = choice->goals[i].Translation();
        if (travelled_m < max_route_m) continue;
        choice->goals.resize(i + 1);
        char text[96];
        std::snprintf(text, sizeof text, "; route cut at waypoint %zu after %.1f m (max_route_m)",
                      i + 1, travelled_m);
        choice->how += text;
        return true;
    }
    return false;
}

}  // namespace ariadne::mission
