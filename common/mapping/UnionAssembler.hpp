#pragma once

#include <polyclipping/clipper.hpp>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/EdgeIndex.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {

/// Builds LabeledUnion's result from Clipper's rings (integer units, config.scale_per_m): the
/// sliver rule, relabelling from the indexed input edges, and the placement of holes found apart
/// from the tree of outer rings. Writes into `result`; keeps references to all three arguments.
class UnionAssembler {
  public:
    UnionAssembler(const EdgeIndex& index, const UnionConfig& config, UnionResult& result)
        : index_(index), c_(config), result_(result) {}

    /// The outer `node` (cleaned) with its holes, and the islands inside those holes, as polygons.
    void AddTree(const ClipperLib::PolyNode& node);

    /// A hole found apart from the tree, cleaned and relabelled from the inputs unless it passed
    /// through unchanged (then `unchanged` is the input hole, kept with its labels).
    void AddHole(ClipperLib::Path path, const geometry::LabeledRing* unchanged);

    /// A hole piece's tree (cleaned): its top rings are holes of the union, their children
    /// islands of free space inside them, added as polygons.
    void AddPiece(const ClipperLib::PolyTree& piece);

    /// Puts every hole added apart into the smallest result polygon whose outer ring holds its
    /// first vertex (the parity of a ray's crossings with each outer ring, from a grid of their
    /// edges); counts the ones no polygon holds in result.holes_unplaced.
    void PlaceHoles();

  private:
    /// The ring relabelled, turned counter-clockwise (`ccw`) or clockwise; `signed_area` is the
    /// path's (> 0 when counter-clockwise), which the sliver rule has measured already.
    geometry::LabeledRing Relabel(const ClipperLib::Path& path, double signed_area, bool ccw);

    const EdgeIndex& index_;
    const UnionConfig& c_;
    UnionResult& result_;
    std::vector<geometry::LabeledRing> holes_;
};

}  // namespace ariadne::mapping
