#include "SyntheticScene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/Angles.hpp"

namespace ariadne::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

geometry::OrientedBox Box(double cx, double cy, double sx, double sy, double z0, double z1,
                          double yaw = 0.0) {
    geometry::OrientedBox b;
    b.center_xy = {cx, cy};
    b.half_extent = {sx / 2.0, sy / 2.0};
    b.z_min_m = z0;
    b.z_max_m = z1;
    b.yaw_rad = yaw;
    return b;
}

/// Slab test in the box frame: entry and exit distances (t0 > t1 when missed).
void SlabInterval(const geometry::OrientedBox& b, const Eigen::Vector3d& o,
                  const Eigen::Vector3d& d, double& t0, double& t1) {
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    const Eigen::Vector3d ol(c * (o.x() - b.center_xy.x()) + s * (o.y() - b.center_xy.y()),
                             -s * (o.x() - b.center_xy.x()) + c * (o.y() - b.center_xy.y()), o.z());
    const Eigen::Vector3d dl(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
    const Eigen::Vector3d lo(-b.half_extent.x(), -b.half_extent.y(), b.z_min_m);
    const Eigen::Vector3d hi(b.half_extent.x(), b.half_extent.y(), b.z_max_m);
    t0 = -kInf;
    t1 = kInf;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(dl(a)) < 1e-12) {
            if (ol(a) < lo(a) || ol(a) > hi(a)) t0 = kInf;
            continue;
        }
        double ta = (lo(a) - ol(a)) / dl(a), tb = (hi(a) - ol(a)) / dl(a);
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
}

}  // namespace

Eigen::Vector3d SensorInRobot(const geometry::ScannerGeometry& geometry) {
    return geometry::RayOriginInRobot(geometry, 0.0);
}

Eigen::Isometry3d PlanarPose(double x_m, double y_m, double yaw_rad) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
    return T;
}

Scene OfficeScene() {
    Scene s;
    s.name = "office";
    s.room = Box(0, 0, 10, 7, 0, 3);
    s.solids = {Box(2, 1.5, 0.4, 0.4, 0, 3),           Box(-2, -1.5, 0.4, 0.4, 0, 3),
                Box(-3, 2.2, 1.4, 0.7, 0, 0.75, 0.3),  Box(4.5, -2.5, 0.5, 1.2, 0, 1.9),
                Box(0.5, -2.6, 0.6, 0.6, 0, 0.6, 0.7), Box(-4.2, -2.8, 0.8, 0.5, 0, 1.1, -0.2)};
    s.T_world_robot_poses = {PlanarPose(-1.0, 0.5, 0.2), PlanarPose(0.5, -0.5, 0.9),
                             PlanarPose(1.0, 1.0, -0.4), PlanarPose(-2.5, -0.2, 1.6)};
    return s;
}

Scene HallScene() {
    Scene s;
    s.name = "hall";
    s.room = Box(0, 0, 16, 10, 0, 4);
    s.solids = {Box(-4, -2, 0.5, 0.5, 0, 4),          Box(4, -2, 0.5, 0.5, 0, 4),
                Box(-4, 2.5, 0.5, 0.5, 0, 4),         Box(4, 2.5, 0.5, 0.5, 0, 4),
                Box(0, 4.5, 6, 0.5, 0, 2.2),          Box(-6.5, -3, 1, 2.5, 0, 1.5, 0.1),
                Box(2, -3.8, 1.2, 0.8, 0, 0.9, -0.5), Box(-1.5, -1, 0.8, 0.8, 0, 0.8, 0.4),
                Box(6.5, 1, 0.6, 1.8, 0, 1.2)};
    s.T_world_robot_poses = {PlanarPose(-2.0, 0.0, 0.0), PlanarPose(0.0, 0.8, 0.6),
                             PlanarPose(2.0, -0.5, -0.3), PlanarPose(0.5, -1.8, 2.0)};
    return s;
}

Scene CorridorScene() {
    Scene s;
    s.name = "corridor";
    s.room = Box(0, 0, 120, 2.4, 0, 2.8);
    s.T_world_robot_poses = {PlanarPose(-1.0, 0.1, 0.05), PlanarPose(0.5, -0.1, -0.05)};
    return s;
}

Scene TwoRoomsScene() {
    const double w = kTwoRoomsWallThickness_m;
    Scene s;
    s.name = "two_rooms";
    s.room = Box(w / 2.0, 0, 10.0 + w, 10, 0, 3);            // x in [-5, 5 + w], y in [-5, 5]
    s.solids = {Box(w / 2.0, -2.85, w, 4.3, 0, 3),           // wall, y in [-5, -0.7]
                Box(w / 2.0, 2.85, w, 4.3, 0, 3),            // wall, y in [0.7, 5]
                Box(w / 2.0, 0, w, 1.4, 2.1, 3),             // lintel above the door
                Box(-3.0, 1.5, 0.4, 0.4, 0, 3),              // near room: pillar
                Box(-2.5, -1.8, 0.8, 0.6, 0, 0.9, 0.3),      // ... crate
                Box(-4.0, -3.5, 1.2, 0.8, 0, 1.5, -0.2),     // ... shelf
                Box(3.2 + w, -2.5, 0.5, 0.5, 0, 3),          // far room: pillar
                Box(3.0 + w, 2.9, 1.0, 0.6, 0, 1.2, -0.4)};  // ... crate
    // Near room: three scans turning from the door to the room; far room: one facing the wall
    // from 2.5 m, which sees the wall's far face (30 m^2) and, through the door, the near room.
    s.T_world_robot_poses = {PlanarPose(-1.5, 0.3, 0.0), PlanarPose(-2.2, -0.6, 1.5),
                             PlanarPose(-2.8, 0.4, 3.0),
                             PlanarPose(2.65 + w, -0.2, std::numbers::pi - 0.1)};
    return s;
}

