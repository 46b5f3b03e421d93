#include "mapping/ScanPolygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "geometry/Angles.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/VisibilityEnvelope.hpp"

namespace ariadne::mapping {
namespace {

using geometry::EdgeLabel;
constexpr double kPi = std::numbers::pi;
constexpr double kRadialSpanRad = 1e-9;  // narrower lines are seen edge-on

/// The bearings the polygon may span: [lo, hi] relative to the heading.
struct Span {
    double heading = 0.0;
    double lo = -kPi;
    double hi = kPi;
    bool full_circle = true;
};

/// A vertex of the polygon being built, scanner-centred frame; `out` labels the edge leaving it.
struct Vertex {
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    double phi = 0.0;
    EdgeLabel out = EdgeLabel::kUnseen;
    int line = -1;
    bool apex = false;
};

double BearingOf(const Span& span, const Eigen::Vector2d& p) {
    return geometry::WrapToPi(std::atan2(p.y(), p.x()) - span.heading);
}

/// Clips an occluder whose bearings run from phi0 to phi1 (phi1 may pass pi) to the span,
/// splitting it at the backward ray, and appends the parts that remain.
void AddClipped(Occluder o, const Span& span, std::vector<Occluder>& out) {
    std::vector<Occluder> parts;
    if (o.phi1 > kPi) {
        Occluder tail = o;
        const Eigen::Vector2d cut = PointAt(o, span.heading, kPi);
        o.p1 = cut;
        tail.p0 = cut;
        tail.phi0 = -kPi;
        tail.phi1 = o.phi1 - 2.0 * kPi;
        o.phi1 = kPi;
        parts.push_back(tail);
    }
    parts.push_back(o);
    for (Occluder& part : parts) {
        if (part.phi1 < span.lo || part.phi0 > span.hi) continue;
        if (part.point &&
            (BearingOf(span, part.centre) < span.lo || BearingOf(span, part.centre) > span.hi)) {
            continue;
        }
        if (part.phi0 < span.lo) part.p0 = PointAt(part, span.heading, part.phi0 = span.lo);
        if (part.phi1 > span.hi) part.p1 = PointAt(part, span.heading, part.phi1 = span.hi);
        out.push_back(part);
    }
}

/// A cluster (or a line seen edge-on) at `c` occludes a small fan of bearings around its own.
Occluder PointOccluder(const Eigen::Vector2d& c, const Span& span, double half_angle,
                       std::size_t source) {
    const double beta = BearingOf(span, c);
    const double w = std::max(half_angle, 1e-6);
    const Eigen::Rotation2Dd turn(w);
    Occluder o;
    o.p0 = turn.inverse() * c / std::cos(w);
    o.p1 = turn * c / std::cos(w);
    o.phi0 = beta - w;
    o.phi1 = beta + w;
    o.point = true;
    o.centre = c;
    o.source = source;
    return o;
}

/// Turns the detected lines into occluders around the scanner (the rules of docs/algorithms.md).
std::vector<Occluder> MakeOccluders(const std::vector<DetectedLine>& lines,
                                    const Eigen::Vector2d& origin, const Span& span,
                                    const PolygonConfig& config, ScanPolygonResult& stats) {
    std::vector<Occluder> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        Eigen::Vector2d a = lines[i].a_m - origin;
        Eigen::Vector2d b = lines[i].b_m - origin;
        if (geometry::DistanceToSegment(Eigen::Vector2d::Zero(), a, b) <
            config.min_line_distance_m) {
            ++stats.lines_near;
            continue;
        }
        double phi_a = BearingOf(span, a);
        const double span_ab = geometry::WrapToPi(BearingOf(span, b) - phi_a);
        if (lines[i].IsPoint() || std::abs(span_ab) < kRadialSpanRad) {
            if (!lines[i].IsPoint()) ++stats.lines_radial;
            const Eigen::Vector2d& nearest = a.norm() <= b.norm() ? a : b;
            AddClipped(PointOccluder(nearest, span, config.point_shadow_half_angle_rad, i), span,
                       out);
            continue;
        }
        if (span_ab < 0.0) std::swap(a, b), phi_a = BearingOf(span, a);
        Occluder o;
        o.p0 = a;
        o.p1 = b;
        o.phi0 = phi_a;
        o.phi1 = phi_a + std::abs(span_ab);
        o.source = i;
        AddClipped(o, span, out);
    }
    return out;
}

void Append(std::vector<Vertex>& chain, const Vertex& v, double merge_m) {
    if (!chain.empty() && (chain.back().p - v.p).norm() < merge_m) {
        chain.back().out = v.out;  // the edge between them vanishes; keep the one leaving v
        chain.back().line = v.line;
        return;
    }
    chain.push_back(v);
}

/// Walks the envelope in bearing order: visible pieces of lines become seen edges, clusters
/// become single vertices; whatever joins them is unseen.
std::vector<Vertex> Chain(const std::vector<EnvelopePiece>& pieces,
                          const std::vector<Occluder>& occluders, const Span& span,
                          double merge_m) {
    std::vector<Vertex> chain;
    for (const EnvelopePiece& piece : pieces) {
        if (!piece.occluder) continue;
        const Occluder& o = occluders[*piece.occluder];
        if (o.point) {
            const double beta = BearingOf(span, o.centre);
            const double margin = 1e-3 * (piece.phi1 - piece.phi0);
            const bool inside = beta > piece.phi0 + margin && beta < piece.phi1 - margin;
            const double phi = inside ? beta : 0.5 * (piece.phi0 + piece.phi1);
            const Eigen::Vector2d p = inside ? o.centre : PointAt(o, span.heading, phi);
            Append(chain, {p, phi, EdgeLabel::kUnseen, -1, false}, merge_m);
            continue;
        }
        const int line = static_cast<int>(o.source);
        Append(chain, {PointAt(o, span.heading, piece.phi0), piece.phi0, EdgeLabel::kSeen, line},
               merge_m);
        Append(chain, {PointAt(o, span.heading, piece.phi1), piece.phi1, EdgeLabel::kUnseen, -1},
               merge_m);
    }
    return chain;
}

/// The point where the line through `end` along `along` (unit) meets the ray at bearing `phi`
/// (relative to the heading), or `end + max_m * along` when that lies farther or the ray misses
/// the line ahead; scanner-centred frame.
Eigen::Vector2d ExtendAlong(const Eigen::Vector2d& end, const Eigen::Vector2d& along,
                            const Span& span, double phi, double max_m) {
    const Eigen::Vector2d u = BearingDirection(span.heading, phi);
    const double denominator = u.x() * along.y() - u.y() * along.x();
    const double s =
        std::abs(denominator) > 1e-12 ? -(u.x() * end.y() - u.y() * end.x()) / denominator : max_m;
    return end + std::clamp(std::isfinite(s) ? s : max_m, 0.0, max_m) * along;
}

/// True when q lies beyond the line through a and b, on the side away from the scanner (the
/// origin of the scanner-centred frame), by more than a millimetre: a chord along the wall (the
/// pieces of one fit, LineDetectionConfig::max_seen_gap_m) is not behind it.
bool BeyondLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
    constexpr double kMarginM = 1e-3;
    const Eigen::Vector2d d = (b - a).normalized();
    const auto side = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d r = p - a;
        return d.x() * r.y() - d.y() * r.x();  // signed distance from the line, m
    };
    const double scanner = side(Eigen::Vector2d::Zero());
    const double other = side(q);
    return std::abs(other) > kMarginM && other * scanner < 0.0;
}

