#include "scan_processing/OrganiseCloud.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {
namespace {

struct RayCoordinates {
    double pitch_rad = 0.0;
    double azimuth_rad = 0.0;
    double range_m = 0.0;
};

// Inverts the ray model in closed form. With q = p - mount, the ray origin at pitch t is
// mount + c (-sin t, 0, cos t) and the direction (cos a cos t, sin a, cos a sin t), so in the x-z
// plane (q_x, q_z) is the vector (r cos a, c) turned by t: |.|^2 = (r cos a)^2 + c^2 gives
// r cos a, the angle gives t; q_y = r sin a gives a. False when p lies behind the scanner's fan
// or inside the circle the optical centre moves on.
bool ToRayCoordinates(const geometry::ScannerGeometry& g, const Eigen::Vector3d& p,
                      RayCoordinates& rc) {
    const Eigen::Vector3d q = p - Eigen::Vector3d(g.mount_x_m, g.mount_y_m, g.mount_z_m);
    const double c = g.optical_offset_z_m;
    const double planar_sq = q.x() * q.x() + q.z() * q.z() - c * c;
    if (planar_sq < 0.0) return false;
    const double forward = std::sqrt(planar_sq);  // r cos a >= 0: the fan's half space
    rc.pitch_rad = std::atan2(q.z(), q.x()) - std::atan2(c, forward);
    rc.azimuth_rad = std::atan2(q.y(), forward);
    rc.range_m = std::hypot(forward, q.y());
    if (rc.pitch_rad > std::numbers::pi) rc.pitch_rad -= 2.0 * std::numbers::pi;
    if (rc.pitch_rad <= -std::numbers::pi) rc.pitch_rad += 2.0 * std::numbers::pi;
    return true;
}

}  // namespace

OrganisedCloud OrganiseCloud(const geometry::PointCloud& cloud,
                             const geometry::ScannerGeometry& g) {
    OrganisedCloud out;
    out.scan = geometry::MakeEmptyScan(g);
    auto& scan = out.scan;
    scan.cell_points_robot.assign(scan.CellCount(), Eigen::Vector3f::Zero());
    const double pitch_min = geometry::DegToRad(g.pitch_min_deg);
    const double pitch_step =
        geometry::DegToRad(g.pitch_max_deg - g.pitch_min_deg) / (g.slices - 1);
    const double fan = geometry::DegToRad(g.fan_deg);
    const double azimuth_step = fan / (g.points_per_slice - 1);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        const Eigen::Vector3d& p = cloud.points[i];
        if (!p.allFinite()) {
            ++out.non_finite;
            continue;
        }
        RayCoordinates rc;
        if (!ToRayCoordinates(g, p, rc)) {
            ++out.outside_field_of_view;
            continue;
        }
        const long slice = std::lround((rc.pitch_rad - pitch_min) / pitch_step);
        const long ray = std::lround((rc.azimuth_rad + 0.5 * fan) / azimuth_step);
        if (slice < 0 || slice >= g.slices || ray < 0 || ray >= g.points_per_slice ||
            rc.range_m < g.min_range_m || rc.range_m > g.max_range_m) {
            ++out.outside_field_of_view;
            continue;
        }
        const std::size_t cell = scan.Index(static_cast<int>(slice), static_cast<int>(ray));
        if (scan.valid[cell]) {
            ++out.hidden;
            if (scan.range_m[cell] <= rc.range_m) continue;
        }
        scan.valid[cell] = 1;
        scan.range_m[cell] = static_cast<float>(rc.range_m);
        scan.reflectance[cell] = cloud.HasReflectance() ? cloud.reflectance[i] : 0.0f;
        scan.cell_points_robot[cell] = p.cast<float>();
    }
    return out;
}

}  // namespace ariadne::scan_processing
