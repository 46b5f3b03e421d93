#include "geometry/Scan3D.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::geometry {

std::vector<std::string> Validate(const ScannerGeometry& g) {
    std::vector<std::string> errors;
    if (g.points_per_slice < 2) errors.push_back("points_per_slice must be at least 2");
    if (g.slices < 2) errors.push_back("slices must be at least 2");
    if (!(g.fan_deg > 0.0 && g.fan_deg <= 360.0)) errors.push_back("fan_deg must be in (0, 360]");
    if (!(g.pitch_min_deg < g.pitch_max_deg)) errors.push_back("pitch_min_deg must be below pitch_max_deg");
    if (!(g.pitch_min_deg >= -90.0 && g.pitch_max_deg <= 90.0)) {
        errors.push_back("pitch range must lie within [-90, 90] degrees");
    }
    if (!(g.min_range_m >= 0.0)) errors.push_back("min_range_m must be >= 0");
    if (!(g.max_range_m > g.min_range_m)) errors.push_back("max_range_m must exceed min_range_m");
    if (!std::isfinite(g.mount_x_m) || !std::isfinite(g.mount_y_m) || !std::isfinite(g.mount_z_m) ||
        !std::isfinite(g.optical_offset_z_m)) {
        errors.push_back("mount offsets must be finite");
    }
    return errors;
}

double RayAzimuthRad(const ScannerGeometry& g, int point) {
    const double fan = DegToRad(g.fan_deg);
    return -0.5 * fan + fan * static_cast<double>(point) / static_cast<double>(g.points_per_slice - 1);
}

double NominalSlicePitchRad(const ScannerGeometry& g, int slice) {
    const double t = static_cast<double>(slice) / static_cast<double>(g.slices - 1);
    return DegToRad(g.pitch_min_deg + t * (g.pitch_max_deg - g.pitch_min_deg));
}

Eigen::Vector3d RayOriginInRobot(const ScannerGeometry& g, double pitch_rad) {
    // The optical centre rides on the nodding head: rotate its offset by the pitch.
    const Eigen::Vector3d offset(-std::sin(pitch_rad) * g.optical_offset_z_m, 0.0,
                                 std::cos(pitch_rad) * g.optical_offset_z_m);
    return Eigen::Vector3d(g.mount_x_m, g.mount_y_m, g.mount_z_m) + offset;
}

Eigen::Vector3d RayDirectionInRobot(double pitch_rad, double azimuth_rad) {
    // Fan in the head's x-y plane, head pitched up by pitch_rad about its y axis.
    const double ca = std::cos(azimuth_rad);
    return {ca * std::cos(pitch_rad), std::sin(azimuth_rad), ca * std::sin(pitch_rad)};
}

Scan3D MakeEmptyScan(const ScannerGeometry& g) {
    Scan3D scan;
    scan.geometry = g;
    const std::size_t cells = scan.CellCount();
    scan.slice_pitch_rad.resize(static_cast<std::size_t>(g.slices));
    for (int s = 0; s < g.slices; ++s) scan.slice_pitch_rad[static_cast<std::size_t>(s)] = NominalSlicePitchRad(g, s);
    scan.range_m.assign(cells, 0.0f);
    scan.reflectance.assign(cells, 0.0f);
    scan.valid.assign(cells, 0);
    return scan;
}

std::vector<std::string> Validate(const Scan3D& scan) {
    std::vector<std::string> errors = Validate(scan.geometry);
    if (!errors.empty()) return errors;
    const std::size_t cells = scan.CellCount();
    if (scan.slice_pitch_rad.size() != static_cast<std::size_t>(scan.geometry.slices)) {
        errors.push_back("slice_pitch_rad has " + std::to_string(scan.slice_pitch_rad.size()) +
                         " values for " + std::to_string(scan.geometry.slices) + " slices");
    }
    const auto check_size = [&](std::size_t size, const char* field) {
        if (size != cells) {
            errors.push_back(std::string(field) + " has " + std::to_string(size) + " values for a " +
                             std::to_string(scan.geometry.slices) + " x " +
                             std::to_string(scan.geometry.points_per_slice) + " grid");
        }
    };
    check_size(scan.range_m.size(), "range_m");
    check_size(scan.reflectance.size(), "reflectance");
    check_size(scan.valid.size(), "valid");
    if (!scan.cell_points_robot.empty()) check_size(scan.cell_points_robot.size(), "cell_points_robot");
    if (!errors.empty()) return errors;
    for (double pitch : scan.slice_pitch_rad) {
        if (!std::isfinite(pitch)) { errors.push_back("slice_pitch_rad holds a non-finite value"); break; }
    }
    for (std::size_t i = 0; i < cells; ++i) {
        const bool finite_point =
            scan.cell_points_robot.empty() || scan.cell_points_robot[i].allFinite();
        if (scan.valid[i] && (!std::isfinite(scan.range_m[i]) ||
                              !std::isfinite(scan.reflectance[i]) || !finite_point)) {
            errors.push_back("valid cell " + std::to_string(i) + " holds a non-finite range or reflectance");
            break;
        }
    }
    if (!std::isfinite(scan.T_odom_robot.x_m) || !std::isfinite(scan.T_odom_robot.y_m) ||
        !std::isfinite(scan.T_odom_robot.yaw_rad)) {
        errors.push_back("odometry pose is not finite");
    }
    return errors;
}

Eigen::Vector3d CellPointInRobot(const Scan3D& scan, int slice, int point) {
    if (!scan.cell_points_robot.empty()) {
        return scan.cell_points_robot[scan.Index(slice, point)].cast<double>();
    }
    const double pitch = scan.slice_pitch_rad[static_cast<std::size_t>(slice)];
    const double range = scan.range_m[scan.Index(slice, point)];
    return RayOriginInRobot(scan.geometry, pitch) +
           range * RayDirectionInRobot(pitch, RayAzimuthRad(scan.geometry, point));
}

PointCloud ToRobotCloud(const Scan3D& scan) {
    PointCloud cloud;
    cloud.points.reserve(scan.CellCount());
    cloud.reflectance.reserve(scan.CellCount());
    for (int s = 0; s < scan.geometry.slices; ++s) {
        for (int p = 0; p < scan.geometry.points_per_slice; ++p) {
            const std::size_t i = scan.Index(s, p);
            if (!scan.valid[i]) continue;
            cloud.points.push_back(CellPointInRobot(scan, s, p));
            cloud.reflectance.push_back(scan.reflectance[i]);
        }
    }
    return cloud;
}

PointCloud TransformCloud(const Eigen::Isometry3d& T_a_b, const PointCloud& cloud_b) {
    PointCloud cloud_a;
    cloud_a.reflectance = cloud_b.reflectance;
    cloud_a.points.reserve(cloud_b.size());
    for (const auto& p : cloud_b.points) cloud_a.points.push_back(T_a_b * p);
    return cloud_a;
}

}  // namespace ariadne::geometry
