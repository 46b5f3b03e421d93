#include "io/ScanImages.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace ariadne::io {
namespace {

GreyImage BlankImage(const geometry::ScannerGeometry& g) {
    GreyImage image;
    image.width = g.points_per_slice;
    image.height = g.slices;
    image.pixels.assign(
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), 0);
    return image;
}

// Grey 1..255 for t in [0, 1] (clamped): 0 stays reserved for invalid cells.
std::uint8_t Grey(double t) {
    const double clamped = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    return static_cast<std::uint8_t>(1 + std::lround(254.0 * clamped));
}

template <class Value>
GreyImage Paint(const geometry::Scan3D& scan, Value&& value) {
    GreyImage image = BlankImage(scan.geometry);
    for (int s = 0; s < scan.geometry.slices; ++s) {
        for (int p = 0; p < scan.geometry.points_per_slice; ++p) {
            const std::size_t i = scan.Index(s, p);
            if (!scan.valid[i]) continue;
            const auto [row, column] = CellPixel(scan.geometry, s, p);
            image.pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                         static_cast<std::size_t>(column)] = Grey(value(i));
        }
    }
    return image;
}

double Percentile99(const geometry::Scan3D& scan) {
    std::vector<float> ranges;
    for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
        if (scan.valid[i]) ranges.push_back(scan.range_m[i]);
    }
    if (ranges.empty()) return 0.0;
    const std::size_t k = (ranges.size() - 1) * 99 / 100;
    std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(k), ranges.end());
    return ranges[k];
}

}  // namespace

std::vector<std::string> Validate(const RangeImageConfig& c) {
    std::vector<std::string> errors;
    if (!std::isfinite(c.near_m) || c.near_m < 0.0) errors.emplace_back("near_m must be >= 0");
    if (!std::isfinite(c.far_m) || (c.far_m != 0.0 && c.far_m <= c.near_m)) {
        errors.emplace_back("far_m must be 0 (automatic) or exceed near_m");
    }
    return errors;
}

std::pair<int, int> CellPixel(const geometry::ScannerGeometry& g, int slice, int point) {
    return {g.slices - 1 - slice, g.points_per_slice - 1 - point};
}

GreyImage MakeRangeImage(const geometry::Scan3D& scan, const RangeImageConfig& config) {
    const double near = config.near_m;
    double far = config.far_m > 0.0 ? config.far_m : Percentile99(scan);
    if (!(far > near)) far = near + 1.0;  // degenerate scan (all ranges equal or none)
    return Paint(scan, [&](std::size_t i) { return (scan.range_m[i] - near) / (far - near); });
}

GreyImage MakeReflectanceImage(const geometry::Scan3D& scan) {
    return Paint(scan, [&](std::size_t i) { return static_cast<double>(scan.reflectance[i]); });
}

WriteResult WritePng(const std::filesystem::path& path, const GreyImage& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() !=
            static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
        return {path.string() + ": not a consistent image"};
    }
    const cv::Mat mat(image.height, image.width, CV_8UC1,
                      const_cast<std::uint8_t*>(image.pixels.data()));
    std::vector<std::uint8_t> png;
    try {
        // Encode in memory: PNG whatever the file's extension, and our own error for the file.
        if (!cv::imencode(".png", mat, png)) return {path.string() + ": PNG encoding failed"};
    } catch (const cv::Exception& e) {
        return {path.string() + ": PNG encoding failed: " + e.what()};
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return {path.string() + ": cannot open for writing"};
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out) return {path.string() + ": write failed"};
    return {};
}

}  // namespace ariadne::io
