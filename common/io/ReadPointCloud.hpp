#pragma once

#include <filesystem>

#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// Reads a point cloud choosing the reader by extension (case-insensitive): .ply, .pcd, .vtk,
/// .csv, .xyz/.txt, and .3d (3DTK uos, converted to our frame; its .pose is not applied, the
/// cloud stays in the scan's frame). Unknown extensions are an error naming the known ones.
CloudReadResult ReadPointCloud(const std::filesystem::path& path, const ReaderConfig& config = {});

}  // namespace ariadne::io
