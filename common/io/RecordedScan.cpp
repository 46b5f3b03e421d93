#include "io/RecordedScan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/Angles.hpp"
#include "geometry/Pose2.hpp"
#include "geometry/Transform3.hpp"

namespace ariadne::io {
namespace {

struct Grid {
    int width = 0;
    int height = 0;
    bool inferred = false;
    std::string error;
};

Grid ResolveGrid(const UosScan& uos, const RecordedScanConfig& config, const std::string& file) {
    const std::size_t n = uos.cloud_scan.size();
    Grid grid;
    if (config.points_per_slice > 0) {
        grid = {config.points_per_slice, config.slices, false, {}};
    } else if (uos.grid_width > 0 && uos.grid_height > 0) {
        grid = {uos.grid_width, uos.grid_height, false, {}};
    } else {
        const int width = InferPointsPerSlice(uos.cloud_scan.points);
        if (width == 0) {
            grid.error = file + ": cannot infer the scan grid from " + std::to_string(n) +
                         " points (no \"W x H\" header, azimuth resets not evenly spaced): give "
                         "the grid explicitly (RecordedScanConfig points_per_slice, slices)";
            return grid;
        }
        grid = {width, static_cast<int>(n / static_cast<std::size_t>(width)), true, {}};
    }
    const std::size_t cells =
        static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    if (cells != n) {
        grid.error = file + ": " + std::to_string(n) + " points do not fill a " +
                     std::to_string(grid.width) + " x " + std::to_string(grid.height) + " grid (" +
                     std::to_string(cells) + " cells)";
    }
    return grid;
}

// Pitch of each slice's fan plane, which contains the pitch axis (y): the direction of the sum
// of the valid points' (x, z), a length-weighted mean (exact for points on the plane). Slices
// without valid points get the linear interpolation between the first and last pitch found.
std::vector<double> EstimateSlicePitches(const std::vector<Eigen::Vector3d>& points_rec,
                                         const std::vector<std::uint8_t>& valid, int width,
                                         int height) {
    std::vector<double> pitch(static_cast<std::size_t>(height),
                              std::numeric_limits<double>::quiet_NaN());
    for (int s = 0; s < height; ++s) {
        double sx = 0.0, sz = 0.0;
        for (int p = 0; p < width; ++p) {
            const std::size_t i = static_cast<std::size_t>(s) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(p);
            if (!valid[i]) continue;
            sx += points_rec[i].x();
            sz += points_rec[i].z();
        }
        if (std::hypot(sx, sz) > 1e-6) pitch[static_cast<std::size_t>(s)] = std::atan2(sz, sx);
    }
    const auto first =
        std::find_if(pitch.begin(), pitch.end(), [](double v) { return !std::isnan(v); });
    const auto last =
        std::find_if(pitch.rbegin(), pitch.rend(), [](double v) { return !std::isnan(v); });
    const double lo = first == pitch.end() ? 0.0 : *first;
    const double hi = first == pitch.end() ? 0.0 : *last;
    for (int s = 0; s < height; ++s) {
        double& v = pitch[static_cast<std::size_t>(s)];
        if (std::isnan(v)) v = lo + (hi - lo) * s / std::max(1, height - 1);
    }
    return pitch;
}

geometry::ScannerGeometry RecordedGeometry(const Grid& grid, const std::vector<double>& pitch,
                                           const RecordedScanConfig& config) {
    geometry::ScannerGeometry g;
    g.points_per_slice = grid.width;
    g.slices = grid.height;
    g.fan_deg = 180.0;  // informational: the cell points, not the geometry, define the rays
    const auto [lo, hi] = std::minmax_element(pitch.begin(), pitch.end());
    g.pitch_min_deg = std::clamp(geometry::RadToDeg(*lo), -90.0, 90.0);
    g.pitch_max_deg = std::clamp(geometry::RadToDeg(*hi), -90.0, 90.0);
    if (!(g.pitch_min_deg < g.pitch_max_deg)) {
        g.pitch_min_deg = -90.0;
        g.pitch_max_deg = 90.0;
    }
    g.mount_x_m = 0.0;
    g.mount_y_m = 0.0;
    g.mount_z_m = config.origin_height_m;
    g.optical_offset_z_m = 0.0;
    g.min_range_m = config.min_range_m;
    g.max_range_m = config.max_range_m;
    return g;
}

// Shifts both the world and the robot frame down to the floor, then splits the 6-DoF pose into
// the planar odometry and the residual (z, roll, pitch) that it cannot carry.
void ApplyPose(const Eigen::Isometry3d& T_worldrec_rec, const std::vector<Eigen::Vector3d>& p_rec,
               const RecordedScanConfig& config, RecordedScan& out) {
    geometry::Scan3D& scan = out.scan;
    const Eigen::Isometry3d Tz(Eigen::Translation3d(0.0, 0.0, config.origin_height_m));
    out.T_world_robot = Tz * T_worldrec_rec * Tz.inverse();
    scan.T_odom_robot = geometry::FromIsometry3(out.T_world_robot);
    const Eigen::Isometry3d T_planar_robot =
        geometry::ToIsometry3(scan.T_odom_robot).inverse() * out.T_world_robot;
    const Eigen::Vector3d rpy = geometry::ToRpy(T_planar_robot.linear());
    out.roll_rad = rpy.x();
    out.pitch_rad = rpy.y();
    out.z_m = T_planar_robot.translation().z();
    const Eigen::Isometry3d T_cell_rec =
        (config.absorb_tilt ? T_planar_robot : Eigen::Isometry3d::Identity()) * Tz;
    scan.cell_points_robot.resize(p_rec.size());
    for (std::size_t i = 0; i < p_rec.size(); ++i) {
        scan.cell_points_robot[i] = (T_cell_rec * p_rec[i]).cast<float>();
    }
}

}  // namespace

std::vector<std::string> Validate(const RecordedScanConfig& c) {
    std::vector<std::string> errors;
    if ((c.points_per_slice > 0) != (c.slices > 0) || c.points_per_slice < 0 || c.slices < 0) {
        errors.emplace_back("grid: give points_per_slice and slices both (>= 2) or neither");
    } else if (c.points_per_slice > 0 && (c.points_per_slice < 2 || c.slices < 2)) {
        errors.emplace_back("grid: points_per_slice and slices must be at least 2");
    }
    if (!(c.min_range_m >= 0.0)) errors.emplace_back("min_range_m must be >= 0");
    if (!(c.max_range_m > c.min_range_m) || !std::isfinite(c.max_range_m)) {
        errors.emplace_back("max_range_m must be finite and exceed min_range_m");
    }
    if (!std::isfinite(c.origin_height_m)) errors.emplace_back("origin_height_m must be finite");
    return errors;
}

int InferPointsPerSlice(const std::vector<Eigen::Vector3d>& points_rec) {
    std::vector<std::size_t> resets;
    double previous = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < points_rec.size(); ++i) {
        const Eigen::Vector3d& p = points_rec[i];
        if (std::hypot(p.x(), p.y()) < 1e-9) continue;  // on the vertical: no azimuth
        const double azimuth = std::atan2(p.y(), p.x());
        if (azimuth < previous - 0.5 * std::numbers::pi) resets.push_back(i);
        previous = azimuth;
    }
    if (resets.empty()) return 0;
    const std::size_t width = resets.front();
    for (std::size_t k = 0; k < resets.size(); ++k) {
        if (resets[k] != (k + 1) * width) return 0;
    }
    if (width < 2 || points_rec.size() % width != 0 ||
        points_rec.size() / width != resets.size() + 1) {
        return 0;
    }
    return static_cast<int>(width);
}

