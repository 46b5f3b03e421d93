#pragma once

#include <cstddef>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {

/// The union of labelled polygons, map frame.
struct UnionResult {
    std::vector<geometry::LabeledPolygon> polygons;  ///< outer CCW, holes CW; disjoint
    double area_m2 = 0.0;
    double seen_length_m = 0.0;
    double unseen_length_m = 0.0;
    double uncovered_length_m = 0.0;    ///< result edges on no input edge (labelled unseen)
    std::size_t slivers_removed = 0;    ///< rings dropped as slivers or tiny islands
    bool strictly_simple_pass = false;  ///< a ring touched itself; Clipper ran again StrictlySimple
    std::size_t holes_unplaced = 0;     ///< hole pieces no result polygon held (never expected)
    std::size_t pieces_clipped = 0;     ///< hole pieces computed (HolePieces.hpp), both ways:
    std::size_t pieces_direct = 0;      ///< of those, computed apart from Clipper's piece call
    std::size_t direct_parts_by_clipper = 0;  ///< overlaps in them the direct way left to Clipper
    bool sweep_turned = false;                ///< the outer rings were swept turned by 90°
};

/// Label-preserving union (section "Union across scans" of docs/algorithms.md): Clipper's Vatti
/// union in integer units (config.scale_per_m) with the non-zero fill rule, Clipper's
/// CleanPolygons, removal of rings thinner than config.sliver_width_m (mean width 2A/P) and of
/// islands smaller than config.min_island_area_m2; then every result edge is labelled from the
/// input edges it lies on (seen if any covering input edge is seen). Clipper sweeps only the
/// outer rings together; every input hole gives its own piece of the union's holes, computed
/// against the rings that reach it (HolePieces.hpp). The outer rings' sweep runs turned by 90°
/// when they are wider than tall (config.sweep_along_longer_side). Either way the result is one
/// sweep's over every ring up to Clipper's rounding of crossings and CleanPolygon's choice of
/// vertices, which depends on where a ring starts. Input rings may have either orientation; rings
/// with fewer than three vertices are ignored.
UnionResult LabeledUnion(const std::vector<geometry::LabeledPolygon>& inputs,
                         const UnionConfig& config);

/// Total lengths of the seen and the unseen edges of a polygon (outer ring and holes), m.
struct LabelLengths {
    double seen_m = 0.0;
    double unseen_m = 0.0;
};

/// Measures both labels in one pass, without building the edge list.
LabelLengths MeasureLabels(const geometry::LabeledPolygon& polygon);

/// Reverses a labelled ring, keeping every label on its edge.
geometry::LabeledRing Reversed(const geometry::LabeledRing& ring);

}  // namespace ariadne::mapping
