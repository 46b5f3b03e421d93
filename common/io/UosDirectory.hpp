#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ariadne::io {

/// One scan of a 3DTK uos folder: scanNNN.3d with its scanNNN.pose.
struct UosDirectoryEntry {
    int index = 0;                    ///< NNN
    std::filesystem::path scan_path;  ///< .../scanNNN.3d
    std::filesystem::path pose_path;  ///< .../scanNNN.pose
};

/// The scans of a folder in the order 3DTK reads them (by NNN), or why there are none.
struct UosDirectoryListing {
    std::vector<UosDirectoryEntry> scans;
    std::string error;  ///< "dir: ..." when the folder is missing, has no scans or lacks a .pose

    bool ok() const { return error.empty(); }
};

/// Lists every `scan<digits>.3d` of `dir` (not recursive) sorted by its number. Each needs its
/// `.pose` (a scan without one is an error naming it: 3DTK would stop reading there); two files
/// with the same number (scan7.3d and scan007.3d) are an error too. Never throws.
UosDirectoryListing ListUosDirectory(const std::filesystem::path& dir);

}  // namespace ariadne::io
