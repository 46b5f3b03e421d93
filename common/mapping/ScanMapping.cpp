#include "mapping/ScanMapping.hpp"

namespace ariadne::mapping {

SliceScanResult ProcessSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                             const SliceSpec& spec, const MappingConfig& config) {
    SliceScanResult result;
    result.slice = ExtractSlice(cloud_map, viewpoint, spec, config.slice);
    result.lines = DetectLines(result.slice, config.lines);
    result.polygon = BuildScanPolygon(result.lines.lines, viewpoint, config.polygon);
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