RecordedScan ToRecordedScan(const UosScan& uos, const std::string& file,
                            const RecordedScanConfig& config) {
    RecordedScan out;
    if (const auto errors = Validate(config); !errors.empty()) {
        out.error = file + ": " + errors.front();
        return out;
    }
    if (!uos.T_world_scan) {
        out.error = file + ": no pose (the .pose beside the .3d)";
        return out;
    }
    const Grid grid = ResolveGrid(uos, config, file);
    if (!grid.error.empty()) {
        out.error = grid.error;
        return out;
    }
    const std::vector<Eigen::Vector3d>& p_rec = uos.cloud_scan.points;
    std::vector<std::uint8_t> valid(p_rec.size());
    std::vector<float> range(p_rec.size());
    for (std::size_t i = 0; i < p_rec.size(); ++i) {
        const double r = p_rec[i].norm();
        range[i] = static_cast<float>(r);
        valid[i] = static_cast<std::uint8_t>(r >= config.min_range_m && r < config.max_range_m);
        if (!valid[i]) ++out.invalid_cells;
    }
    const std::vector<double> pitch = EstimateSlicePitches(p_rec, valid, grid.width, grid.height);
    geometry::Scan3D& scan = out.scan;
    scan.geometry = RecordedGeometry(grid, pitch, config);
    scan.slice_pitch_rad = pitch;
    scan.range_m = std::move(range);
    scan.valid = std::move(valid);
    scan.reflectance = uos.cloud_scan.HasReflectance() ? uos.cloud_scan.reflectance
                                                       : std::vector<float>(p_rec.size(), 0.0F);
    ApplyPose(*uos.T_world_scan, p_rec, config, out);
    out.grid_inferred = grid.inferred;
    return out;
}

}  // namespace ariadne::io
