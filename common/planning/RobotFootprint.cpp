#include "planning/RobotFootprint.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::planning {

geometry::OrientedBox FootprintAt(const geometry::Pose2& T_map_robot,
                                  const RobotShapeConfig& robot) {
    geometry::OrientedBox box;
    const Eigen::Vector2d forward(std::cos(T_map_robot.yaw_rad), std::sin(T_map_robot.yaw_rad));
    box.center_xy = T_map_robot.Translation() + robot.center_offset_x_m * forward;
    box.half_extent = {0.5 * robot.length_m + robot.clearance_margin_m,
                       0.5 * robot.width_m + robot.clearance_margin_m};
    box.yaw_rad = T_map_robot.yaw_rad;
    box.z_min_m = 0.0;
    box.z_max_m = robot.height_m;
    return box;
}

double InscribedClearance(const RobotShapeConfig& robot) {
    const double half_min = 0.5 * std::min(robot.length_m, robot.width_m);
    return std::max(0.0, half_min - std::abs(robot.center_offset_x_m)) + robot.clearance_margin_m;
}

double CircumscribedClearance(const RobotShapeConfig& robot) {
    const double half_x = 0.5 * robot.length_m + robot.clearance_margin_m;
    const double half_y = 0.5 * robot.width_m + robot.clearance_margin_m;
    return std::hypot(half_x + std::abs(robot.center_offset_x_m), half_y);
}

double DistanceToFootprint(const geometry::OrientedBox& box, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - box.center_xy;
    const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    return (local.cwiseAbs() - box.half_extent).cwiseMax(0.0).norm();
}

FootprintHit CheckFootprint(const geometry::Pose2& T_map_robot, const RobotShapeConfig& robot,
                            const EdgeGrid& grid, const std::vector<geometry::OrientedBox>& boxes) {
    const geometry::OrientedBox footprint = FootprintAt(T_map_robot, robot);
    for (const auto& box : boxes) {
        if (geometry::FootprintsOverlap(footprint, box)) return FootprintHit::kBox;
    }
    return grid.AnyEdgeIntersects(footprint) ? FootprintHit::kEdge : FootprintHit::kNone;
}

namespace {

// The point of segment a-b nearest to p among those in `side`; nullopt when none is.
std::optional<Eigen::Vector2d> NearestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                                const Eigen::Vector2d& b,
                                                const std::optional<HalfPlane>& side) {
    const Eigen::Vector2d ab = b - a;
    double lo = 0.0, hi = 1.0;
    if (side) {  // (a + t ab - origin) . n <= 0
        const double f0 = (a - side->origin_m).dot(side->normal), df = ab.dot(side->normal);
        if (df == 0.0) {
            if (f0 > 0.0) return std::nullopt;
        } else if (df > 0.0) {
            hi = std::min(hi, -f0 / df);
        } else {
            lo = std::max(lo, -f0 / df);
        }
        if (lo > hi) return std::nullopt;
    }
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, lo, hi) : lo;
    return a + t * ab;
}

}  // namespace

std::optional<NearestObstacle> NearestObstacleWithin(
    const Eigen::Vector2d& p, double max_m, const EdgeGrid& grid,
    const std::vector<geometry::OrientedBox>& boxes, const std::optional<HalfPlane>& side) {
    std::optional<NearestObstacle> best;
    const auto offer = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        const std::optional<Eigen::Vector2d> q = NearestOnSegment(p, a, b, side);
        if (!q) return;
        const double d = (*q - p).norm();
        if (d <= max_m && (!best || d < best->distance_m)) best = NearestObstacle{d, *q};
    };
    for (const auto& box : boxes) {
        if (DistanceToFootprint(box, p) > max_m) continue;
        const auto corners = geometry::FootprintCorners(box);
        for (std::size_t i = 0; i < corners.size(); ++i) offer(corners[i], corners[(i + 1) % 4]);
    }
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(max_m);
    const auto& edges = grid.Edges();
    grid.ForEachEdgeIn(p - r, p + r, [&](std::size_t i) { offer(edges[i].a, edges[i].b); });
    return best;
}

bool DiscIsFree(const Eigen::Vector2d& p, double radius_m, const EdgeGrid& grid,
                const std::vector<geometry::OrientedBox>& boxes) {
    for (const auto& box : boxes) {
        if (DistanceToFootprint(box, p) < radius_m) return false;
    }
    return !grid.AnyEdgeWithin(p, radius_m) && grid.Contains(p);
}

}  // namespace ariadne::planning
