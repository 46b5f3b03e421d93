#include "mapping/StrayReturns.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "geometry/Angles.hpp"

namespace ariadne::mapping {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kApexM = 1e-9;  // a vertex this near the scanner is the fan's apex

/// The bearings [lo, hi] (relative to the heading) over which one ring edge bounds the polygon.
struct EdgeSpan {
    double lo = 0.0;
    double hi = 0.0;
    Eigen::Vector2d u = Eigen::Vector2d::Zero();  ///< edge start, scanner-centred, m
    Eigen::Vector2d v = Eigen::Vector2d::Zero();  ///< edge end, scanner-centred, m
};

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// The ring's edges as bearing intervals, sorted by their start; radial edges (the apex's) bound
/// no bearing and are left out, edges across the backward ray are split there.
std::vector<EdgeSpan> EdgeSpans(const geometry::LabeledRing& ring_map, const SliceViewpoint& view) {
    std::vector<EdgeSpan> spans;
    const std::size_t n = ring_map.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d u = ring_map.vertices[i] - view.position_m;
        const Eigen::Vector2d v = ring_map.vertices[(i + 1) % n] - view.position_m;
        if (u.norm() < kApexM || v.norm() < kApexM) continue;
        const double lo = geometry::WrapToPi(std::atan2(u.y(), u.x()) - view.heading_rad);
        double width = geometry::WrapToPi(std::atan2(v.y(), v.x()) - view.heading_rad) - lo;
        if (width < 0.0) width += 2.0 * kPi;  // the ring runs CCW around the scanner
        if (width <= 0.0 || width >= kPi) continue;  // radial, or not star-shaped here
        if (lo + width > kPi) {
            spans.push_back({-kPi, lo + width - 2.0 * kPi, u, v});
            spans.push_back({lo, kPi, u, v});
        } else {
            spans.push_back({lo, lo + width, u, v});
        }
    }
    std::sort(spans.begin(), spans.end(),
              [](const EdgeSpan& a, const EdgeSpan& b) { return a.lo < b.lo; });
    return spans;
}

/// The edge bounding bearing phi, or nullptr where the polygon has none (outside the fan).
const EdgeSpan* EdgeAt(const std::vector<EdgeSpan>& spans, double phi) {
    auto it = std::upper_bound(spans.begin(), spans.end(), phi,
                               [](double p, const EdgeSpan& s) { return p < s.lo; });
    if (it == spans.begin()) return nullptr;
    --it;
    return phi <= it->hi ? &*it : nullptr;
}

/// How far the return p (scanner-centred) lies inside the edge: its distance to the edge's
/// supporting line when the ray to p meets the edge beyond p, else a negative number.
double DepthInside(const EdgeSpan& edge, const Eigen::Vector2d& p) {
    const Eigen::Vector2d e = edge.v - edge.u;
    const double length = e.norm();
    if (length <= 0.0) return -1.0;
    const double side = Cross(e, p - edge.u) / length;  // > 0: on the scanner's side
    return Cross(e, -edge.u) > 0.0 ? side : -side;
}

/// One beam's footprint across the ray to the return c (scanner-centred): the segment that
/// subtends +-half_angle_rad at the scanner, perpendicular to the ray, through c; map frame.
DetectedLine Footprint(const Eigen::Vector2d& c, const Eigen::Vector2d& origin,
                       double half_angle_rad, std::size_t returns) {
    const Eigen::Rotation2Dd turn(half_angle_rad);
    DetectedLine line;
    line.a_m = origin + turn.inverse() * c / std::cos(half_angle_rad);
    line.b_m = origin + turn * c / std::cos(half_angle_rad);
    line.num_inliers = returns;
    line.beam_footprint = true;
    return line;
}

}  // namespace

StrayReturnsResult FindStrayReturns(const Slice2D& slice, const geometry::LabeledRing& ring_map,
                                    const PolygonConfig& config) {
    StrayReturnsResult result;
    if (config.stray_return_depth_m <= 0.0 || ring_map.vertices.size() < 3) return result;
    const std::vector<EdgeSpan> spans = EdgeSpans(ring_map, slice.viewpoint);
    const double bin_rad = std::max(config.point_shadow_half_angle_rad, 1e-4);
    struct Nearest {
        Eigen::Vector2d p = Eigen::Vector2d::Zero();
        double range_m = 0.0;
        std::size_t count = 0;
    };
    std::map<long, Nearest> bins;  // ordered by bearing
    for (std::size_t k = 0; k < slice.size(); ++k) {
        const EdgeSpan* edge = EdgeAt(spans, slice.bearing_rad[k]);
        if (edge == nullptr) continue;
        const Eigen::Vector2d p = slice.points_m[k] - slice.viewpoint.position_m;
        const double depth = DepthInside(*edge, p);
        if (depth <= config.stray_return_depth_m) continue;
        ++result.inside;
        result.max_depth_m = std::max(result.max_depth_m, depth);
        const long bin = std::lround(std::floor((slice.bearing_rad[k] + kPi) / bin_rad));
        Nearest& nearest = bins[bin];
        if (nearest.count == 0 || slice.range_m[k] < nearest.range_m) {
            nearest.p = p;
            nearest.range_m = slice.range_m[k];
        }
        ++nearest.count;
    }
    for (const auto& [bin, nearest] : bins) {
        result.footprints.push_back(
            Footprint(nearest.p, slice.viewpoint.position_m, bin_rad, nearest.count));
    }
    return result;
}

}  // namespace ariadne::mapping
