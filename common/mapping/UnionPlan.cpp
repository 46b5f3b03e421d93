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

/// True when the segment a-b meets the closed box (Liang-Barsky clipping).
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

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

/// Groups boxes that overlap (sweep over x), as union-find roots.
std::vector<std::size_t> Overlaps(const std::vector<Eigen::AlignedBox2d>& boxes) {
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
            if (boxes[i].intersects(boxes[j])) parent[Root(parent, i)] = Root(parent, j);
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
        near_outer[h] = std::any_of(candidates.begin(), candidates.end(), [&](std::size_t e) {
            const auto& edge = outer_index.edges()[e];
            return SegmentMeetsBox(edge.a, edge.b, hole_boxes[h]);
        });
    }
    const std::vector<std::size_t> root = Overlaps(hole_boxes);
    std::vector<std::vector<std::size_t>> groups(plan.holes.size());
    for (std::size_t h = 0; h < plan.holes.size(); ++h) groups[root[h]].push_back(h);
    for (auto& members : groups) {
        if (members.empty()) continue;
        if (std::any_of(members.begin(), members.end(),
                        [&](std::size_t h) { return near_outer[h]; })) {
            plan.global_holes.insert(plan.global_holes.end(), members.begin(), members.end());
            continue;
        }
        HoleCluster cluster;
        cluster.holes = members;
        for (std::size_t h : members) cluster.owners.push_back(plan.holes[h].polygon);
        std::sort(cluster.owners.begin(), cluster.owners.end());
        cluster.owners.erase(std::unique(cluster.owners.begin(), cluster.owners.end()),
                             cluster.owners.end());
        // No outer ring meets the (connected) union of the grown boxes, so each outer ring holds
        // all of the cluster or none of it: one probe point decides.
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
