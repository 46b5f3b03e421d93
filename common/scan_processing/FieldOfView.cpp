#include "scan_processing/FieldOfView.hpp"

#include <cmath>
#include <limits>

namespace ariadne::scan_processing {

FieldOfViewTop MakeFieldOfViewTop(const RayModel& rays, const Eigen::Isometry3d& T_level_robot) {
    FieldOfViewTop fov;
    fov.slices = rays.Slices();
    fov.T_robot_level = T_level_robot.inverse();
    const int last = rays.Slices() - 1;
    fov.origin_robot = rays.Origin(last);
    // The central ray of a slice lies in the x-z plane at the slice's pitch.
    const Eigen::Vector3d d = rays.Direction(last, rays.PointsPerSlice() / 2);
    fov.pitch_rad = std::atan2(d.z(), d.x());
    return fov;
}

double FieldOfViewTopZ(const FieldOfViewTop& fov, const Eigen::Vector2d& xy_level) {
    // The last fan spans the plane through the origin with normal n = (-sin p, 0, cos p) on
    // the side ahead of the scanner (forward f = (cos p, 0, sin p)). The vertical line
    // A + z e (robot frame) meets that plane where n . (A + z e - o) = 0.
    const double c = std::cos(fov.pitch_rad), s = std::sin(fov.pitch_rad);
    const Eigen::Vector3d n(-s, 0.0, c), f(c, 0.0, s);
    const Eigen::Vector3d a = fov.T_robot_level * Eigen::Vector3d(xy_level.x(), xy_level.y(), 0.0);
    const Eigen::Vector3d e = fov.T_robot_level.linear() * Eigen::Vector3d::UnitZ();
    const double ne = n.dot(e);
    if (ne <= 1e-9) return -std::numeric_limits<double>::infinity();
    const double z = -n.dot(a - fov.origin_robot) / ne;
    if (f.dot(a + z * e - fov.origin_robot) < 0.0) return -std::numeric_limits<double>::infinity();
    return z;
}

}  // namespace ariadne::scan_processing