/// The end `end` of the seen edge from `other` continued along it to the ray at `phi_limit`
/// (no farther than max_m), or nothing when that adds less than a millimetre.
std::optional<Vertex> WallEndVertex(const Vertex& end, const Vertex& other, double phi_limit,
                                    double max_m, const Span& span) {
    const Eigen::Vector2d along = (end.p - other.p).normalized();
    const Eigen::Vector2d x = ExtendAlong(end.p, along, span, phi_limit, max_m);
    if ((x - end.p).norm() < 1e-3) return std::nullopt;
    return Vertex{x, BearingOf(span, x), EdgeLabel::kUnseen, -1, false};
}

/// End extension (docs/algorithms.md): a seen edge ends at its last return, but the wall may go
/// on up to the neighbouring ray. Where the unseen chord leaving a seen edge's end runs behind
/// the wall's line (the rays passed the end), the end is continued along the wall to the next
/// ray's bearing (at most the chord's far end, at most max_m) by an unseen edge; likewise
/// before a seen edge's start. A chord coming forward (something nearer, or the wall turning
/// towards the scanner) is left alone: the continuation would lie behind it. Beam footprints of
/// stray returns are not walls and are not continued.
std::vector<Vertex> ExtendWallEnds(const std::vector<Vertex>& ring,
                                   const std::vector<DetectedLine>& lines, const Span& span,
                                   double ray_step_rad, double max_m) {
    if (ray_step_rad <= 0.0 || max_m <= 0.0 || ring.size() < 3) return ring;
    const std::size_t n = ring.size();
    const auto wall = [&](const Vertex& v) {
        return v.out == EdgeLabel::kSeen && v.line >= 0 &&
               !lines[static_cast<std::size_t>(v.line)].beam_footprint;
    };
    std::vector<Vertex> out;
    out.reserve(n + 8);
    for (std::size_t i = 0; i < n; ++i) {
        const Vertex& prev = ring[(i + n - 1) % n];
        const Vertex& v = ring[i];
        const Vertex& next = ring[(i + 1) % n];
        // v starts a seen edge and the chord into it comes from behind the wall's line.
        if (wall(v) && prev.out == EdgeLabel::kUnseen && !prev.apex &&
            BeyondLine(v.p, next.p, prev.p)) {
            const double limit =
                v.phi - std::min(ray_step_rad, geometry::WrapToPi(v.phi - prev.phi));
            if (auto x = WallEndVertex(v, next, limit, max_m, span)) out.push_back(*x);
        }
        out.push_back(v);
        // v ends a seen edge and the chord leaving it runs behind the wall's line.
        if (wall(prev) && v.out == EdgeLabel::kUnseen && !next.apex && !v.apex &&
            BeyondLine(prev.p, v.p, next.p)) {
            const double limit =
                v.phi + std::min(ray_step_rad, geometry::WrapToPi(next.phi - v.phi));
            if (auto x = WallEndVertex(v, prev, limit, max_m, span)) out.push_back(*x);
        }
    }
    return out;
}

