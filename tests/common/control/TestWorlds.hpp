#pragma once
// Hand-made obstacles for the control tests (the world module is not a dependency of control).

#include <string>
#include <vector>

#include "control/CollisionQuery.hpp"
#include "geometry/OrientedBox.hpp"

namespace ariadne::control::test {

inline geometry::OrientedBox Box(double cx, double cy, double sx, double sy, double z0, double z1,
                                 double yaw_rad = 0.0) {
    return {Eigen::Vector2d(cx, cy), Eigen::Vector2d(0.5 * sx, 0.5 * sy), yaw_rad, z0, z1};
}

/// A standing table centred at (cx, cy), long side along x: a 0.7-0.75 m top of size_x by size_y
/// and four 5 cm square legs at its corners, flush with the top's edges.
inline std::vector<NamedBox> Table(double cx, double cy, double size_x, double size_y,
                                   bool with_top = true) {
    std::vector<NamedBox> parts;
    if (with_top) parts.push_back({"table top", Box(cx, cy, size_x, size_y, 0.70, 0.75)});
    const double leg = 0.05;
    const double lx = 0.5 * (size_x - leg), ly = 0.5 * (size_y - leg);
    int i = 0;
    for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
            parts.push_back({"table leg " + std::to_string(++i),
                             Box(cx + sx * lx, cy + sy * ly, leg, leg, 0.0, 0.70)});
        }
    }
    return parts;
}

}  // namespace ariadne::control::test
