#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "mapping/LabeledMap.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// How a map is drawn (in the spirit of the paper's figure 3).
struct PictureOptions {
    double pixels_per_m = 50.0;  ///< scale, pixels (SVG user units) per metre
    double margin_m = 0.5;       ///< border around the content, m
    int max_size_px = 4096;      ///< PNG: the scale shrinks so neither side exceeds this
};

/// Extra content drawn over the map: the points and lines of a slice (map frame, m).
struct PictureOverlay {
    std::vector<Eigen::Vector2d> points_m;
    std::vector<DetectedLine> lines;
};

/// The map as SVG text: free space filled light grey (holes cut out), seen edges solid black,
/// unseen edges dashed red, slice points blue dots, detected lines green, lines of length 0
/// green circles, viewpoints as circles with a heading tick. North (+y) is up.
std::string RenderSvg(const SliceMap& map, const std::vector<SliceViewpoint>& viewpoints,
                      const PictureOptions& options = {}, const PictureOverlay& overlay = {});

/// The same picture as an 8-bit BGR image.
cv::Mat RenderImage(const SliceMap& map, const std::vector<SliceViewpoint>& viewpoints,
                    const PictureOptions& options = {}, const PictureOverlay& overlay = {});

/// Writes text (e.g. RenderSvg) to a file; returns an error message, empty on success.
std::string WriteTextFile(const std::filesystem::path& path, const std::string& text);

/// Writes an image as PNG; returns an error message, empty on success.
std::string WritePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace ariadne::mapping
