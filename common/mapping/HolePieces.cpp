#include "mapping/HolePieces.hpp"

#include <algorithm>
#include <numeric>

#include "mapping/EdgeIndex.hpp"

namespace ariadne::mapping {
namespace {

using geometry::Ring2;

Eigen::AlignedBox2d BoxOf(const Ring2& ring, double margin) {
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector2d& v : ring) box.extend(v);
    box.min().array() -= margin;
    box.max().array() += margin;
    return box;
}

/// The outer rings' edges in one grid, each with the polygon it belongs to.
struct OuterEdges {
    explicit OuterEdges(const std::vector<geometry::LabeledPolygon>& polygons)
        : index(Collect(polygons, owner), 0.0) {}

    static std::vector<geometry::LabeledSegment> Collect(
        const std::vector<geometry::LabeledPolygon>& polygons, std::vector<std::size_t>& owner) {
        std::vector<geometry::LabeledSegment> edges;
        for (std::size_t p = 0; p < polygons.size(); ++p) {
            const Ring2& ring = polygons[p].outer.vertices;
            for (std::size_t i = 0; i < ring.size(); ++i) {
                edges.push_back(
                    {ring[i], ring[i + 1 == ring.size() ? 0 : i + 1], geometry::EdgeLabel::kSeen});
                owner.push_back(p);
            }
        }
        return edges;
    }

    std::vector<std::size_t> owner;
    EdgeIndex index;
};

/// Per polygon: does its outer ring reach `box`?
void Reaching(const OuterEdges& outers, const Eigen::AlignedBox2d& box,
              std::vector<std::size_t>& scratch, std::vector<std::uint8_t>& reach) {
    std::fill(reach.begin(), reach.end(), 0);
    outers.index.InBox(box, scratch);
    for (std::size_t e : scratch) {
        const auto& edge = outers.index.edges()[e];
        if (!reach[outers.owner[e]] && SegmentMeetsBox(edge.a, edge.b, box))
            reach[outers.owner[e]] = 1;
    }
}

/// Per polygon: does its outer ring hold `p`? (parity of the crossings of a ray from p)
void Inside(const OuterEdges& outers, const Eigen::Vector2d& p, std::vector<std::size_t>& scratch,
            std::vector<std::uint8_t>& inside) {
    std::fill(inside.begin(), inside.end(), 0);
    outers.index.RayCrossings(p, scratch);
    for (std::size_t e : scratch) inside[outers.owner[e]] ^= 1;
}

/// For every hole, the holes of other polygons whose grown boxes overlap its own, in one list:
/// hole h's neighbours are holes[first[h]] .. holes[first[h + 1]), polygon by polygon, and within
/// one polygon in the order of their boxes' lower x.
struct Neighbourhood {
    std::vector<std::uint32_t> first;
    std::vector<std::uint32_t> holes;

    /// Replaces `out` with the neighbours of hole h that belong to polygon m, in that order.
    void Of(std::size_t h, std::size_t m, const std::vector<HoleRef>& refs,
            std::vector<std::size_t>& out) const {
        out.clear();
        const auto begin = holes.begin() + first[h], end = holes.begin() + first[h + 1];
        auto it = std::lower_bound(begin, end, m, [&](std::uint32_t j, std::size_t polygon) {
            return refs[j].polygon < polygon;
        });
        for (; it != end && refs[*it].polygon == m; ++it) out.push_back(*it);
    }
};

/// The neighbourhood by sort and sweep over x.
Neighbourhood Neighbours(const std::vector<HoleRef>& holes,
                         const std::vector<Eigen::AlignedBox2d>& boxes) {
    std::vector<std::uint32_t> order(holes.size());
    std::iota(order.begin(), order.end(), std::uint32_t{0});
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return boxes[a].min().x() < boxes[b].min().x();
    });
    // Both ends of every overlapping pair, in the sweep's order: each hole's partners come in
    // the order of their lower x.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::uint32_t i = order[k];
        for (std::size_t l = k + 1; l < order.size(); ++l) {
            const std::uint32_t j = order[l];
            if (boxes[j].min().x() > boxes[i].max().x()) break;
            if (holes[i].polygon != holes[j].polygon && boxes[i].intersects(boxes[j])) {
                pairs.emplace_back(i, j);
                pairs.emplace_back(j, i);
            }
        }
    }
    Neighbourhood out;
    out.first.assign(holes.size() + 2, 0);
    for (const auto& [i, j] : pairs) ++out.first[i + 2];
    for (std::size_t h = 2; h < out.first.size(); ++h) out.first[h] += out.first[h - 1];
    out.holes.resize(pairs.size());
    for (const auto& [i, j] : pairs) out.holes[out.first[i + 1]++] = j;
    out.first.pop_back();
    // Polygon by polygon, keeping the order within each (a stable insertion sort of short lists).
    for (std::size_t h = 0; h < holes.size(); ++h) {
        const auto begin = out.holes.begin() + out.first[h],
                   end = out.holes.begin() + out.first[h + 1];
        for (auto it = begin; it != end; ++it) {
            const std::uint32_t j = *it;
            auto at = it;
            for (; at != begin && holes[*(at - 1)].polygon > holes[j].polygon; --at)
                *at = *(at - 1);
            *at = j;
        }
    }
    return out;
}

