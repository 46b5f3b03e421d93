#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "io/ReadResult.hpp"
#include "io/ReaderConfig.hpp"

namespace ariadne::io {

/// The range filter of 3DTK's dat/config.ini (min = 48 cm) with the no-return cut the real-scans
/// README uses (max = 3270 cm; no-return values sit at about 3276 cm): min_range_m = 0.48,
/// max_range_m = 32.70. Opt in by passing it (or a copy with other fields changed) to the readers.
ReaderConfig Uos3dtkDatRangeFilter();

/// One 3DTK scan: the points of scanNNN.3d converted to our frame (metres, right-handed z-up,
/// see UosFrame.hpp), in the scan's own frame; and its pose from scanNNN.pose when that exists.
struct UosScan {
    geometry::PointCloud cloud_scan;
    ReadStats stats;
    std::optional<Eigen::Isometry3d> T_world_scan;  ///< from the .pose beside the .3d (ours, m)
    int grid_width = 0;  ///< from an old-style "W x H" first line (0 when the file has none)
    int grid_height = 0;
    std::string error;  ///< "path:line: ..." on failure, empty on success

    bool ok() const { return error.empty(); }
};

/// Reads a uos `.3d` file: lines `x y z` (cm, 3DTK frame) with an optional 4th column read as
/// reflectance (uosr) and further columns ignored; an optional first line "W x H" (older 3DTK
/// files) is recognised. Then reads `<same stem>.pose` if it exists (a malformed one is an error).
UosScan ReadUosScan(const std::filesystem::path& scan_3d_path, const ReaderConfig& config = {});

/// The pose of a `.pose` file: line 1 translation x y z (cm), line 2 angles (degrees), both in
/// the 3DTK frame, converted to our T_world_scan (m).
struct UosPoseReadResult {
    Eigen::Isometry3d T_world_scan = Eigen::Isometry3d::Identity();
    std::string error;
    bool ok() const { return error.empty(); }
};

/// Reads a `.pose` file.
UosPoseReadResult ReadUosPose(const std::filesystem::path& pose_path);

/// The lines of a slam6d `.frames` file: 16 column-major numbers (3DTK frame, cm) and a tag each,
/// converted to our T_world_scan (m). The last entry is the scan's final registration.
struct UosFramesReadResult {
    std::vector<Eigen::Isometry3d> T_world_scan;
    std::vector<int> tags;  ///< the trailing integer (colour/algorithm type) of each line
    std::string error;
    bool ok() const { return error.empty(); }
};

/// Reads a `.frames` file.
UosFramesReadResult ReadUosFrames(const std::filesystem::path& frames_path);

}  // namespace ariadne::io
