#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "geometry/Scan3D.hpp"
#include "io/WriteResult.hpp"

namespace ariadne::io {

/// An 8-bit grey image, row-major, row 0 at the top.
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  ///< width * height values

    std::uint8_t At(int row, int column) const {
        return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(column)];
    }
};

/// The grey scale of a range image.
struct RangeImageConfig {
    double near_m = 0.0;  ///< range shown darkest (grey 1), m
    double far_m = 0.0;   ///< range shown brightest (grey 255), m; 0 = the scan's 99th
                          ///< percentile of valid ranges (a few far returns would wash it out)
};

/// One message per violated constraint (empty when valid).
std::vector<std::string> Validate(const RangeImageConfig& config);

/// Pixel of a cell in the scan images, as the paper's figure 5 lays them out: one row per
/// slice, the last slice (highest pitch) on top, and one column per ray, the leftmost ray
/// (point points_per_slice - 1, azimuth +fan/2) on the left, so the image looks as the
/// scanner sees. Returns {row, column}.
std::pair<int, int> CellPixel(const geometry::ScannerGeometry& geometry, int slice, int point);

/// Range image: brightness grows with range, linearly from near_m (1) to far_m (255), ranges
/// beyond clamped; invalid cells are black (0).
GreyImage MakeRangeImage(const geometry::Scan3D& scan, const RangeImageConfig& config = {});

/// Reflectance image: reflectance 0..1 as grey 1..255; invalid cells are black (0).
GreyImage MakeReflectanceImage(const geometry::Scan3D& scan);

/// Writes an image as an 8-bit grey PNG (OpenCV). Replaces an existing file.
WriteResult WritePng(const std::filesystem::path& path, const GreyImage& image);

}  // namespace ariadne::io
