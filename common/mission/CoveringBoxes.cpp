#include "mission/CoveringBoxes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ariadne::mission {
namespace {

// The region's extent across the axis within one strip [u0, u1] along it (axis u, across v).
struct StripExtent {
    double u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;
    bool empty = true;
};

StripExtent ExtentIn(const ConvexRegion& region, const Eigen::Vector2d& u, const Eigen::Vector2d& v,
                     double u0, double u1) {
    StripExtent e{u0, u1, std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity(), true};
    const auto take = [&](const Eigen::Vector2d& p) {
        e.v0 = std::min(e.v0, v.dot(p));
        e.v1 = std::max(e.v1, v.dot(p));
        e.empty = false;
    };
    // The strip's part of a convex polygon: its vertices inside the strip and the crossings of
    // its edges with the strip's two lines; the extent across is reached at one of them.
    for (std::size_t i = 0; i < region.size(); ++i) {
        const Eigen::Vector2d& a = region[i];
        const Eigen::Vector2d& b = region[(i + 1) % region.size()];
        const double ua = u.dot(a), ub = u.dot(b);
        if (ua >= u0 && ua <= u1) take(a);
        for (const double line : {u0, u1}) {
            if ((ua - line) * (ub - line) < 0.0) take(a + (b - a) * ((line - ua) / (ub - ua)));
        }
    }
    return e;
}

geometry::OrientedBox BoxOf(const StripExtent& e, const Eigen::Vector2d& u,
                            const Eigen::Vector2d& v, const geometry::OrientedBox& like) {
    constexpr double kMinHalfM = 1e-4;  // a strip cut at a vertex keeps a sliver of width
    geometry::OrientedBox out = like;
    out.center_xy = 0.5 * (e.u0 + e.u1) * u + 0.5 * (e.v0 + e.v1) * v;
    out.half_extent = {std::max(kMinHalfM, 0.5 * (e.u1 - e.u0)),
                       std::max(kMinHalfM, 0.5 * (e.v1 - e.v0))};
    out.yaw_rad = std::atan2(u.y(), u.x());
    return out;
}

}  // namespace

std::vector<geometry::OrientedBox> CoveringBoxes(const ConvexRegion& region,
                                                 const geometry::OrientedBox& box, double strip_m,
                                                 double tolerance_m) {
    if (region.size() < 3 || !(strip_m > 0.0)) return {box};
    const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
    Eigen::Vector2d u(c, s), v(-s, c);
    if (box.half_extent.y() > box.half_extent.x()) std::swap(u, v);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector2d& p : region) {
        lo = std::min(lo, u.dot(p));
        hi = std::max(hi, u.dot(p));
    }
    const int strips = static_cast<int>(std::ceil((hi - lo) / strip_m));
    if (strips <= 1) return {box};
    // A run of strips is joined while both its sides stay within tolerance_m across the run
    // (the lowest and highest of each side, not just neighbours: a slanted side would creep).
    std::vector<StripExtent> joined;
    double low_v1 = 0.0, high_v0 = 0.0;  // of the last run: its lowest top, highest bottom
    for (int k = 0; k < strips; ++k) {
        const double u0 = lo + (hi - lo) * k / strips, u1 = lo + (hi - lo) * (k + 1) / strips;
        const StripExtent e = ExtentIn(region, u, v, u0, u1);
        if (e.empty) continue;
        if (!joined.empty()) {
            StripExtent& last = joined.back();
            const double v0 = std::min(last.v0, e.v0), v1 = std::max(last.v1, e.v1);
            const double lv1 = std::min(low_v1, e.v1), hv0 = std::max(high_v0, e.v0);
            if (v1 - lv1 <= tolerance_m && hv0 - v0 <= tolerance_m) {
                last.u1 = e.u1;
                last.v0 = v0;
                last.v1 = v1;
                low_v1 = lv1;
                high_v0 = hv0;
                continue;
            }
        }
        joined.push_back(e);
        low_v1 = e.v1;
        high_v0 = e.v0;
    }
    if (joined.size() <= 1) return {box};
    std::vector<geometry::OrientedBox> out;
    out.reserve(joined.size());
    for (const StripExtent& e : joined) out.push_back(BoxOf(e, u, v, box));
    return out;
}

}  // namespace ariadne::mission
