#pragma once

#include <string>
#include <vector>

namespace ariadne::mission {

/// Where the drive between two scans stops (CutRoute): after max_route_m of straight distance
/// through the goals, when at least min_remainder_m would be left (a shorter rest is driven on).
struct RouteCutConfig {
    double max_route_m = 4.0;      ///< <= 0: routes are never cut, m
    double min_remainder_m = 1.0;  ///< the route goes on less than this past max_route_m: kept, m
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const RouteCutConfig& config);

}  // namespace ariadne::mission
