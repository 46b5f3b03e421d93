#pragma once

#include <cstddef>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/MappingConfig.hpp"

namespace ariadne::mapping {

/// The 2D map at one slice height as plain data (what the planner, GeoJSON and DDS carry):
/// disjoint labelled polygons in the map frame, outer rings CCW, holes CW.
struct SliceMap {
    SliceSpec spec;
    std::vector<geometry::LabeledPolygon> polygons;
};

/// Every edge of every polygon (outer rings and holes) with its label, map frame.
std::vector<geometry::LabeledSegment> Edges(const SliceMap& map);
/// Free area of the map, m^2.
double Area(const SliceMap& map);
/// Total length of the map's edges with `label`, m.
double LabeledLength(const SliceMap& map, geometry::EdgeLabel label);
/// Number of edges of the map.
std::size_t EdgeCount(const SliceMap& map);

/// What one Merge did.
struct MergeStats {
    bool merged = false;  ///< false when the scan polygon was empty or not finite (no change)
    double area_before_m2 = 0.0;
    double area_after_m2 = 0.0;
    double seen_length_m = 0.0;  ///< of the whole map after the merge
    double unseen_length_m = 0.0;
    std::size_t polygons = 0;
    std::size_t edges = 0;
    std::size_t polygons_reunited = 0;  ///< old polygons whose box met the scan's and took part
    std::size_t slivers_removed = 0;
    double uncovered_length_m = 0.0;  ///< result edges on no input edge, labelled unseen
};

/// The incrementally built map of one slice height (the paper's merge of successive scans):
/// Merge(scan polygon) replaces the map by its label-preserving union with the scan's polygon.
class LabeledMap {
  public:
    /// An empty map of the slice `spec`.
    explicit LabeledMap(SliceSpec spec = {}, UnionConfig config = {});
    /// Adopts `map` as it is (e.g. read from GeoJSON); later merges build on it.
    explicit LabeledMap(SliceMap map, UnionConfig config = {});

    /// Unites the scan's polygon (map frame) with the map. Only polygons of the map whose
    /// bounding box meets the scan polygon's take part; the others stay exactly as they are.
    MergeStats Merge(const geometry::LabeledPolygon& scan_polygon);

    const SliceSpec& spec() const { return map_.spec; }
    const SliceMap& data() const { return map_; }
    const std::vector<geometry::LabeledPolygon>& polygons() const { return map_.polygons; }
    std::vector<geometry::LabeledSegment> edges() const { return Edges(map_); }
    double area_m2() const { return Area(map_); }
    double seen_length_m() const { return LabeledLength(map_, geometry::EdgeLabel::kSeen); }
    double unseen_length_m() const { return LabeledLength(map_, geometry::EdgeLabel::kUnseen); }
    std::size_t merged_scans() const { return merged_scans_; }
    bool empty() const { return map_.polygons.empty(); }

  private:
    SliceMap map_;
    UnionConfig config_;
    std::size_t merged_scans_ = 0;
};

}  // namespace ariadne::mapping
