#pragma once

#include <filesystem>

#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// Reads the points of a legacy VTK file (ASCII, DATASET POLYDATA): `POINTS N <type>` followed by
/// 3N numbers in free layout. Reflectance comes from `POINT_DATA` `SCALARS intensity|reflectance`
/// when present; VERTICES, LINES, POLYGONS and other attributes are skipped. BINARY legacy files
/// and other dataset types are reported as unsupported. Points stay in the file's frame (metres).
CloudReadResult ReadVtk(const std::filesystem::path& path, const ReaderConfig& config = {});

}  // namespace ariadne::io
