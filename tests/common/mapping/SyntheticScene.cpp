#include "SyntheticScene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/Angles.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::mapping::test {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// Parameter t >= 0 along o + t d (2D) where it meets segment a-b, if it does.
std::optional<double> HitSegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d e = b - a;
    const double denom = Cross(d, e);
    if (std::abs(denom) < 1e-15) return std::nullopt;
    const double t = Cross(a - o, e) / denom;
    const double u = Cross(a - o, d) / denom;
    if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
    return t;
}

bool Blocked(const Scene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
             std::size_t own_wall, double z) {
    const Eigen::Vector2d d = to - from;
    for (std::size_t k = 0; k < scene.walls.size(); ++k) {
        const Wall& w = scene.walls[k];
        if (k == own_wall || z < w.z_min_m || z > w.z_max_m) continue;
        const auto t = HitSegment(from, d, w.a, w.b);
        if (t && *t < 1.0 - 1e-9) return true;
    }
    return false;
}

}  // namespace

void AddLoop(Scene& scene, const std::vector<Eigen::Vector2d>& corners) {
    for (std::size_t i = 0; i < corners.size(); ++i) {
        scene.walls.push_back(
            {corners[i], corners[(i + 1) % corners.size()], 0.0, scene.ceiling_m});
    }
}

void AddPillar(Scene& scene, const Eigen::Vector2d& c, const Eigen::Vector2d& h) {
    AddLoop(scene, {c + Eigen::Vector2d(-h.x(), -h.y()), c + Eigen::Vector2d(h.x(), -h.y()),
                    c + Eigen::Vector2d(h.x(), h.y()), c + Eigen::Vector2d(-h.x(), h.y())});
}

std::optional<double> CastRay(const Scene& scene, const Eigen::Vector3d& o,
                              const Eigen::Vector3d& d, double max_range_m) {
    double best = std::numeric_limits<double>::infinity();
    for (const Wall& w : scene.walls) {
        const auto t = HitSegment(o.head<2>(), d.head<2>(), w.a, w.b);
        if (!t) continue;
        const double z = o.z() + *t * d.z();
        if (z >= w.z_min_m && z <= w.z_max_m) best = std::min(best, *t);
    }
    if (d.z() < 0.0) best = std::min(best, -o.z() / d.z());
    if (d.z() > 0.0) best = std::min(best, (scene.ceiling_m - o.z()) / d.z());
    if (!(best <= max_range_m)) return std::nullopt;
    return best;
}

geometry::PointCloud SimulateScan(const Scene& scene, const geometry::Pose2& T_map_robot,
                                  const geometry::ScannerGeometry& g, double sigma_m,
                                  std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, sigma_m);
    const Eigen::Isometry3d T = geometry::ToIsometry3(T_map_robot);
    geometry::PointCloud cloud;
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = geometry::NominalSlicePitchRad(g, s);
        const Eigen::Vector3d o = T * geometry::RayOriginInRobot(g, pitch);
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Eigen::Vector3d d =
                T.linear() * geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            const auto range = CastRay(scene, o, d, g.max_range_m);
            if (!range || *range < g.min_range_m) continue;  // misses are not points
            const double r = *range + (sigma_m > 0.0 ? noise(rng) : 0.0);
            cloud.points.push_back(o + r * d);
            cloud.reflectance.push_back(0.5f);
        }
    }
    return cloud;
}

Slice2D SimulateSlice(const Scene& scene, const SliceViewpoint& viewpoint, int rays, double sigma_m,
                      std::mt19937& rng, double max_range_m) {
    std::normal_distribution<double> noise(0.0, sigma_m);
    geometry::PointCloud cloud;
    const bool full = viewpoint.fan_rad >= 2.0 * std::numbers::pi;
    for (int i = 0; i < rays; ++i) {
        const double t = full ? static_cast<double>(i) / rays : static_cast<double>(i) / (rays - 1);
        const double bearing = viewpoint.heading_rad + viewpoint.fan_rad * (t - (full ? 0.0 : 0.5));
        const Eigen::Vector3d o(viewpoint.position_m.x(), viewpoint.position_m.y(), 0.5);
        const Eigen::Vector3d d(std::cos(bearing), std::sin(bearing), 0.0);
        const auto range = CastRay(scene, o, d, max_range_m);
        if (!range) continue;
        cloud.points.push_back(o + (*range + (sigma_m > 0.0 ? noise(rng) : 0.0)) * d);
    }
    SliceConfig config;
    config.max_range_m = max_range_m + 1.0;
    return ExtractSlice(cloud, viewpoint, SliceSpec{}, config);
}

InView WallsInView(const Scene& scene, const geometry::Pose2& T_map_robot,
                   const geometry::ScannerGeometry& g, const SliceSpec& spec, double max_range_m,
                   double step_m) {
    InView out;
    const Eigen::Isometry3d T = geometry::ToIsometry3(T_map_robot);
    const Eigen::Vector2d axis =
        (T * Eigen::Vector3d(g.mount_x_m, g.mount_y_m, g.mount_z_m)).head<2>();
    const double z_low = spec.height_m - spec.half_thickness_m;
    const double z_high = spec.height_m + spec.half_thickness_m;
    for (std::size_t k = 0; k < scene.walls.size(); ++k) {
        const Wall& wall = scene.walls[k];
        const double length = (wall.b - wall.a).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(length / step_m)));
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector2d w = wall.a + (wall.b - wall.a) * ((i + 0.5) / n);
            if (Blocked(scene, axis, w, k, spec.height_m)) continue;
            double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
            for (double p_deg = g.pitch_min_deg; p_deg <= g.pitch_max_deg; p_deg += 0.25) {
                const double pitch = geometry::DegToRad(p_deg);
                const Eigen::Vector3d o = T * geometry::RayOriginInRobot(g, pitch);
                const Eigen::Vector2d r =
                    T.linear().topLeftCorner<2, 2>().transpose() * (w - o.head<2>());
                if (r.x() <= 0.0) continue;  // behind the fan
                const double beta = std::atan2(r.y(), r.x());
                const double azimuth = std::atan(std::tan(beta) * std::cos(pitch));
                const Eigen::Vector3d d = geometry::RayDirectionInRobot(pitch, azimuth);
                const double z = o.z() + r.norm() * d.z() / d.head<2>().norm();
                z_min = std::min(z_min, z);
                z_max = std::max(z_max, z);
            }
            const bool reachable = z_max >= z_low && z_min <= z_high;
            if (reachable && (w - axis).norm() <= max_range_m) {
                out.length_m += length / n;
                out.samples_m.push_back(w);
            }
        }
    }
    return out;
}

double IdealPolygonArea(const InView& in_view, const SliceViewpoint& viewpoint) {
    std::vector<std::pair<double, Eigen::Vector2d>> by_bearing;
    for (const auto& s : in_view.samples_m) {
        const Eigen::Vector2d d = s - viewpoint.position_m;
        by_bearing.emplace_back(
            geometry::WrapToPi(std::atan2(d.y(), d.x()) - viewpoint.heading_rad), s);
    }
    std::sort(by_bearing.begin(), by_bearing.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    geometry::Ring2 ring{viewpoint.position_m};
    for (const auto& [bearing, p] : by_bearing) ring.push_back(p);
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const auto& a = ring[i];
        const auto& b = ring[(i + 1) % ring.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * twice;
}

}  // namespace ariadne::mapping::test
