#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "io/WriteResult.hpp"

namespace ariadne::io {

/// What WritePly puts into the file besides the points.
struct PlyWriteOptions {
    /// Header comment lines ("comment <text>"), e.g. the frame and the pose; one line each, no
    /// line breaks inside.
    std::vector<std::string> comments;
    bool write_reflectance = true;  ///< add `float reflectance` (0..1) when the cloud has it
};

/// Writes a cloud as binary little-endian PLY with one `vertex` element: `float x y z` in the
/// cloud's own frame and units (metres for every cloud of Ariadne; the writer does not convert)
/// and, when the cloud has reflectance and options.write_reflectance is set, `float
/// reflectance`. Replaces an existing file. ReadPly reads it back within float precision.
WriteResult WritePly(const std::filesystem::path& path, const geometry::PointCloud& cloud,
                     const PlyWriteOptions& options = {});

}  // namespace ariadne::io
