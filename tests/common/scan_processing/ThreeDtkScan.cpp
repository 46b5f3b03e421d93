#include "common/scan_processing/ThreeDtkScan.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing::test {
namespace {

constexpr int kLines = 226;
constexpr int kPointsPerLine = 360;
constexpr double kMinRangeCm = 48.0;
constexpr double kMaxRangeCm = 3270.0;

}  // namespace

ThreeDtkScan LoadThreeDtkScan(const std::filesystem::path& file, double sensor_height_m) {
    ThreeDtkScan out;
    geometry::ScannerGeometry g;
    g.points_per_slice = kPointsPerLine;
    g.slices = kLines;
    g.fan_deg = 179.5;  // 0.5 deg steps from -90 deg
    g.pitch_min_deg = -48.7;
    g.pitch_max_deg = 67.6;
    g.mount_x_m = g.mount_y_m = 0.0;
    g.mount_z_m = sensor_height_m;
    g.optical_offset_z_m = 0.0;
    g.min_range_m = kMinRangeCm / 100.0;
    g.max_range_m = kMaxRangeCm / 100.0;
    out.scan = geometry::MakeEmptyScan(g);
    out.scan.cell_points_robot.assign(out.scan.CellCount(), Eigen::Vector3f::Zero());
    std::ifstream in(file);
    if (!in) {
        out.error = file.string() + ": cannot open";
        return out;
    }
    std::string text;
    for (std::size_t i = 0; i < out.scan.CellCount(); ++i) {
        double x = 0, y = 0, z = 0;
        if (!std::getline(in, text) || !(std::istringstream(text) >> x >> y >> z)) {
            out.error = file.string() + ":" + std::to_string(i + 1) + ": expected \"x y z\" in cm";
            return out;
        }
        const double range_cm = std::sqrt(x * x + y * y + z * z);
        out.scan.cell_points_robot[i] =
            Eigen::Vector3f(static_cast<float>(z / 100.0), static_cast<float>(-x / 100.0),
                            static_cast<float>(y / 100.0 + sensor_height_m));
        out.scan.range_m[i] = static_cast<float>(range_cm / 100.0);
        out.scan.valid[i] = range_cm > kMinRangeCm && range_cm < kMaxRangeCm ? 1 : 0;
        // The pitch of a line is the elevation of its forward ray (point 180, azimuth 0).
        if (i % kPointsPerLine == kPointsPerLine / 2) {
            out.scan.slice_pitch_rad[i / kPointsPerLine] = std::atan2(y, z);
        }
    }
    out.ok = true;
    return out;
}

}  // namespace ariadne::scan_processing::test
