#include "world/WallGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ariadne::world {
namespace {

constexpr double kMiterLimit = 4.0;  // miter length / half thickness beyond which ends are square

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d Left(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

// Corner of the slab on one side (side = +1 left, -1 right) at a joint from direction u_in to
// u_out at point p; nullopt when the joint is too sharp for a miter.
std::optional<Eigen::Vector2d> MiterCorner(const Eigen::Vector2d& p, const Eigen::Vector2d& u_in,
                                           const Eigen::Vector2d& u_out, double side, double w) {
    const Eigen::Vector2d n_in = side * w * Left(u_in);
    const Eigen::Vector2d n_out = side * w * Left(u_out);
    const double denom = Cross(u_in, u_out);
    if (std::abs(denom) < 1e-9) {
        if (u_in.dot(u_out) > 0.0) return p + n_in;  // straight on
        return std::nullopt;                         // folds back onto itself
    }
    // p + n_in + a u_in = p + n_out + b u_out, solved for a.
    const double a = Cross(n_out - n_in, u_out) / denom;
    const Eigen::Vector2d corner = p + n_in + a * u_in;
    if ((corner - p).norm() > kMiterLimit * w) return std::nullopt;
    return corner;
}

struct SegmentEnds {
    Eigen::Vector2d start_right, start_left, end_right, end_left;
};

// Slab corners of segment i, mitred against neighbours where the polyline continues.
SegmentEnds SlabCorners(const WallsSpec& spec, std::size_t i, std::size_t segments) {
    const std::size_t n = spec.points.size();
    const auto point = [&](std::size_t k) { return spec.points[k % n]; };
    const auto dir = [&](std::size_t k) { return (point(k + 1) - point(k)).normalized(); };
    const double w = 0.5 * spec.thickness_m;
    const Eigen::Vector2d u = dir(i);
    const Eigen::Vector2d a = point(i);
    const Eigen::Vector2d b = point(i + 1);
    SegmentEnds ends{a - w * Left(u), a + w * Left(u), b - w * Left(u), b + w * Left(u)};
    const bool has_prev = spec.closed || i > 0;
    const bool has_next = spec.closed || i + 1 < segments;
    if (has_prev) {
        const Eigen::Vector2d u_prev = dir((i + segments - 1) % segments);
        const auto r = MiterCorner(a, u_prev, u, -1.0, w);
        const auto l = MiterCorner(a, u_prev, u, +1.0, w);
        if (r && l) {
            ends.start_right = *r;
            ends.start_left = *l;
        } else {
            ends.start_right = a - w * Left(u) - w * u;  // square end for a hairpin joint
            ends.start_left = a + w * Left(u) - w * u;
        }
    }
    if (has_next) {
        const Eigen::Vector2d u_next = dir((i + 1) % segments);
        const auto r = MiterCorner(b, u, u_next, -1.0, w);
        const auto l = MiterCorner(b, u, u_next, +1.0, w);
        if (r && l) {
            ends.end_right = *r;
            ends.end_left = *l;
        } else {
            ends.end_right = b - w * Left(u) + w * u;  // square end for a hairpin joint
            ends.end_left = b + w * Left(u) + w * u;
        }
    }
    // A segment shorter than its neighbours' miters would fold over: keep it a plain slab.
    if ((ends.end_right - ends.start_right).dot(u) <= 0.0 ||
        (ends.end_left - ends.start_left).dot(u) <= 0.0) {
        ends = {a - w * Left(u), a + w * Left(u), b - w * Left(u), b + w * Left(u)};
    }
    return ends;
}

// Solid z intervals of [0, height] minus the union of the removed intervals.
std::vector<std::pair<double, double>> SolidIntervals(
    double height, std::vector<std::pair<double, double>> removed) {
    std::sort(removed.begin(), removed.end());
    std::vector<std::pair<double, double>> solid;
    double z = 0.0;
    for (const auto& [lo, hi] : removed) {
        if (lo > z) solid.emplace_back(z, lo);
        z = std::max(z, hi);
    }
    if (z < height) solid.emplace_back(z, height);
    return solid;
}

}  // namespace

geometry::Ring2 ClipHalfPlane(const geometry::Ring2& polygon, const Eigen::Vector2d& dir,
                              double offset) {
    geometry::Ring2 out;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& p = polygon[i];
        const Eigen::Vector2d& q = polygon[(i + 1) % n];
        const double dp = dir.dot(p) - offset;
        const double dq = dir.dot(q) - offset;
        if (dp >= 0.0) out.push_back(p);
        if ((dp >= 0.0) != (dq >= 0.0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    // A cut through a vertex adds it twice.
    geometry::Ring2 unique;
    for (const auto& p : out) {
        if (unique.empty() || (p - unique.back()).norm() > 1e-12) unique.push_back(p);
    }
    while (unique.size() > 1 && (unique.front() - unique.back()).norm() <= 1e-12) unique.pop_back();
    return unique;
}

std::vector<PrismSolid> WallPieces(const WallsSpec& spec) {
    std::vector<PrismSolid> pieces;
    const std::size_t segments = spec.closed ? spec.points.size() : spec.points.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const SegmentEnds e = SlabCorners(spec, i, segments);
        const geometry::Ring2 slab{e.start_right, e.end_right, e.end_left, e.start_left};
        const Eigen::Vector2d a = spec.points[i];
        const Eigen::Vector2d u = (spec.points[(i + 1) % spec.points.size()] - a).normalized();
        std::vector<double> cuts;
        for (const auto& o : spec.openings) {
            if (o.segment != static_cast<int>(i)) continue;
            cuts.push_back(o.offset_m);
            cuts.push_back(o.offset_m + o.width_m);
        }
        std::sort(cuts.begin(), cuts.end());
        cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
        cuts.insert(cuts.begin(), -std::numeric_limits<double>::infinity());
        cuts.push_back(std::numeric_limits<double>::infinity());
        for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
            const double s0 = cuts[k];
            const double s1 = cuts[k + 1];
            std::vector<std::pair<double, double>> removed;
            for (const auto& o : spec.openings) {
                if (o.segment == static_cast<int>(i) && o.offset_m <= s0 &&
                    o.offset_m + o.width_m >= s1) {
                    removed.emplace_back(o.bottom_m, o.top_m);
                }
            }
            geometry::Ring2 part = slab;
            if (std::isfinite(s0)) part = ClipHalfPlane(part, u, u.dot(a) + s0);
            if (std::isfinite(s1)) part = ClipHalfPlane(part, -u, -(u.dot(a) + s1));
            if (part.size() < 3 || std::abs(geometry::SignedArea(part)) < 1e-12) continue;
            for (const auto& [z0, z1] : SolidIntervals(spec.height_m, removed)) {
                pieces.push_back({part, z0, z1});
            }
        }
    }
    return pieces;
}

}  // namespace ariadne::world
