#include "mapping/UnionPlan.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "mapping/EdgeIndex.hpp"

namespace ariadne::mapping {
namespace {

Eigen::AlignedBox2d BoxOf(const geometry::Ring2& ring, double margin) {
    Eigen::AlignedBox2d box;
    for (const Eigen::Vector2d& v : ring) box.extend(v);
    if (!box.isEmpty()) {
        box.min().array() -= margin;
        box.max().array() += margin;
    }
    return box;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// True when the closed segments a-b and c-d come within `d` of each other.
bool SegmentsWithin(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& e, double d) {
    // Box test first: almost every pair is far apart.
    if (std::min(a.x(), b.x()) - d > std::max(c.x(), e.x()) ||
        std::min(c.x(), e.x()) - d > std::max(a.x(), b.x()) ||
        std::min(a.y(), b.y()) - d > std::max(c.y(), e.y()) ||
        std::min(c.y(), e.y()) - d > std::max(a.y(), b.y())) {
        return false;
    }
    const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, e - a);
    const double d3 = Cross(e - c, a - c), d4 = Cross(e - c, b - c);
    if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return true;  // they cross
    return geometry::DistanceToSegment(a, c, e) <= d || geometry::DistanceToSegment(b, c, e) <= d ||
           geometry::DistanceToSegment(c, a, b) <= d || geometry::DistanceToSegment(e, a, b) <= d;
}

}  // namespace

bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::AlignedBox2d& box) {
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

bool SegmentNearRegion(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const geometry::Ring2& ring, const Eigen::AlignedBox2d& box, double margin) {
    if (box.contains(a) && geometry::PointInRing(ring, a)) return true;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (SegmentsWithin(a, b, ring[i], ring[(i + 1) % ring.size()], margin)) return true;
    }
    return false;
}

bool RegionsNear(const geometry::Ring2& p, const Eigen::AlignedBox2d& p_box,
                 const geometry::Ring2& q, const Eigen::AlignedBox2d& q_box, double margin) {
    if ((p_box.contains(q.front()) && geometry::PointInRing(p, q.front())) ||
        (q_box.contains(p.front()) && geometry::PointInRing(q, p.front()))) {
        return true;
    }
    // Only edges that reach the other ring's box (grown by 2 margin) can come that near it: most
    // edges of two neighbouring rings are skipped by one box test instead of |p| |q| pair tests.
    const double d = 2.0 * margin;
    const auto reaches = [d](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::AlignedBox2d& box) {
        return std::min(a.x(), b.x()) - d <= box.max().x() &&
               std::max(a.x(), b.x()) + d >= box.min().x() &&
               std::min(a.y(), b.y()) - d <= box.max().y() &&
               std::max(a.y(), b.y()) + d >= box.min().y();
    };
    const auto reaching = [&](const geometry::Ring2& ring, const Eigen::AlignedBox2d& box) {
        std::vector<std::size_t> out;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            if (reaches(ring[i], ring[(i + 1) % ring.size()], box)) out.push_back(i);
        }
        return out;
    };
    const std::vector<std::size_t> p_edges = reaching(p, q_box);
    if (p_edges.empty()) return false;
    const std::vector<std::size_t> q_edges = reaching(q, p_box);
    for (std::size_t i : p_edges) {
        for (std::size_t j : q_edges) {
            if (SegmentsWithin(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()], d))
                return true;
        }
    }
    return false;
}

namespace {

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

/// Groups items whose boxes overlap and that `near` accepts (sweep over x), as union-find roots.
template <typename Near>
std::vector<std::size_t> Overlaps(const std::vector<Eigen::AlignedBox2d>& boxes, Near&& near) {
    std::vector<std::size_t> parent(boxes.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    std::vector<std::size_t> order = parent;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return boxes[a].min().x() < boxes[b].min().x();
    });
    std::vector<std::size_t> active;
    for (std::size_t i : order) {
        std::erase_if(active,
                      [&](std::size_t j) { return boxes[j].max().x() < boxes[i].min().x(); });
        for (std::size_t j : active) {
            if (Root(parent, i) != Root(parent, j) && boxes[i].intersects(boxes[j]) && near(i, j)) {
                parent[Root(parent, i)] = Root(parent, j);
            }
        }
        active.push_back(i);
    }
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = Root(parent, i);
    return parent;
}

}  // namespace

