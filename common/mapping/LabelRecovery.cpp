#include "mapping/LabelRecovery.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace ariadne::mapping {
namespace {

using geometry::EdgeLabel;

struct Interval {
    double lo = 0.0;
    double hi = 0.0;
};

enum class Cover : std::uint8_t { kSeen, kUnseen, kNone };

/// A stretch [lo, hi] (m along the edge) of one result edge and what covers it.
struct Piece {
    double lo = 0.0;
    double hi = 0.0;
    Cover cover = Cover::kNone;
};

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// Interval [a, b] intersected with where k*s + c lies in [lo, hi], for s in [a, b].
std::optional<Interval> Restrict(Interval in, double k, double c, double lo, double hi) {
    if (std::abs(k) < 1e-12) {
        if (c < lo || c > hi) return std::nullopt;
        return in;
    }
    const double t0 = (lo - c) / k, t1 = (hi - c) / k;
    in.lo = std::max(in.lo, std::min(t0, t1));  // min and max, not a swap: no branch
    in.hi = std::min(in.hi, std::max(t0, t1));
    if (in.hi <= in.lo) return std::nullopt;
    return in;
}

/// Where along the result edge p + s u, s in [0, length], the input edge e lies on it.
/// `tol` bounds the distance off e's line; coverage ends exactly at e's ends (rounding gaps there
/// are shorter than min_label_run_m and Smooth closes them).
std::optional<Interval> Coverage(const Eigen::Vector2d& p, const Eigen::Vector2d& u, double length,
                                 const geometry::LabeledSegment& e, double tol, double max_sin) {
    const Eigen::Vector2d d = e.b - e.a;
    const double d2 = d.squaredNorm();
    if (d2 == 0.0) return std::nullopt;
    // |sin| of the angle between the edges above max_sin, without the root. Short result edges
    // (rounding at crossings) have no reliable direction.
    const double cross = Cross(u, d);
    if (cross * cross > max_sin * max_sin * d2 && length > 4.0 * tol) return std::nullopt;
    const double e_length = std::sqrt(d2);
    const Eigen::Vector2d ue = d / e_length;
    const Eigen::Vector2d ne(-ue.y(), ue.x());
    const Eigen::Vector2d rel = p - e.a;
    auto in = Restrict({0.0, length}, ne.dot(u), ne.dot(rel), -tol, tol);  // off the line
    if (!in) return std::nullopt;
    return Restrict(*in, ue.dot(u), ue.dot(rel), 0.0, e_length);  // within its ends
}

bool Contains(const std::vector<Interval>& intervals, double s) {
    return std::any_of(intervals.begin(), intervals.end(),
                       [&](const Interval& i) { return i.lo <= s && s <= i.hi; });
}

std::vector<Piece> Pieces(double length, const std::vector<Interval>& seen,
                          const std::vector<Interval>& unseen) {
    std::vector<double> cuts{0.0, length};
    for (const auto* list : {&seen, &unseen}) {
        for (const Interval& i : *list) {
            if (i.lo > 0.0 && i.lo < length) cuts.push_back(i.lo);
            if (i.hi > 0.0 && i.hi < length) cuts.push_back(i.hi);
        }
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<Piece> pieces;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        if (cuts[k + 1] - cuts[k] <= 1e-12) continue;
        const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
        const Cover cover = Contains(seen, mid)     ? Cover::kSeen
                            : Contains(unseen, mid) ? Cover::kUnseen
                                                    : Cover::kNone;
        if (!pieces.empty() && pieces.back().cover == cover) {
            pieces.back().hi = cuts[k + 1];
        } else {
            pieces.push_back({cuts[k], cuts[k + 1], cover});
        }
    }
    return pieces;
}

Eigen::Vector2d OnGrid(const Eigen::Vector2d& p, double scale) {
    return {std::round(p.x() * scale) / scale, std::round(p.y() * scale) / scale};
}

EdgeLabel LabelOf(Cover c) { return c == Cover::kSeen ? EdgeLabel::kSeen : EdgeLabel::kUnseen; }

/// Short runs between (or next to) runs of one label take that label; then equal labels merge.
std::vector<Piece> Smooth(std::vector<Piece> pieces, double min_run) {
    for (std::size_t k = 0; k < pieces.size() && pieces.size() > 1; ++k) {
        if (pieces[k].hi - pieces[k].lo >= min_run) continue;
        const Piece* before = k > 0 ? &pieces[k - 1] : nullptr;
        const Piece* after = k + 1 < pieces.size() ? &pieces[k + 1] : nullptr;
        if (before && after && LabelOf(before->cover) != LabelOf(after->cover)) continue;
        pieces[k].cover = (before ? before : after)->cover;
    }
    std::vector<Piece> merged;
    for (const Piece& p : pieces) {
        if (!merged.empty() && LabelOf(merged.back().cover) == LabelOf(p.cover)) {
            merged.back().hi = p.hi;
            if (p.cover == Cover::kNone) merged.back().cover = Cover::kNone;
        } else {
            merged.push_back(p);
        }
    }
    return merged;
}

}  // namespace

