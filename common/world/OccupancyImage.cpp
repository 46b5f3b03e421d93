#include <opencv2/imgcodecs.hpp>
#include <system_error>

#include "world/Importers.hpp"

namespace ariadne::world {

OccupancyImportResult ImportOccupancyImage(const std::filesystem::path& file,
                                           const OccupancyThresholds& thresholds) {
    OccupancyImportResult result;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        result.error = "map image '" + file.string() + "' does not exist";
        return result;
    }
    cv::Mat image;
    try {
        image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception& e) {
        result.error = "cannot read map image '" + file.string() + "': " + e.what();
        return result;
    }
    if (image.empty() || image.depth() != CV_8U) {
        result.error =
            "cannot read map image '" + file.string() + "' (expected an 8-bit PGM or PNG)";
        return result;
    }
    result.width = image.cols;
    result.height_px = image.rows;
    result.occupied.assign(
        static_cast<std::size_t>(image.cols) * static_cast<std::size_t>(image.rows), 0);
    for (int row = 0; row < image.rows; ++row) {
        const auto* pixels = image.ptr<std::uint8_t>(row);
        for (int col = 0; col < image.cols; ++col) {
            const double luminance = pixels[col] / 255.0;
            const double p = thresholds.negate ? luminance : 1.0 - luminance;
            const bool occupied = p > thresholds.occupied_thresh ||
                                  (p >= thresholds.free_thresh && thresholds.unknown_occupied);
            if (occupied) {
                result.occupied[static_cast<std::size_t>(row * image.cols + col)] = 1;
                ++result.occupied_count;
            }
        }
    }
    if (result.occupied_count == 0) {
        result.error = "map image '" + file.string() + "' holds no occupied pixel";
    }
    return result;
}

}  // namespace ariadne::world
