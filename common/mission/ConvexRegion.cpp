#include "mission/ConvexRegion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/ConvexHull.hpp"

namespace ariadne::mission {

namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// The part of the region where n . (x - origin) >= offset (one Sutherland-Hodgman pass).
ConvexRegion ClipHalfPlane(const ConvexRegion& region, const Eigen::Vector2d& n,
                           const Eigen::Vector2d& origin, double offset) {
    ConvexRegion out;
    const std::size_t count = region.size();
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector2d& p = region[i];
        const Eigen::Vector2d& q = region[(i + 1) % count];
        const double dp = n.dot(p - origin) - offset, dq = n.dot(q - origin) - offset;
        if (dp >= 0.0) out.push_back(p);
        if ((dp >= 0.0) != (dq >= 0.0)) out.push_back(p + dp / (dp - dq) * (q - p));
    }
    return out.size() >= 3 ? geometry::ConvexHull(std::move(out)) : ConvexRegion{};
}

/// The point of segment [a, b] nearest to p.
Eigen::Vector2d NearestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return a + t * d;
}

}  // namespace

ConvexRegion GrownHull(const std::vector<Eigen::Vector2d>& points, double margin_m) {
    if (!(margin_m > 0.0)) return geometry::ConvexHull(points);
    constexpr int kSides = 8;
    const double r = margin_m / std::cos(std::numbers::pi / kSides);
    std::vector<Eigen::Vector2d> grown;
    grown.reserve(points.size() * kSides);
    for (const Eigen::Vector2d& p : points) {
        for (int k = 0; k < kSides; ++k) {
            const double a = 2.0 * std::numbers::pi * (k + 0.5) / kSides;
            grown.push_back(p + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
        }
    }
    return geometry::ConvexHull(std::move(grown));
}

ConvexRegion IntersectConvex(const ConvexRegion& a, const ConvexRegion& b) {
    if (a.size() < 3 || b.size() < 3) return {};
    ConvexRegion out = a;
    for (std::size_t i = 0; i < b.size() && out.size() >= 3; ++i) {
        const Eigen::Vector2d& p = b[i];
        const Eigen::Vector2d& q = b[(i + 1) % b.size()];
        const Eigen::Vector2d inward(-(q - p).y(), (q - p).x());  // left of a CCW edge
        out = ClipHalfPlane(out, inward.normalized(), p, 0.0);
    }
    return out;
}

bool ContainsPoint(const ConvexRegion& region, const Eigen::Vector2d& p) {
    if (region.size() < 3) return false;
    for (std::size_t i = 0; i < region.size(); ++i) {
        if (Cross(region[i], region[(i + 1) % region.size()], p) < 0.0) return false;
    }
    return true;
}

ConvexRegion CutDisc(const ConvexRegion& region, const Eigen::Vector2d& center_m, double radius_m,
                     const ConvexRegion& hold) {
    if (region.size() < 3) return region;
    // The cut is perpendicular to the direction from the centre to the nearest measured point
    // (or, with nothing measured, the region's nearest point): every measured point lies on the
    // kept side of it, since the nearest point of a convex set separates it from the centre.
    const ConvexRegion& towards = hold.empty() ? region : hold;
    if (hold.empty() && ContainsPoint(region, center_m)) return region;
    if (towards.size() >= 3 && ContainsPoint(towards, center_m)) return region;
    Eigen::Vector2d nearest = towards.front();
    for (std::size_t i = 0; i < towards.size(); ++i) {
        const Eigen::Vector2d q =
            NearestOnSegment(towards[i], towards[(i + 1) % towards.size()], center_m);
        if ((q - center_m).norm() < (nearest - center_m).norm()) nearest = q;
    }
    const double distance_m = (nearest - center_m).norm();
    if (distance_m <= 0.0) return region;
    const Eigen::Vector2d n = (nearest - center_m) / distance_m;
    // Never past a measured point.
    const double offset_m = hold.empty() ? radius_m : std::min(radius_m, distance_m);
    double lowest_m = std::numeric_limits<double>::infinity();  // the region's near side
    for (const Eigen::Vector2d& v : region) lowest_m = std::min(lowest_m, n.dot(v - center_m));
    if (offset_m <= lowest_m) return region;  // the disc does not reach into it this way
    ConvexRegion cut = ClipHalfPlane(region, n, center_m, offset_m);
    return cut.size() >= 3 ? cut : region;
}

}  // namespace ariadne::mission
