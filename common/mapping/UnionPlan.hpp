#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "geometry/Polygon2.hpp"

namespace ariadne::mapping {

/// A group of holes whose regions, grown by the margin, overlap, away from every outer ring.
struct HoleCluster {
    std::vector<std::size_t> holes;   ///< indices into UnionPlan::holes
    std::vector<std::size_t> owners;  ///< polygons owning at least one of the holes
    bool covered = false;  ///< another polygon's free space (no hole here) covers the cluster
};

/// A hole of an input polygon.
struct HoleRef {
    std::size_t polygon = 0;
    std::size_t hole = 0;
};

/// How LabeledUnion splits its work (section "Union across scans", "Local holes"): Vatti's sweep
/// costs scanbeams x active edges, and most edges of a cluttered map lie on small holes. A hole
/// whose region, grown by `margin`, meets no outer ring of any polygon can only interact with the
/// holes of other polygons near it: such holes are grouped into clusters and resolved locally
/// (a point of a cluster lies outside the union if and only if it lies in a hole of every polygon
/// whose outer ring surrounds the cluster). Everything else goes through one global union.
struct UnionPlan {
    std::vector<HoleRef> holes;             ///< every hole of every input polygon
    std::vector<HoleCluster> local;         ///< clusters resolved locally
    std::vector<std::size_t> global_holes;  ///< indices into holes: these join the global union
};

/// True when the segment a-b meets the closed box (Liang-Barsky clipping), map frame, m.
bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::AlignedBox2d& box);

/// True when the segment a-b (map frame, m) comes within `margin_m` of the region of `ring`
/// (its boundary or inside). `box` is any box holding the ring (a quick reject of the inside test).
bool SegmentNearRegion(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const geometry::Ring2& ring, const Eigen::AlignedBox2d& box,
                       double margin_m);

/// True when the regions of two simple rings, each grown by `margin_m`, overlap: their boundaries
/// come within 2 margin_m of each other, or one ring lies inside the other. `p_box` and `q_box` are
/// any boxes holding the rings.
bool RegionsNear(const geometry::Ring2& p, const Eigen::AlignedBox2d& p_box,
                 const geometry::Ring2& q, const Eigen::AlignedBox2d& q_box, double margin_m);

/// Plans the union of `polygons` (outer rings CCW, holes CW).
UnionPlan PlanUnion(const std::vector<geometry::LabeledPolygon>& polygons, double margin_m);

}  // namespace ariadne::mapping