double CastRay(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
    double t0 = 0, t1 = 0;
    SlabInterval(scene.room, o, d, t0, t1);
    double best = (t0 <= 0.0 && t1 > 0.0) ? t1 : kInf;  // from inside: the exit
    for (const auto& solid : scene.solids) {
        SlabInterval(solid, o, d, t0, t1);
        if (t0 <= t1 && t0 > 0.0) best = std::min(best, t0);
    }
    return best;
}

geometry::Scan3D SimulateScan(const Scene& scene, const geometry::ScannerGeometry& g,
                              const Eigen::Isometry3d& T_world_robot, double range_sigma_m,
                              std::mt19937& rng) {
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    std::normal_distribution<double> noise(0.0, range_sigma_m);
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = scan.slice_pitch_rad[static_cast<std::size_t>(s)];
        const Eigen::Vector3d origin = T_world_robot * geometry::RayOriginInRobot(g, pitch);
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Eigen::Vector3d dir =
                T_world_robot.linear() *
                geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            const double range =
                CastRay(scene, origin, dir) + (range_sigma_m > 0.0 ? noise(rng) : 0.0);
            const std::size_t i = scan.Index(s, p);
            if (!(range >= g.min_range_m && range <= g.max_range_m)) continue;
            scan.range_m[i] = static_cast<float>(range);
            scan.reflectance[i] = 0.5f;
            scan.valid[i] = 1;
        }
    }
    return scan;
}

geometry::PointCloud SimulateCloud(const Scene& scene, const geometry::ScannerGeometry& g,
                                   const Eigen::Isometry3d& T_world_robot, double range_sigma_m,
                                   std::mt19937& rng) {
    return geometry::ToRobotCloud(SimulateScan(scene, g, T_world_robot, range_sigma_m, rng));
}

bool IsFree(const Scene& scene, double x_m, double y_m, double margin_m) {
    geometry::OrientedBox inner = scene.room;
    inner.half_extent -= Eigen::Vector2d(margin_m, margin_m);
    if (!geometry::Contains(inner,
                            Eigen::Vector3d(x_m, y_m, 0.5 * (inner.z_min_m + inner.z_max_m))))
        return false;
    for (const auto& solid : scene.solids) {
        geometry::OrientedBox grown = solid;
        grown.half_extent += Eigen::Vector2d(margin_m, margin_m);
        if (geometry::Contains(grown,
                               Eigen::Vector3d(x_m, y_m, 0.5 * (solid.z_min_m + solid.z_max_m))))
            return false;
    }
    return true;
}

std::vector<ScanPair> RandomScanPairs(const Scene& scene, int count, std::mt19937& rng) {
    std::uniform_real_distribution<double> ux(
        scene.room.center_xy.x() - scene.room.half_extent.x(),
        scene.room.center_xy.x() + scene.room.half_extent.x());
    std::uniform_real_distribution<double> uy(
        scene.room.center_xy.y() - scene.room.half_extent.y(),
        scene.room.center_xy.y() + scene.room.half_extent.y());
    std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi),
        ustep(0.5, 1.5), uturn(-1.0, 1.0);
    std::vector<ScanPair> pairs;
    while (static_cast<int>(pairs.size()) < count) {
        const double x = ux(rng), y = uy(rng), yaw = uyaw(rng);
        const double heading = yaw + geometry::DegToRad(40.0) * uturn(rng), step = ustep(rng);
        const double x2 = x + step * std::cos(heading), y2 = y + step * std::sin(heading);
        if (!IsFree(scene, x, y, 0.7) || !IsFree(scene, x2, y2, 0.7)) continue;
        pairs.push_back({PlanarPose(x, y, yaw),
                         PlanarPose(x2, y2, yaw + geometry::DegToRad(30.0) * uturn(rng))});
    }
    return pairs;
}

Eigen::Isometry3d RandomPerturbation(double max_translation_m, double max_rotation_rad,
                                     std::mt19937& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::Vector3d t(gauss(rng), gauss(rng), gauss(rng));
    Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = t.normalized() * (max_translation_m * unit(rng));
    T.linear() =
        Eigen::AngleAxisd(max_rotation_rad * unit(rng), axis.normalized()).toRotationMatrix();
    return T;
}

double Percentile(std::vector<double> values, double percent) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double pos = percent / 100.0 * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace ariadne::test