RelabeledRing RelabelRing(const geometry::Ring2& ring, const EdgeIndex& inputs,
                          const UnionConfig& config) {
    RelabeledRing out;
    const double tol = config.label_tolerance_m;
    const double max_sin = std::sin(config.label_max_angle_rad);
    thread_local std::vector<std::size_t> near;
    thread_local std::vector<Interval> seen, unseen;
    // An edge listed in several cells of a query is taken once: the query's number marks it.
    thread_local std::vector<std::uint32_t> taken;
    thread_local std::uint32_t query = 0;
    if (taken.size() < inputs.edges().size()) taken.assign(inputs.edges().size(), query);
    const double slack = tol + 1e-9;  // the box test below, with room for rounding
    out.ring.vertices.reserve(ring.size());
    out.ring.labels.reserve(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Eigen::Vector2d& p = ring[i];
        const Eigen::Vector2d& q = ring[i + 1 == ring.size() ? 0 : i + 1];
        const double length = (q - p).norm();
        if (length == 0.0) continue;
        const Eigen::Vector2d u = (q - p) / length;
        seen.clear();
        unseen.clear();
        // Longer edges take only nearly parallel ones (the angle test in Coverage).
        std::size_t candidates = 0;
        if (length > 4.0 * tol) {
            candidates = inputs.NearAlong(p, q, config.label_max_angle_rad, near);
        } else {
            inputs.NearUnsorted(p, q, near);
            candidates = near.size();
        }
        if (++query == 0) std::fill(taken.begin(), taken.end(), query++);  // wrapped around
        const Eigen::Vector2d lo = p.cwiseMin(q).array() - slack;
        const Eigen::Vector2d hi = p.cwiseMax(q).array() + slack;
        // The candidates worth a Coverage, kept in place without branches (both tests go either
        // way at random): each edge once, and only where its box comes near enough, since a
        // cover lies within tol of e and on p-q.
        std::size_t kept = 0;
        for (std::size_t n = 0; n < candidates; ++n) {
            const std::size_t k = near[n];
            const bool first = taken[k] != query;
            taken[k] = query;
            const geometry::LabeledSegment& e = inputs.edges()[k];
            const bool apart =
                (std::max(e.a.x(), e.b.x()) < lo.x()) | (std::min(e.a.x(), e.b.x()) > hi.x()) |
                (std::max(e.a.y(), e.b.y()) < lo.y()) | (std::min(e.a.y(), e.b.y()) > hi.y());
            near[kept] = k;
            kept += first & !apart ? 1 : 0;
        }
        for (std::size_t n = 0; n < kept; ++n) {
            const geometry::LabeledSegment& e = inputs.edges()[near[n]];
            const auto cover = Coverage(p, u, length, e, tol, max_sin);
            if (!cover) continue;
            (e.label == EdgeLabel::kSeen ? seen : unseen).push_back(*cover);
            // A seen edge covering the whole edge decides it: no other cover can change that.
            if (e.label == EdgeLabel::kSeen && cover->lo <= 1e-12 && cover->hi >= length - 1e-12)
                break;
        }
        const auto whole = [&](const std::vector<Interval>& list) {
            return std::any_of(list.begin(), list.end(), [&](const Interval& i) {
                return i.lo <= 1e-12 && i.hi >= length - 1e-12;
            });
        };
        if (whole(seen) || (seen.empty() && whole(unseen))) {  // the common case: one input edge
            const bool is_seen = !seen.empty();
            out.ring.vertices.push_back(p);
            out.ring.labels.push_back(is_seen ? EdgeLabel::kSeen : EdgeLabel::kUnseen);
            (is_seen ? out.stats.seen_m : out.stats.unseen_m) += length;
            continue;
        }
        const std::vector<Piece> pieces =
            Smooth(Pieces(length, seen, unseen), config.min_label_run_m);
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const Piece& piece = pieces[k];
            // Split points go onto the integer grid, so that merging again reproduces them; one
            // that lands on an end of the edge is no split at all.
            const Eigen::Vector2d v = k == 0 ? p : OnGrid(p + piece.lo * u, config.scale_per_m);
            if (k > 0 && (v == out.ring.vertices.back() || v == q)) {
                if (v != q) out.ring.labels.back() = LabelOf(piece.cover);
            } else {
                out.ring.vertices.push_back(v);
                out.ring.labels.push_back(LabelOf(piece.cover));
            }
            const double run = piece.hi - piece.lo;
            (piece.cover == Cover::kSeen ? out.stats.seen_m : out.stats.unseen_m) += run;
            if (piece.cover == Cover::kNone) out.stats.uncovered_m += run;
        }
    }
    return out;
}

}  // namespace ariadne::mapping
