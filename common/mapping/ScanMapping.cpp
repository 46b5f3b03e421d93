#include "mapping/ScanMapping.hpp"

namespace ariadne::mapping {

SliceScanResult ProcessSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                             const SliceSpec& spec, const MappingConfig& config) {
    SliceScanResult result;
    result.slice = ExtractSlice(cloud_map, viewpoint, spec, config.slice);
    result.lines = DetectLines(result.slice, config.lines);
    result.polygon = BuildScanPolygon(result.lines.lines, viewpoint, config.polygon);
    if (!result.polygon.valid) return result;
    StrayReturnsResult stray =
        FindStrayReturns(result.slice, result.polygon.polygon.outer, config.polygon);
    if (stray.footprints.empty()) return result;
    std::vector<DetectedLine> bounds = result.lines.lines;
    bounds.insert(bounds.end(), stray.footprints.begin(), stray.footprints.end());
    result.polygon = BuildScanPolygon(bounds, viewpoint, config.polygon);
    result.stray_returns = stray.inside;
    result.stray_footprints = stray.footprints.size();
    return result;
}

ScanMapResult ProcessScan(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                          const MappingConfig& config) {
    ScanMapResult result;
    result.viewpoint = viewpoint;
    result.slices.reserve(config.slice.slices.size());
    for (const SliceSpec& spec : config.slice.slices) {
        result.slices.push_back(ProcessSlice(cloud_map, viewpoint, spec, config));
    }
    return result;
}

}  // namespace ariadne::mapping
