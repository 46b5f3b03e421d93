#include "mission/SeenFreeSpace.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::mission {

std::vector<std::string> Validate(const SeenFreeConfig& config) {
    std::vector<std::string> errors;
    if (!(config.margin_m >= 0.0)) errors.push_back("seen_free.margin_m must be >= 0");
    if (!(config.max_range_m > 0.0)) errors.push_back("seen_free.max_range_m must be > 0");
    if (!(config.z_step_m > 0.0)) errors.push_back("seen_free.z_step_m must be > 0");
    if (!(config.cell_m > 0.0)) errors.push_back("seen_free.cell_m must be > 0");
    if (!(config.floor_margin_m >= 0.0)) errors.push_back("seen_free.floor_margin_m must be >= 0");
    if (!std::isfinite(config.floor_band_m)) {
        errors.push_back("seen_free.floor_band_m must be finite");
    }
    return errors;
}

void SeenFreeSpace::AddScan(const geometry::Scan3D& scan, const Eigen::Isometry3d& T_map_robot) {
    if (!scan.cell_points_robot.empty()) return;
    Kept kept;
    kept.scan.geometry = scan.geometry;
    kept.scan.slice_pitch_rad = scan.slice_pitch_rad;
    kept.scan.range_m = scan.range_m;
    kept.scan.valid = scan.valid;
    kept.T_robot_map = T_map_robot.inverse();
    kept.T_map_robot = T_map_robot;
    const Eigen::Vector3d mount(scan.geometry.mount_x_m, scan.geometry.mount_y_m,
                                scan.geometry.mount_z_m);
    kept.scanner_xy_m = (T_map_robot * mount).head<2>();
    scans_.push_back(std::move(kept));
}

bool SeenFreeSpace::FreeIn(const Kept& kept, const Eigen::Vector3d& p_map) const {
    const geometry::Scan3D& s = kept.scan;
    const geometry::ScannerGeometry& g = s.geometry;
    if ((p_map.head<2>() - kept.scanner_xy_m).norm() > config_.max_range_m) return false;
    const Eigen::Vector3d p = kept.T_robot_map * p_map;
    // The ray origin rides on the head: solve pitch and origin together (two rounds suffice,
    // the optical offset is a few cm).
    double pitch = 0.0;
    Eigen::Vector3d d;
    for (int round = 0; round < 3; ++round) {
        d = p - geometry::RayOriginInRobot(g, pitch);
        pitch = std::atan2(d.z(), d.x());
    }
    const double distance = d.norm();
    if (distance <= 0.0) return false;
    const double azimuth = std::asin(std::clamp(d.y() / distance, -1.0, 1.0));
    if (d.x() * std::cos(pitch) + d.z() * std::sin(pitch) < 0.0) return false;  // behind
    // Slices around the pitch (slice_pitch_rad rises with the index).
    const auto& pitches = s.slice_pitch_rad;
    const auto up = std::upper_bound(pitches.begin(), pitches.end(), pitch);
    if (up == pitches.begin() || up == pitches.end()) return false;
    const int s1 = static_cast<int>(up - pitches.begin());
    const int s0 = s1 - 1;
    const double fan = geometry::DegToRad(g.fan_deg);
    const double step = fan / static_cast<double>(g.points_per_slice - 1);
    const double u = (azimuth + 0.5 * fan) / step;
    if (u < 0.0 || u > static_cast<double>(g.points_per_slice - 1)) return false;
    const int i0 = std::min(static_cast<int>(std::floor(u)), g.points_per_slice - 2);
    // Each of the four rays must reach beyond the point by the margin, or by the floor's margin
    // when it ended on the floor and the point lies above the floor band (the ray's end is
    // computed only where the two margins disagree).
    const bool above_floor = p_map.z() >= config_.floor_band_m;
    for (int sl : {s0, s1}) {
        for (int i : {i0, i0 + 1}) {
            const std::size_t k = s.Index(sl, i);
            if (!s.valid[k]) return false;
            const double range = static_cast<double>(s.range_m[k]);
            if (distance + config_.margin_m < range) continue;
            if (!above_floor || !(distance + config_.floor_margin_m < range)) return false;
            const double ray_pitch = pitches[static_cast<std::size_t>(sl)];
            const Eigen::Vector3d end =
                geometry::RayOriginInRobot(g, ray_pitch) +
                range * geometry::RayDirectionInRobot(ray_pitch, geometry::RayAzimuthRad(g, i));
            if (!((kept.T_map_robot * end).z() < config_.floor_band_m)) return false;
        }
    }
    return true;
}

bool SeenFreeSpace::PointFree(const Eigen::Vector3d& p_map) const {
    for (const Kept& kept : scans_) {
        if (FreeIn(kept, p_map)) return true;
    }
    return false;
}

int SeenFreeSpace::CountFree(const Eigen::Vector3d& p_map, std::size_t first_scan) const {
    int count = 0;
    for (std::size_t k = first_scan; k < scans_.size(); ++k) count += FreeIn(scans_[k], p_map);
    return count;
}

bool SeenFreeSpace::ColumnFree(const Eigen::Vector2d& xy_m, double z_min_m,
                               double z_max_m) const {
    if (scans_.empty() || !(z_max_m >= z_min_m)) return false;
    const int steps = std::max(1, static_cast<int>(std::ceil((z_max_m - z_min_m) / config_.z_step_m)));
    for (int k = 0; k <= steps; ++k) {
        const double z = z_min_m + (z_max_m - z_min_m) * k / steps;
        if (!PointFree({xy_m.x(), xy_m.y(), z})) return false;
    }
    return true;
}

}  // namespace ariadne::mission