/// True when `ring` holds the whole `box`: its box does, no edge meets the box, a corner is in it.
bool HoldsBox(const Ring2& ring, const Eigen::AlignedBox2d& ring_box,
              const Eigen::AlignedBox2d& box) {
    if (!ring_box.contains(box)) return false;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (SegmentMeetsBox(ring[i], ring[i + 1 == ring.size() ? 0 : i + 1], box)) return false;
    }
    return geometry::PointInRing(ring, box.min());
}

}  // namespace

bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::AlignedBox2d& box) {
    // Most segments asked about lie wholly to one side: their own box says so, in one branch.
    if ((std::max(a.x(), b.x()) < box.min().x()) | (std::min(a.x(), b.x()) > box.max().x()) |
        (std::max(a.y(), b.y()) < box.min().y()) | (std::min(a.y(), b.y()) > box.max().y()))
        return false;
    double t0 = 0.0, t1 = 1.0;
    const Eigen::Vector2d d = b - a;
    for (int axis = 0; axis < 2; ++axis) {
        // Lower bound: -d t <= a - min; upper bound: d t <= max - a.
        const double ps[2] = {-d[axis], d[axis]};
        const double qs[2] = {a[axis] - box.min()[axis], box.max()[axis] - a[axis]};
        for (int k = 0; k < 2; ++k) {
            if (ps[k] == 0.0) {
                if (qs[k] < 0.0) return false;
                continue;
            }
            const double t = qs[k] / ps[k];
            if (ps[k] < 0.0) {
                t0 = std::max(t0, t);
            } else {
                t1 = std::min(t1, t);
            }
            if (t0 > t1) return false;
        }
    }
    return true;
}

HolePiecePlan PlanHolePieces(const std::vector<geometry::LabeledPolygon>& polygons,
                             double margin_m) {
    std::vector<HoleRef> refs;
    std::vector<Eigen::AlignedBox2d> grown, exact;
    std::vector<Eigen::AlignedBox2d> outer_boxes;
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        outer_boxes.push_back(BoxOf(polygons[p].outer.vertices, 0.0));
        for (std::size_t h = 0; h < polygons[p].holes.size(); ++h) {
            refs.push_back({p, h});
            exact.push_back(BoxOf(polygons[p].holes[h].vertices, 0.0));
            grown.push_back(BoxOf(polygons[p].holes[h].vertices, margin_m));
        }
    }
    const auto ring = [&](std::size_t h) -> const Ring2& {
        return polygons[refs[h].polygon].holes[refs[h].hole].vertices;
    };
    const OuterEdges outers(polygons);
    const Neighbourhood neighbours = Neighbours(refs, grown);
    HolePiecePlan plan;
    plan.indexed.assign(refs.size(), false);
    std::vector<std::size_t> scratch, near;
    std::vector<std::uint8_t> reach(polygons.size()), inside(polygons.size());
    plan.pieces.reserve(refs.size());
    for (std::size_t h = 0; h < refs.size(); ++h) {
        const std::size_t k = refs[h].polygon;
        HolePiece piece{refs[h], PieceFate::kWhole, {}, {}, 0, grown[h]};
        Reaching(outers, grown[h], scratch, reach);
        plan.indexed[h] = plan.indexed[h] || reach[k];  // near its own outer ring: labels
        const Eigen::Vector2d probe = ring(h).front();
        bool inside_known = false;
        for (std::size_t m = 0; m < polygons.size() && piece.fate != PieceFate::kEmpty; ++m) {
            if (m == k) continue;
            if (reach[m]) {
                piece.outers.push_back(m);
                if (m > k) {
                    neighbours.Of(h, m, refs, near);
                    for (std::size_t j : near) piece.holes.push_back(refs[j]);
                }
                continue;
            }
            if (!outer_boxes[m].contains(probe)) continue;
            if (!inside_known) {
                Inside(outers, probe, scratch, inside);
                inside_known = true;
            }
            if (!inside[m]) continue;
            if (m < k) {  // an earlier outer region holds the whole hole
                piece.fate = PieceFate::kEmpty;
                break;
            }
            neighbours.Of(h, m, refs, near);
            if (std::any_of(near.begin(), near.end(),
                            [&](std::size_t j) { return HoldsBox(ring(j), exact[j], grown[h]); })) {
                continue;  // the box lies in a hole of m: m adds no free space here
            }
            if (near.empty()) {  // m's free space covers the box
                piece.fate = PieceFate::kEmpty;
                break;
            }
            ++piece.box_stand_ins;
            for (std::size_t j : near) piece.holes.push_back(refs[j]);
        }
        if (piece.fate != PieceFate::kEmpty) {
            const bool clipped = !piece.outers.empty() || piece.box_stand_ins > 0;
            piece.fate = clipped ? PieceFate::kClipped : PieceFate::kWhole;
        }
        if (piece.fate == PieceFate::kClipped) plan.indexed[h] = true;
        plan.pieces.push_back(std::move(piece));
    }
    // Holes clipped against another hole's piece lie under its edges: their labels count too.
    std::vector<std::size_t> first(polygons.size() + 1, 0);
    for (const HoleRef& r : refs) ++first[r.polygon + 1];
    std::partial_sum(first.begin(), first.end(), first.begin());
    for (const HolePiece& piece : plan.pieces) {
        if (piece.fate != PieceFate::kClipped) continue;
        for (const HoleRef& r : piece.holes) plan.indexed[first[r.polygon] + r.hole] = true;
    }
    return plan;
}

}  // namespace ariadne::mapping
