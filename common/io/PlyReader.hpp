#pragma once

#include <filesystem>

#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// Reads the vertices of a PLY file (ascii, binary_little_endian or binary_big_endian): x y z of
/// any scalar type, and reflectance from an optional `intensity`, `reflectance`,
/// `scalar_intensity` or `scalar_reflectance` property. Other elements (faces, ...) are skipped.
/// Points stay in the file's frame and units (assumed metres).
CloudReadResult ReadPly(const std::filesystem::path& path, const ReaderConfig& config = {});

}  // namespace ariadne::io
