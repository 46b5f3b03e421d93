#include "world/Solids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/ConvexHull.hpp"

namespace ariadne::world {
namespace {

// Footprint coordinates of a plane point in the box's own frame.
Eigen::Vector2d InBoxFrame(const geometry::OrientedBox& box, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - box.center_xy;
    const double c = std::cos(box.yaw_rad);
    const double s = std::sin(box.yaw_rad);
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

bool ZOverlap(double a_min, double a_max, double b_min, double b_max) {
    return a_min <= b_max && b_min <= a_max;
}

// Projects the triangle and the box onto an axis; true when the intervals are disjoint.
bool SeparatedOn(const Eigen::Vector3d& axis, const std::array<Eigen::Vector3d, 3>& v,
                 const Eigen::Vector3d& half, const std::array<Eigen::Vector3d, 3>& box_axes) {
    if (axis.squaredNorm() < 1e-18) return false;
    const double p0 = axis.dot(v[0]);
    const double p1 = axis.dot(v[1]);
    const double p2 = axis.dot(v[2]);
    const double r = half.x() * std::abs(axis.dot(box_axes[0])) +
                     half.y() * std::abs(axis.dot(box_axes[1])) +
                     half.z() * std::abs(axis.dot(box_axes[2]));
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

// Same box with its long side along x and yaw in (-pi/2, pi/2].
geometry::OrientedBox Canonical(geometry::OrientedBox box) {
    if (box.half_extent.y() > box.half_extent.x()) {
        box.half_extent = {box.half_extent.y(), box.half_extent.x()};
        box.yaw_rad += 0.5 * std::numbers::pi;
    }
    while (box.yaw_rad > 0.5 * std::numbers::pi) box.yaw_rad -= std::numbers::pi;
    while (box.yaw_rad <= -0.5 * std::numbers::pi) box.yaw_rad += std::numbers::pi;
    return box;
}

}  // namespace

bool Contains(const PrismSolid& prism, const Eigen::Vector3d& p) {
    if (p.z() < prism.z_min_m || p.z() > prism.z_max_m) return false;
    return geometry::PointInRing(prism.outline, p.head<2>());
}

bool Contains(const CylinderSolid& cylinder, const Eigen::Vector3d& p) {
    if (p.z() < cylinder.z_min_m || p.z() > cylinder.z_max_m) return false;
    return (p.head<2>() - cylinder.center_xy).squaredNorm() <=
           cylinder.radius_m * cylinder.radius_m;
}

bool Intersects(const PrismSolid& prism, const geometry::OrientedBox& box) {
    if (!ZOverlap(prism.z_min_m, prism.z_max_m, box.z_min_m, box.z_max_m)) return false;
    const std::size_t n = prism.outline.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (geometry::FootprintIntersectsSegment(box, prism.outline[i],
                                                 prism.outline[(i + 1) % n])) {
            return true;
        }
    }
    // No edge touches the footprint: either the footprint lies inside the outline or apart.
    return geometry::PointInRing(prism.outline, box.center_xy);
}

bool Intersects(const CylinderSolid& cylinder, const geometry::OrientedBox& box) {
    if (!ZOverlap(cylinder.z_min_m, cylinder.z_max_m, box.z_min_m, box.z_max_m)) return false;
    const Eigen::Vector2d c = InBoxFrame(box, cylinder.center_xy);
    const Eigen::Vector2d nearest(std::clamp(c.x(), -box.half_extent.x(), box.half_extent.x()),
                                  std::clamp(c.y(), -box.half_extent.y(), box.half_extent.y()));
    return (c - nearest).squaredNorm() <= cylinder.radius_m * cylinder.radius_m;
}

bool TriangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const geometry::OrientedBox& box) {
    // Akenine-Moeller's separating axis test in the box's frame: 3 box axes, the triangle's
    // normal and the 9 cross products of edges and axes.
    const double cy = std::cos(box.yaw_rad);
    const double sy = std::sin(box.yaw_rad);
    const std::array<Eigen::Vector3d, 3> axes{
        Eigen::Vector3d(cy, sy, 0), Eigen::Vector3d(-sy, cy, 0), Eigen::Vector3d::UnitZ()};
    const Eigen::Vector3d center(box.center_xy.x(), box.center_xy.y(),
                                 0.5 * (box.z_min_m + box.z_max_m));
    const Eigen::Vector3d half(box.half_extent.x(), box.half_extent.y(),
                               0.5 * (box.z_max_m - box.z_min_m));
    const std::array<Eigen::Vector3d, 3> v{a - center, b - center, c - center};
    for (const auto& axis : axes) {
        if (SeparatedOn(axis, v, half, axes)) return false;
    }
    const std::array<Eigen::Vector3d, 3> edges{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
    if (SeparatedOn(edges[0].cross(edges[1]), v, half, axes)) return false;
    for (const auto& e : edges) {
        for (const auto& axis : axes) {
            if (SeparatedOn(e.cross(axis), v, half, axes)) return false;
        }
    }
    return true;
}

int CircleSegments(double radius_m, double max_error_m) {
    if (radius_m <= max_error_m) return 16;
    const double half_angle = std::acos(1.0 - max_error_m / radius_m);
    const int n = static_cast<int>(std::ceil(std::numbers::pi / half_angle));
    return std::clamp(n, 16, 256);
}

geometry::Ring2 CirclePolygon(const Eigen::Vector2d& center_xy, double radius_m, int segments) {
    // Vertex radius r_v with (r_v + r_v cos(pi/n)) / 2 = r: the chords' midpoints lie as far
    // inside the circle as the vertices lie outside.
    const double half_step = std::numbers::pi / segments;
    const double vertex_radius = 2.0 * radius_m / (1.0 + std::cos(half_step));
    geometry::Ring2 ring;
    ring.reserve(static_cast<std::size_t>(segments));
    for (int i = 0; i < segments; ++i) {
        const double angle = 2.0 * half_step * i;
        ring.push_back(center_xy +
                       vertex_radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
    return ring;
}

geometry::OrientedBox MinAreaBox(const std::vector<Eigen::Vector2d>& points, double z_min_m,
                                 double z_max_m) {
    geometry::OrientedBox best;
    best.z_min_m = z_min_m;
    best.z_max_m = z_max_m;
    if (points.empty()) return best;
    const geometry::Ring2 hull = geometry::ConvexHull(points);
    if (hull.size() < 3) {
        Eigen::Vector2d lo = points.front(), hi = points.front();
        for (const auto& p : points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const Eigen::Vector2d d = hi - lo;
        best.center_xy = 0.5 * (lo + hi);
        best.yaw_rad = std::atan2(d.y(), d.x());
        best.half_extent = {0.5 * d.norm(), 0.0};
        return Canonical(best);
    }
    double best_area = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
        const Eigen::Vector2d n(-e.y(), e.x());
        double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
        for (const auto& p : hull) {
            u_lo = std::min(u_lo, p.dot(e));
            u_hi = std::max(u_hi, p.dot(e));
            v_lo = std::min(v_lo, p.dot(n));
            v_hi = std::max(v_hi, p.dot(n));
        }
        const double area = (u_hi - u_lo) * (v_hi - v_lo);
        if (area < best_area - 1e-12) {
            best_area = area;
            best.center_xy = 0.5 * (u_lo + u_hi) * e + 0.5 * (v_lo + v_hi) * n;
            best.half_extent = {0.5 * (u_hi - u_lo), 0.5 * (v_hi - v_lo)};
            best.yaw_rad = std::atan2(e.y(), e.x());
        }
    }
    return Canonical(best);
}

}  // namespace ariadne::world