/// Unseen chords wider than max_chord_angle_rad get vertices in between so that every edge spans
/// less than pi as seen from the scanner (the polygon stays star-shaped, hence simple).
std::vector<Vertex> SplitWideChords(const std::vector<Vertex>& ring, const Span& span,
                                    const PolygonConfig& config) {
    std::vector<Vertex> out;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vertex& u = ring[i];
        const Vertex& v = ring[(i + 1) % ring.size()];
        out.push_back(u);
        if (u.apex || v.apex || u.out == EdgeLabel::kSeen) continue;  // seen edges span < pi
        double width = v.phi - u.phi;
        if (i + 1 == ring.size()) width += 2.0 * kPi;  // the closing chord of a full circle
        if (width <= config.max_chord_angle_rad) continue;
        const int parts = static_cast<int>(std::ceil(width / config.max_chord_angle_rad));
        Occluder chord;
        chord.p0 = u.p;
        chord.p1 = v.p;
        for (int k = 1; k < parts; ++k) {
            const double phi = u.phi + width * k / parts;
            const double r = RangeAt(chord, span.heading, phi);
            const double range = std::isfinite(r) && r > 0.0 ? std::max(r, config.chord_min_range_m)
                                                             : config.chord_min_range_m;
            out.push_back({range * BearingDirection(span.heading, phi), geometry::WrapToPi(phi),
                           EdgeLabel::kUnseen, -1, false});
        }
    }
    return out;
}

}  // namespace

ScanPolygonResult BuildScanPolygon(const std::vector<DetectedLine>& lines,
                                   const SliceViewpoint& viewpoint, const PolygonConfig& config) {
    ScanPolygonResult result;
    result.lines_in = lines.size();
    Span span;
    span.heading = viewpoint.heading_rad;
    span.full_circle = viewpoint.fan_rad >= 2.0 * kPi;
    if (!span.full_circle) {
        span.hi = std::min(kPi, 0.5 * viewpoint.fan_rad + config.fan_margin_rad);
        span.lo = -span.hi;
    }
    const std::vector<Occluder> occluders =
        MakeOccluders(lines, viewpoint.position_m, span, config, result);
    const std::vector<EnvelopePiece> pieces =
        LowerEnvelope(occluders, span.heading, span.lo, span.hi);

    std::vector<bool> visible(lines.size(), false);
    for (const EnvelopePiece& piece : pieces) {
        if (piece.occluder) visible[occluders[*piece.occluder].source] = true;
    }
    result.lines_hidden =
        static_cast<std::size_t>(std::count(visible.begin(), visible.end(), false)) -
        result.lines_near;

    std::vector<Vertex> ring = Chain(pieces, occluders, span, config.vertex_merge_m);
    if (span.full_circle && ring.size() > 1 &&
        (ring.front().p - ring.back().p).norm() < config.vertex_merge_m) {
        ring.pop_back();  // the piece cut at the backward ray closes on itself
    }
    if (!span.full_circle && !ring.empty()) {
        ring.insert(ring.begin(),
                    Vertex{Eigen::Vector2d::Zero(), span.lo, EdgeLabel::kUnseen, -1, true});
        ring.back().out = EdgeLabel::kUnseen;
        ring.back().line = -1;
    }
    ring = ExtendWallEnds(ring, lines, span, viewpoint.ray_step_rad, config.max_end_extension_m);
    ring = SplitWideChords(ring, span, config);
    if (ring.size() < 3) {
        result.reason =
            lines.empty() ? "no lines in the slice" : "fewer than three distinct vertices in view";
        return result;
    }

    geometry::LabeledRing outer;
    for (const Vertex& v : ring) {
        outer.vertices.push_back(v.p + viewpoint.position_m);
        outer.labels.push_back(v.out);
        result.edge_line.push_back(v.out == EdgeLabel::kSeen ? v.line : -1);
    }
    const double signed_area = geometry::SignedArea(outer.vertices);
    if (signed_area < config.min_area_m2) {
        result.reason = "polygon area " + std::to_string(signed_area) + " m^2 below min_area_m2";
        result.edge_line.clear();
        return result;
    }
    if (!IsSimpleExact(outer.vertices)) {
        result.reason = "construction produced a non-simple ring (please report the input)";
        result.edge_line.clear();
        return result;
    }
    result.polygon.outer = std::move(outer);
    result.valid = true;
    result.area_m2 = signed_area;
    result.seen_length_m = geometry::LabeledLength(result.polygon, EdgeLabel::kSeen);
    result.unseen_length_m = geometry::LabeledLength(result.polygon, EdgeLabel::kUnseen);
    return result;
}

}  // namespace ariadne::mapping
