#include "mission/BoxGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/ConvexHull.hpp"

namespace ariadne::mission {
namespace {

/// The smallest box with heading yaw_rad holding the points.
geometry::OrientedBox BoundsAt(double yaw_rad, const std::vector<Eigen::Vector2d>& points,
                               double z_min_m, double z_max_m) {
    const Eigen::Vector2d ax(std::cos(yaw_rad), std::sin(yaw_rad));
    const Eigen::Vector2d ay(-ax.y(), ax.x());
    const Eigen::Vector2d origin = points.front();
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const Eigen::Vector2d& p : points) {
        const Eigen::Vector2d d(ax.dot(p - origin), ay.dot(p - origin));
        lo = lo.cwiseMin(d);
        hi = hi.cwiseMax(d);
    }
    geometry::OrientedBox out;
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    out.yaw_rad = yaw_rad;
    out.center_xy = origin + mid.x() * ax + mid.y() * ay;
    out.half_extent = 0.5 * (hi - lo);
    out.z_min_m = z_min_m;
    out.z_max_m = z_max_m;
    return out;
}

std::vector<Eigen::Vector2d> CornersOf(const geometry::OrientedBox& a,
                                       const geometry::OrientedBox& b) {
    std::vector<Eigen::Vector2d> corners;
    for (const auto* box : {&a, &b}) {
        for (const Eigen::Vector2d& c : geometry::FootprintCorners(*box)) corners.push_back(c);
    }
    return corners;
}

}  // namespace

geometry::OrientedBox LeastAreaBox(const std::vector<Eigen::Vector2d>& points, double yaw_hint_rad,
                                   double z_min_m, double z_max_m) {
    if (points.empty()) {
        geometry::OrientedBox empty;
        empty.z_min_m = z_min_m;
        empty.z_max_m = z_max_m;
        return empty;
    }
    geometry::OrientedBox best = BoundsAt(yaw_hint_rad, points, z_min_m, z_max_m);
    double best_area = geometry::FootprintArea(best);
    const std::vector<Eigen::Vector2d> hull = geometry::ConvexHull(points);
    if (hull.size() < 2) return best;
    for (std::size_t i = 0; i < hull.size(); ++i) {  // one side lies along a hull edge
        const Eigen::Vector2d d = hull[(i + 1) % hull.size()] - hull[i];
        if (d.norm() < 1e-9) continue;
        const geometry::OrientedBox c = BoundsAt(std::atan2(d.y(), d.x()), hull, z_min_m, z_max_m);
        const double area = geometry::FootprintArea(c);
        if (area < best_area * (1.0 - 1e-6)) best = c, best_area = area;
    }
    return best;
}

geometry::OrientedBox UnionInFrameOf(const geometry::OrientedBox& a,
                                     const geometry::OrientedBox& b) {
    return BoundsAt(a.yaw_rad, CornersOf(a, b), std::min(a.z_min_m, b.z_min_m),
                    std::max(a.z_max_m, b.z_max_m));
}

geometry::OrientedBox UnionBox(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
    return LeastAreaBox(CornersOf(a, b), a.yaw_rad, std::min(a.z_min_m, b.z_min_m),
                        std::max(a.z_max_m, b.z_max_m));
}

}  // namespace ariadne::mission
