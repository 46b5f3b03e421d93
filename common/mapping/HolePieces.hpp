#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/Polygon2.hpp"

namespace ariadne::mapping {

/// A hole of an input polygon.
struct HoleRef {
    std::size_t polygon = 0;
    std::size_t hole = 0;
};

/// True when the segment a-b meets the closed box (Liang-Barsky clipping), map frame, m.
bool SegmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::AlignedBox2d& box);

/// What becomes of one input hole in the union (docs/algorithms.md, "Hole pieces").
enum class PieceFate : std::uint8_t {
    kWhole,    ///< nothing else reaches the hole: it is a hole of the union as it is
    kEmpty,    ///< an earlier outer ring or a later polygon's free space covers it
    kClipped,  ///< its piece is the hole minus the regions listed in HolePiece
};

/// The piece of the union's non-free space that hole `hole` of polygon k contributes:
///   hole minus (outer regions of polygons m < k) minus (free space of polygons m > k),
/// restricted to `box` (the hole's box grown by the plan's margin, map frame, m).
struct HolePiece {
    HoleRef hole;
    PieceFate fate = PieceFate::kWhole;
    std::vector<std::size_t> outers;  ///< polygons whose outer ring reaches the box
    std::vector<HoleRef> holes;       ///< holes of polygons m > k that meet the box
    std::size_t box_stand_ins = 0;    ///< later polygons whose outer ring holds the box whole
    Eigen::AlignedBox2d box;
};

/// The pieces of every hole, and which holes' edges the labels are looked up in.
struct HolePiecePlan {
    std::vector<HolePiece> pieces;  ///< one per input hole, in the order of UnionPlan::holes
    std::vector<bool> indexed;      ///< per piece: the hole's edges go into the label index
};

/// Plans the hole pieces of the union of `polygons` (outer rings CCW, holes CW, each polygon's
/// holes disjoint and inside its outer ring). A ring whose edges come within `margin_m` of a hole's
/// box takes part in that hole's piece, so that the labels are looked up as in the global sweep.
HolePiecePlan PlanHolePieces(const std::vector<geometry::LabeledPolygon>& polygons,
                             double margin_m);

}  // namespace ariadne::mapping
