#pragma once

#include <vector>

#include "geometry/PointCloud.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/ScanPolygon.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// One slice of one scan, every stage kept (for pictures, logs and tests).
struct SliceScanResult {
    Slice2D slice;
    LineDetectionResult lines;
    ScanPolygonResult polygon;
};

/// All slices of one scan, in the order of config.slice.slices.
struct ScanMapResult {
    SliceViewpoint viewpoint;
    std::vector<SliceScanResult> slices;
};

/// Slice -> Hough lines -> labelled polygon for every configured slice of one registered scan
/// (cloud in the map frame, floor at z = 0) seen from `viewpoint` (map frame).
ScanMapResult ProcessScan(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                          const MappingConfig& config);

/// The same for one slice.
SliceScanResult ProcessSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                             const SliceSpec& spec, const MappingConfig& config);

}  // namespace ariadne::mapping
