#include "mapping/Slice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "geometry/Pose2.hpp"

namespace ariadne::mapping {

SliceViewpoint MakeViewpoint(const Eigen::Isometry3d& T_map_robot,
                             const geometry::ScannerGeometry& geometry) {
    const Eigen::Vector3d axis_map =
        T_map_robot * Eigen::Vector3d(geometry.mount_x_m, geometry.mount_y_m, geometry.mount_z_m);
    SliceViewpoint viewpoint;
    viewpoint.position_m = axis_map.head<2>();
    viewpoint.heading_rad = geometry::FromIsometry3(T_map_robot).yaw_rad;
    viewpoint.fan_rad = geometry::DegToRad(geometry.fan_deg);
    if (geometry.points_per_slice > 1) {
        viewpoint.ray_step_rad = viewpoint.fan_rad / (geometry.points_per_slice - 1);
    }
    return viewpoint;
}

Slice2D ExtractSlice(const geometry::PointCloud& cloud_map, const SliceViewpoint& viewpoint,
                     const SliceSpec& spec, const SliceConfig& config) {
    Slice2D slice;
    slice.spec = spec;
    slice.viewpoint = viewpoint;
    const double z_low = spec.height_m - spec.half_thickness_m;
    const double z_high = spec.height_m + spec.half_thickness_m;
    const bool full_circle = viewpoint.fan_rad >= 2.0 * std::numbers::pi;
    const double half_fan = 0.5 * viewpoint.fan_rad + config.fan_margin_rad;

    std::vector<Eigen::Vector2d> points;
    std::vector<double> bearings;
    std::vector<double> ranges;
    for (const Eigen::Vector3d& p : cloud_map.points) {
        if (!p.allFinite()) {
            ++slice.rejected_invalid;
            continue;
        }
        if (p.z() < z_low || p.z() > z_high) {
            ++slice.rejected_height;
            continue;
        }
        const Eigen::Vector2d d = p.head<2>() - viewpoint.position_m;
        const double range = d.norm();
        if (range < config.min_range_m || range > config.max_range_m) {
            ++slice.rejected_range;
            continue;
        }
        const double bearing = geometry::WrapToPi(std::atan2(d.y(), d.x()) - viewpoint.heading_rad);
        if (!full_circle && std::abs(bearing) > half_fan) {
            ++slice.rejected_fan;
            continue;
        }
        points.push_back(p.head<2>());
        bearings.push_back(bearing);
        ranges.push_back(range);
    }

    // Order by bearing (ties by range) as a 2D scan would deliver them.
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return bearings[a] != bearings[b] ? bearings[a] < bearings[b] : ranges[a] < ranges[b];
    });
    slice.points_m.reserve(order.size());
    slice.bearing_rad.reserve(order.size());
    slice.range_m.reserve(order.size());
    for (std::size_t i : order) {
        slice.points_m.push_back(points[i]);
        slice.bearing_rad.push_back(bearings[i]);
        slice.range_m.push_back(ranges[i]);
    }
    return slice;
}

}  // namespace ariadne::mapping
