#pragma once

#include <filesystem>

#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// Reads a CSV point file: the delimiter (',', ';', tab or blanks) is detected on the first
/// non-comment line, which is taken as a header when any of its fields is not a number. With a
/// header, columns named x, y, z (case-insensitive; quotes and a leading "//" stripped) give the
/// point and intensity/reflectance/scalar_intensity the reflectance; without one, columns 0..2
/// are x y z and config.headerless_reflectance_column the reflectance. Lines starting with '#'
/// are comments. Points stay in the file's frame (metres).
CloudReadResult ReadCsv(const std::filesystem::path& path, const ReaderConfig& config = {});

/// Reads an XYZ file: blank-separated `x y z [more columns]` per line, '#' comments, an optional
/// header line detected as in ReadCsv. Points stay in the file's frame (metres).
CloudReadResult ReadXyz(const std::filesystem::path& path, const ReaderConfig& config = {});

}  // namespace ariadne::io
