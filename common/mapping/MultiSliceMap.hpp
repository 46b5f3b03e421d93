#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "mapping/LabeledMap.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/ScanMapping.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// The whole 2D map as plain data: one SliceMap per slice height and the viewpoints of the scans
/// merged so far, map frame. This is what GeoJSON stores and the mapper publishes.
struct MapSnapshot {
    std::vector<SliceMap> slices;
    std::vector<SliceViewpoint> viewpoints;
};

/// One LabeledMap per configured slice height, merged scan by scan.
class MultiSliceMap {
  public:
    /// Empty maps for the slices of `config.slice.slices`, merged with `config.merge`.
    explicit MultiSliceMap(const MappingConfig& config);
    /// Adopts a snapshot (e.g. read from GeoJSON); merges continue from it.
    MultiSliceMap(MapSnapshot snapshot, const UnionConfig& merge);

    /// Merges the polygon of each slice of a processed scan into the map of the same slice
    /// (matched by height); invalid slice polygons leave their map alone. One entry per slice
    /// of this map, in order.
    std::vector<MergeStats> MergeScan(const ScanMapResult& scan);

    const std::vector<LabeledMap>& slices() const { return slices_; }
    /// The map whose slice height is within tolerance_m of height_m, if any.
    const LabeledMap* Find(double height_m, double tolerance_m = 1e-6) const;
    const std::vector<SliceViewpoint>& viewpoints() const { return viewpoints_; }
    /// A copy of everything as plain data.
    MapSnapshot Snapshot() const;

  private:
    std::vector<LabeledMap> slices_;
    std::vector<SliceViewpoint> viewpoints_;
};

}  // namespace ariadne::mapping
