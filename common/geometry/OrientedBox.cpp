#include "geometry/OrientedBox.hpp"

#include <cmath>

#include "geometry/Polygon2.hpp"

namespace ariadne::geometry {
namespace {

Eigen::Vector2d AxisX(const OrientedBox& b) { return {std::cos(b.yaw_rad), std::sin(b.yaw_rad)}; }
Eigen::Vector2d AxisY(const OrientedBox& b) { return {-std::sin(b.yaw_rad), std::cos(b.yaw_rad)}; }

// Half the projected width of the box's footprint on a unit axis.
double ProjectedRadius(const OrientedBox& b, const Eigen::Vector2d& axis) {
    return b.half_extent.x() * std::abs(AxisX(b).dot(axis)) +
           b.half_extent.y() * std::abs(AxisY(b).dot(axis));
}

bool SeparatedOn(const OrientedBox& a, const OrientedBox& b, const Eigen::Vector2d& axis) {
    const double distance = std::abs((b.center_xy - a.center_xy).dot(axis));
    return distance > ProjectedRadius(a, axis) + ProjectedRadius(b, axis);
}

}  // namespace

std::array<Eigen::Vector2d, 4> FootprintCorners(const OrientedBox& box) {
    const Eigen::Vector2d ex = AxisX(box) * box.half_extent.x();
    const Eigen::Vector2d ey = AxisY(box) * box.half_extent.y();
    return {box.center_xy - ex - ey, box.center_xy + ex - ey, box.center_xy + ex + ey,
            box.center_xy - ex + ey};
}

bool Contains(const OrientedBox& box, const Eigen::Vector3d& p, double tolerance_m) {
    if (p.z() < box.z_min_m - tolerance_m || p.z() > box.z_max_m + tolerance_m) return false;
    const Eigen::Vector2d d = p.head<2>() - box.center_xy;
    return std::abs(d.dot(AxisX(box))) <= box.half_extent.x() + tolerance_m &&
           std::abs(d.dot(AxisY(box))) <= box.half_extent.y() + tolerance_m;
}

bool FootprintsOverlap(const OrientedBox& a, const OrientedBox& b) {
    return !(SeparatedOn(a, b, AxisX(a)) || SeparatedOn(a, b, AxisY(a)) ||
             SeparatedOn(a, b, AxisX(b)) || SeparatedOn(a, b, AxisY(b)));
}

bool VerticalOverlap(const OrientedBox& a, const OrientedBox& b) {
    return a.z_min_m <= b.z_max_m && b.z_min_m <= a.z_max_m;
}

bool Intersects(const OrientedBox& a, const OrientedBox& b) {
    return VerticalOverlap(a, b) && FootprintsOverlap(a, b);
}

bool FootprintIntersectsSegment(const OrientedBox& box, const Eigen::Vector2d& p0,
                                const Eigen::Vector2d& p1) {
    const auto corners = FootprintCorners(box);
    const auto inside = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d d = p - box.center_xy;
        return std::abs(d.dot(AxisX(box))) <= box.half_extent.x() &&
               std::abs(d.dot(AxisY(box))) <= box.half_extent.y();
    };
    if (inside(p0) || inside(p1)) return true;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        if (SegmentsIntersect(p0, p1, corners[i], corners[(i + 1) % corners.size()])) return true;
    }
    return false;
}

double FootprintArea(const OrientedBox& box) {
    return 4.0 * box.half_extent.x() * box.half_extent.y();
}

double Volume(const OrientedBox& box) {
    return FootprintArea(box) * std::max(0.0, box.z_max_m - box.z_min_m);
}

}  // namespace ariadne::geometry
