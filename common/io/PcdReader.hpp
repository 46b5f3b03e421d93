#pragma once

#include <filesystem>

#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// Reads a PCD v0.7 file (DATA ascii, binary or binary_compressed): fields x y z of any type and
/// an optional `intensity` (or `reflectance`, `i`) field. NaN points (invalid cells of organised
/// clouds) are dropped and counted; (0,0,0) points are dropped only with drop_origin_points.
/// VIEWPOINT is not applied: points stay in the file's frame (metres).
CloudReadResult ReadPcd(const std::filesystem::path& path, const ReaderConfig& config = {});

}  // namespace ariadne::io
