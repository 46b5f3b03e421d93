#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// What a reader saw and dropped.
struct ReadStats {
    std::size_t points_in_file = 0;  ///< points the file declares or holds
    std::size_t dropped_non_finite =
        0;                           ///< NaN/inf coordinates (e.g. invalid cells of organised PCDs)
    std::size_t dropped_origin = 0;  ///< exact (0,0,0) points, with drop_origin_points
    std::size_t dropped_range = 0;   ///< outside [min_range_m, max_range_m]
    /// Factor applied to the file's intensity to get reflectance in 0..1 (1 when it already was;
    /// 1/255 for uchar, 1/65535 for ushort, 1/max for other values above 1).
    double reflectance_scale = 1.0;
};

/// A cloud read from a file: points in metres in the file's own frame (3DTK uos scans are
/// converted to ours, see UosFrame.hpp). `error` is empty on success, otherwise
/// "path:line: what is wrong" (or "path: ..." when no line applies); then `cloud` is empty.
struct CloudReadResult {
    geometry::PointCloud cloud;
    ReadStats stats;
    std::string error;

    bool ok() const { return error.empty(); }
};

}  // namespace ariadne::io
