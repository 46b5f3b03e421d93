#include "mapping/MultiSliceMap.hpp"

#include <cmath>

namespace ariadne::mapping {

MultiSliceMap::MultiSliceMap(const MappingConfig& config) {
    for (const SliceSpec& spec : config.slice.slices) slices_.emplace_back(spec, config.merge);
}

MultiSliceMap::MultiSliceMap(MapSnapshot snapshot, const UnionConfig& merge)
    : viewpoints_(std::move(snapshot.viewpoints)) {
    for (SliceMap& slice : snapshot.slices) slices_.emplace_back(std::move(slice), merge);
}

std::vector<MergeStats> MultiSliceMap::MergeScan(const ScanMapResult& scan) {
    std::vector<MergeStats> stats(slices_.size());
    bool any = false;
    for (std::size_t i = 0; i < slices_.size(); ++i) {
        const double height = slices_[i].spec().height_m;
        for (const SliceScanResult& s : scan.slices) {
            if (std::abs(s.slice.spec.height_m - height) > 1e-9 || !s.polygon.valid) continue;
            stats[i] = slices_[i].Merge(s.polygon.polygon);
            any = any || stats[i].merged;
        }
        if (!stats[i].merged) stats[i] = slices_[i].Merge(geometry::LabeledPolygon{});
    }
    if (any) viewpoints_.push_back(scan.viewpoint);
    return stats;
}

const LabeledMap* MultiSliceMap::Find(double height_m, double tolerance_m) const {
    for (const LabeledMap& map : slices_) {
        if (std::abs(map.spec().height_m - height_m) <= tolerance_m) return &map;
    }
    return nullptr;
}

MapSnapshot MultiSliceMap::Snapshot() const {
    MapSnapshot snapshot;
    snapshot.viewpoints = viewpoints_;
    for (const LabeledMap& map : slices_) snapshot.slices.push_back(map.data());
    return snapshot;
}

}  // namespace ariadne::mapping
