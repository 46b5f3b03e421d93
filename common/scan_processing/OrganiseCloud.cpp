#include "scan_processing/OrganiseCloud.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {
namespace {

struct RayCoordinates {
    double pitch_rad = 0.0;
    double azimuth_rad = 0.0;
    double range_m = 0.0;
};

// Inverts d = (cos a cos p, sin a, cos a sin p) about the pitch-dependent ray origin.
RayCoordinates ToRayCoordinates(const geometry::ScannerGeometry& g, const Eigen::Vector3d& p) {
    RayCoordinates rc;
    for (int iteration = 0; iteration < 3; ++iteration) {
        const Eigen::Vector3d d = p - geometry::RayOriginInRobot(g, rc.pitch_rad);
        rc.pitch_rad = std::atan2(d.z(), d.x());
        rc.range_m = d.norm();
        rc.azimuth_rad =
            rc.range_m > 0.0 ? std::asin(std::clamp(d.y() / rc.range_m, -1.0, 1.0)) : 0.0;
    }
    return rc;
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
        const RayCoordinates rc = ToRayCoordinates(g, p);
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
