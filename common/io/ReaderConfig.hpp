#pragma once

#include <limits>
#include <string>
#include <vector>

namespace ariadne::io {

/// Options shared by every point cloud reader. Filters are applied while reading and counted in
/// ReadStats, so nothing is dropped silently.
struct ReaderConfig {
    bool drop_origin_points = false;  ///< drop points exactly at (0,0,0) (no-return marker of some
                                      ///< LiDAR drivers, e.g. the koide3 Velodyne PCDs)
    double min_range_m = 0.0;  ///< drop points closer than this to the cloud's origin, m (0 = off)
    double max_range_m = std::numeric_limits<double>::infinity();  ///< drop farther points, m
    bool read_reflectance = true;  ///< fill PointCloud::reflectance when the file has intensity
    /// For headerless CSV/XYZ only: 0-based column holding reflectance/intensity (-1 = none).
    int headerless_reflectance_column = -1;
};

/// Checks a reader configuration; one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const ReaderConfig& config);

}  // namespace ariadne::io
