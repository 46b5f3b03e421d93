#pragma once

#include <vector>

#include "geometry/PointCloud.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/ScanPolygon.hpp"
#include "mapping/StrayReturns.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// One slice of one scan, every stage kept (for pictures, logs and tests).
struct SliceScanResult {
    Slice2D slice;
    LineDetectionResult lines;
    ScanPolygonResult polygon;  ///< bounded by the lines and by the stray returns' footprints
    std::size_t stray_returns = 0;     ///< returns the lines' polygon had claimed as free space
    std::size_t stray_footprints = 0;  ///< footprints of them that bound the polygon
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

/// The same for one slice: the polygon of the slice's lines; where it claims returns as free
/// space (FindStrayReturns), it is built again from the lines and those returns' footprints.
SliceScanResult ProcessSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                             const SliceSpec& spec, const MappingConfig& config);

}  // namespace ariadne::mapping
