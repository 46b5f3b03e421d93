#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "scan_processing/Export.hpp"
#include "scan_processing/ScanProcessingResult.hpp"

namespace ariadne::scan_processing {

/// A figure in the spirit of the paper's figure 2: left a top view (x forward up, y left to
/// the left, the scanner marked), right a perspective view from behind and above the scanner;
/// slice lines coloured by their surface's class (floor grey, ceiling sand, walls blue, other
/// surfaces one colour each, lines on no surface dark), object boxes red. Level frame. BGR image.
cv::Mat RenderFigure(const ScanProcessingResult& result, const ExportConfig& config = {});

/// Renders and writes the figure as PNG; returns an error message naming the path, or "".
std::string WriteFigure(const ScanProcessingResult& result, const std::filesystem::path& png_path,
                        const ExportConfig& config = {});

}  // namespace ariadne::scan_processing
