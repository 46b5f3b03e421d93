#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/ScanProcessingResult.hpp"

namespace ariadne::scan_processing {

/// What the files written for observers hold.
struct ExportConfig {
    bool include_lines = true;       ///< every slice line in the JSON (a few thousand)
    int image_width_px = 1600;       ///< width of the PNG (two panels side by side)
    double top_view_range_m = 10.0;  ///< the top view shows at most this far from the scanner, m
};

/// The result as JSON (format "ariadne.segment/1", level frame, metres, radians).
nlohmann::json ToJson(const ScanProcessingResult& result, const ExportConfig& config = {});

/// Files written, or why not.
struct ExportResult {
    bool ok = false;
    std::vector<std::string> errors;           ///< naming the path and the reason
    std::vector<std::filesystem::path> files;  ///< written files
};

/// Writes out_dir/segment.json and out_dir/segment.png (creating out_dir). Never throws.
ExportResult WriteOutputs(const ScanProcessingResult& result, const std::filesystem::path& out_dir,
                          const ExportConfig& config = {});

/// A few human-readable lines on a result (floor, ceiling, walls, objects, notes).
std::vector<std::string> Summarize(const ScanProcessingResult& result);

/// What `ariadne segment` reports.
struct SegmentReport {
    ScanProcessingResult result;
    ExportResult files;
    std::vector<std::string> summary;  ///< Summarize(result) plus the files written
    bool ok = false;                   ///< processed and written
};

/// `ariadne segment` on a scan: processes it and writes JSON and PNG into out_dir.
SegmentReport RunSegment(const geometry::Scan3D& scan, const std::filesystem::path& out_dir,
                         const ScanProcessingConfig& config = {},
                         const ExportConfig& export_config = {});

/// `ariadne segment` on an unorganised robot-frame cloud of one scan (PLY), organised onto the
/// grid of `geometry` first.
SegmentReport RunSegment(const geometry::PointCloud& cloud_robot,
                         const geometry::ScannerGeometry& geometry,
                         const std::filesystem::path& out_dir,
                         const ScanProcessingConfig& config = {},
                         const ExportConfig& export_config = {});

}  // namespace ariadne::scan_processing