UnionPlan PlanUnion(const std::vector<geometry::LabeledPolygon>& polygons, double margin_m) {
    UnionPlan plan;
    std::vector<Eigen::AlignedBox2d> hole_boxes, outer_boxes;
    std::vector<geometry::LabeledSegment> outer_edges;
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        const auto& outer = polygons[p].outer.vertices;
        outer_boxes.push_back(BoxOf(outer, 0.0));
        for (std::size_t i = 0; i < outer.size(); ++i) {
            outer_edges.push_back(
                {outer[i], outer[(i + 1) % outer.size()], geometry::EdgeLabel::kSeen});
        }
        for (std::size_t h = 0; h < polygons[p].holes.size(); ++h) {
            plan.holes.push_back({p, h});
            hole_boxes.push_back(BoxOf(polygons[p].holes[h].vertices, margin_m));
        }
    }
    // A hole whose grown box meets an outer ring must go through the global union.
    const EdgeIndex outer_index(std::move(outer_edges), 0.0);
    std::vector<bool> near_outer(plan.holes.size(), false);
    std::vector<std::size_t> candidates;
    for (std::size_t h = 0; h < plan.holes.size(); ++h) {
        outer_index.InBox(hole_boxes[h], candidates);
        const auto& ring = polygons[plan.holes[h].polygon].holes[plan.holes[h].hole].vertices;
        near_outer[h] = std::any_of(candidates.begin(), candidates.end(), [&](std::size_t e) {
            const auto& edge = outer_index.edges()[e];
            return SegmentMeetsBox(edge.a, edge.b, hole_boxes[h]) &&
                   SegmentNearRegion(edge.a, edge.b, ring, hole_boxes[h], margin_m);
        });
    }
    const auto ring_of = [&](std::size_t h) -> const geometry::Ring2& {
        return polygons[plan.holes[h].polygon].holes[plan.holes[h].hole].vertices;
    };
    const std::vector<std::size_t> root = Overlaps(hole_boxes, [&](std::size_t i, std::size_t j) {
        return RegionsNear(ring_of(i), hole_boxes[i], ring_of(j), hole_boxes[j], margin_m);
    });
    std::vector<std::size_t> by_root(plan.holes.size());
    std::iota(by_root.begin(), by_root.end(), std::size_t{0});
    std::stable_sort(by_root.begin(), by_root.end(),
                     [&](std::size_t a, std::size_t b) { return root[a] < root[b]; });
    for (std::size_t begin = 0, end = 0; begin < by_root.size(); begin = end) {
        while (end < by_root.size() && root[by_root[end]] == root[by_root[begin]]) ++end;
        const std::vector<std::size_t> members(by_root.begin() + static_cast<std::ptrdiff_t>(begin),
                                               by_root.begin() + static_cast<std::ptrdiff_t>(end));
        if (std::any_of(members.begin(), members.end(),
                        [&](std::size_t h) { return near_outer[h]; })) {
            plan.global_holes.insert(plan.global_holes.end(), members.begin(), members.end());
            continue;
        }
        HoleCluster cluster;
        cluster.holes = members;  // ascending hole indices
        for (std::size_t h : members) cluster.owners.push_back(plan.holes[h].polygon);
        std::sort(cluster.owners.begin(), cluster.owners.end());
        cluster.owners.erase(std::unique(cluster.owners.begin(), cluster.owners.end()),
                             cluster.owners.end());
        // No outer ring meets the (connected) union of the grown hole regions, so each outer ring
        // holds all of the cluster or none of it: one probe point decides.
        const HoleRef& first = plan.holes[members.front()];
        const Eigen::Vector2d probe = polygons[first.polygon].holes[first.hole].vertices.front();
        for (std::size_t p = 0; p < polygons.size() && !cluster.covered; ++p) {
            if (std::binary_search(cluster.owners.begin(), cluster.owners.end(), p)) continue;
            cluster.covered = outer_boxes[p].contains(probe) &&
                              geometry::PointInRing(polygons[p].outer.vertices, probe);
        }
        plan.local.push_back(std::move(cluster));
    }
    return plan;
}

}  // namespace ariadne::mapping
