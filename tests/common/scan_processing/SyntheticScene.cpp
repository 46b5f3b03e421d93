#include "common/scan_processing/SyntheticScene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

Eigen::Vector2d Rotate(double yaw, const Eigen::Vector2d& v) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Slab test of a ray against an axis-aligned box in the box's frame; near_axis: the slab hit.
double SlabHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
               const Eigen::Vector3d& hi, int* near_axis) {
    double t_near = -kInf, t_far = kInf;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
            if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
            continue;
        }
        double t1 = (lo[a] - o[a]) / d[a], t2 = (hi[a] - o[a]) / d[a];
        if (t1 > t2) std::swap(t1, t2);
        if (t1 > t_near) {
            t_near = t1;
            *near_axis = a;
        }
        t_far = std::min(t_far, t2);
        if (t_near > t_far) return kInf;
    }
    return t_near > kEps ? t_near : kInf;
}

double CylinderHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector2d& c,
                   double r, double z_min, double z_max, Eigen::Vector3d* normal) {
    double best = kInf;
    const Eigen::Vector2d oc = o.head<2>() - c;
    const double a = d.head<2>().squaredNorm(), b = 2.0 * oc.dot(d.head<2>()),
                 k = oc.squaredNorm() - r * r;
    const double disc = b * b - 4.0 * a * k;
    if (a > 1e-12 && disc >= 0.0) {
        for (double t : {(-b - std::sqrt(disc)) / (2.0 * a), (-b + std::sqrt(disc)) / (2.0 * a)}) {
            const double z = o.z() + t * d.z();
            if (t > kEps && z >= z_min && z <= z_max && t < best) {
                best = t;
                const Eigen::Vector2d radial = (o.head<2>() + t * d.head<2>() - c) / r;
                *normal = Eigen::Vector3d(radial.x(), radial.y(), 0.0);
            }
        }
    }
    if (std::abs(d.z()) > 1e-12) {
        for (double zc : {z_min, z_max}) {
            const double t = (zc - o.z()) / d.z();
            if (t > kEps && (o.head<2>() + t * d.head<2>() - c).norm() <= r && t < best) {
                best = t;
                *normal = Eigen::Vector3d::UnitZ();
            }
        }
    }
    return best;
}

}  // namespace

void SyntheticScene::AddFloorAndCeiling(double height) {
    primitives_.push_back({Primitive::Shape::kPlane, kLabelFloor, Eigen::Vector2d::Zero(),
                           Eigen::Vector2d::Zero(), 0.0, 0.0, 0.0});
    primitives_.push_back({Primitive::Shape::kPlane, kLabelCeiling, Eigen::Vector2d::Zero(),
                           Eigen::Vector2d::Zero(), 0.0, height, height});
}

void SyntheticScene::AddRoom(double x_min, double x_max, double y_min, double y_max, double height,
                             double thickness) {
    AddFloorAndCeiling(height);
    const double lx = x_max - x_min + 2 * thickness, ly = y_max - y_min + 2 * thickness;
    const double cx = 0.5 * (x_min + x_max), cy = 0.5 * (y_min + y_max);
    AddWall({cx, y_min - 0.5 * thickness}, lx, thickness, 0.0, 0.0, height);
    AddWall({cx, y_max + 0.5 * thickness}, lx, thickness, 0.0, 0.0, height);
    AddWall({x_min - 0.5 * thickness, cy}, ly, thickness, std::numbers::pi / 2, 0.0, height);
    AddWall({x_max + 0.5 * thickness, cy}, ly, thickness, std::numbers::pi / 2, 0.0, height);
}

void SyntheticScene::AddWall(const Eigen::Vector2d& center_xy, double length, double thickness,
                             double yaw_rad, double z_min, double z_max) {
    primitives_.push_back({Primitive::Shape::kBox, kLabelWall, center_xy,
                           Eigen::Vector2d(0.5 * length, 0.5 * thickness), yaw_rad, z_min, z_max});
}

int SyntheticScene::AddBox(const std::string& name, const Eigen::Vector2d& center_xy,
                           const Eigen::Vector2d& size_xy, double yaw_rad, double z_min,
                           double z_max) {
    const int id = static_cast<int>(objects_.size());
    primitives_.push_back(
        {Primitive::Shape::kBox, id, center_xy, 0.5 * size_xy, yaw_rad, z_min, z_max});
    objects_.push_back({name, {center_xy, 0.5 * size_xy, yaw_rad, z_min, z_max}});
    return id;
}

int SyntheticScene::AddCylinder(const std::string& name, const Eigen::Vector2d& center_xy,
                                double radius, double z_min, double z_max) {
    const int id = static_cast<int>(objects_.size());
    primitives_.push_back({Primitive::Shape::kCylinder, id, center_xy,
                           Eigen::Vector2d(radius, radius), 0.0, z_min, z_max});
    objects_.push_back({name, {center_xy, Eigen::Vector2d(radius, radius), 0.0, z_min, z_max}});
    return id;
}

int SyntheticScene::AddTable(const std::string& name, const Eigen::Vector2d& center_xy,
                             const Eigen::Vector2d& size_xy, double yaw_rad, double height,
                             double top_thickness, double leg_radius, double leg_inset) {
    const int id = static_cast<int>(objects_.size());
    primitives_.push_back({Primitive::Shape::kBox, id, center_xy, 0.5 * size_xy, yaw_rad,
                           height - top_thickness, height});
    const Eigen::Vector2d leg_half = 0.5 * size_xy - Eigen::Vector2d::Constant(leg_inset);
    for (const auto& sign : {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, 1),
                             Eigen::Vector2d(-1, -1)}) {
        const Eigen::Vector2d c = center_xy + Rotate(yaw_rad, leg_half.cwiseProduct(sign));
        primitives_.push_back({Primitive::Shape::kCylinder, id, c,
                               Eigen::Vector2d(leg_radius, leg_radius), 0.0, 0.0,
                               height - top_thickness});
    }
    objects_.push_back({name, {center_xy, 0.5 * size_xy, yaw_rad, 0.0, height}, true});
    return id;
}

double SyntheticScene::Intersect(const Primitive& prim, const Eigen::Vector3d& o,
                                 const Eigen::Vector3d& d, Eigen::Vector3d* normal) {
    switch (prim.shape) {
        case Primitive::Shape::kPlane: {
            if (std::abs(d.z()) < 1e-12) return kInf;
            const double t = (prim.z_min - o.z()) / d.z();
            *normal = Eigen::Vector3d::UnitZ();
            return t > kEps ? t : kInf;
        }
        case Primitive::Shape::kBox: {
            const Eigen::Vector2d ol = Rotate(-prim.yaw, o.head<2>() - prim.center);
            const Eigen::Vector2d dl = Rotate(-prim.yaw, d.head<2>());
            int axis = 2;
            const double t = SlabHit({ol.x(), ol.y(), o.z()}, {dl.x(), dl.y(), d.z()},
                                     {-prim.half.x(), -prim.half.y(), prim.z_min},
                                     {prim.half.x(), prim.half.y(), prim.z_max}, &axis);
            if (axis == 2) {
                *normal = Eigen::Vector3d::UnitZ();
            } else {
                const Eigen::Vector2d local =
                    axis == 0 ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY();
                const Eigen::Vector2d n = Rotate(prim.yaw, local);
                *normal = Eigen::Vector3d(n.x(), n.y(), 0.0);
            }
            return t;
        }
        case Primitive::Shape::kCylinder:
            return CylinderHit(o, d, prim.center, prim.half.x(), prim.z_min, prim.z_max, normal);
    }
    return kInf;
}

double SyntheticScene::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, int* label,
                            Eigen::Vector3d* normal) const {
    double best = kInf;
    int best_label = kLabelNothing;
    Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ(), n;
    for (const Primitive& prim : primitives_) {
        const double t = Intersect(prim, origin, dir, &n);
        if (t < best) {
            best = t;
            best_label = prim.label;
            best_normal = n;
        }
    }
    if (label) *label = best_label;
    if (normal) *normal = best_normal;
    return best;
}

geometry::Scan3D SyntheticScene::Scan(const geometry::ScannerGeometry& g,
                                      const geometry::Pose2& T_world_robot, double noise_sigma_m,
                                      std::uint32_t seed, std::vector<int>* labels) const {
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    scan.T_odom_robot = T_world_robot;
    const Eigen::Isometry3d T = geometry::ToIsometry3(T_world_robot);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_sigma_m);
    if (labels) labels->assign(scan.CellCount(), kLabelNothing);
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = scan.slice_pitch_rad[static_cast<std::size_t>(s)];
        const Eigen::Vector3d origin = T * geometry::RayOriginInRobot(g, pitch);
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Eigen::Vector3d dir =
                T.linear() * geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            int label = kLabelNothing;
            const double range = Cast(origin, dir, &label) + noise(rng);
            const std::size_t i = scan.Index(s, p);
            if (!(range >= g.min_range_m && range <= g.max_range_m)) continue;
            scan.range_m[i] = static_cast<float>(range);
            scan.reflectance[i] = 0.5f;
            scan.valid[i] = 1;
            if (labels) (*labels)[i] = label;
        }
    }
    return scan;
}

std::vector<Eigen::Vector3d> SyntheticScene::Corners(int object) const {
    std::vector<Eigen::Vector3d> corners;
    for (const Primitive& prim : primitives_) {
        if (prim.label != object) continue;
        for (double sx : {-1.0, 1.0}) {
            for (double sy : {-1.0, 1.0}) {
                const Eigen::Vector2d xy =
                    prim.center + Rotate(prim.yaw, prim.half.cwiseProduct(Eigen::Vector2d(sx, sy)));
                corners.emplace_back(xy.x(), xy.y(), prim.z_min);
                corners.emplace_back(xy.x(), xy.y(), prim.z_max);
            }
        }
    }
    return corners;
}

std::vector<SyntheticScene::Sample> SyntheticScene::VisibleSamples(
    int object, const geometry::ScannerGeometry& g, const geometry::Pose2& T_world_robot,
    double step_deg, std::uint32_t seed) const {
    // Angular window of the object as seen from the pitch axis, clipped to the field of view.
    const Eigen::Isometry3d T = geometry::ToIsometry3(T_world_robot);
    const Eigen::Vector3d axis(g.mount_x_m, g.mount_y_m, g.mount_z_m);
    double p_lo = geometry::DegToRad(g.pitch_max_deg), p_hi = geometry::DegToRad(g.pitch_min_deg);
    double a_lo = geometry::DegToRad(0.5 * g.fan_deg), a_hi = -a_lo;
    for (const Eigen::Vector3d& c : Corners(object)) {
        const Eigen::Vector3d d = T.inverse() * c - axis;
        p_lo = std::min(p_lo, std::atan2(d.z(), d.x()));
        p_hi = std::max(p_hi, std::atan2(d.z(), d.x()));
        a_lo = std::min(a_lo, std::asin(d.y() / d.norm()));
        a_hi = std::max(a_hi, std::asin(d.y() / d.norm()));
    }
    const double margin = geometry::DegToRad(3.0), step = geometry::DegToRad(step_deg);
    p_lo = std::max(p_lo - margin, geometry::DegToRad(g.pitch_min_deg));
    p_hi = std::min(p_hi + margin, geometry::DegToRad(g.pitch_max_deg));
    a_lo = std::max(a_lo - margin, geometry::DegToRad(-0.5 * g.fan_deg));
    a_hi = std::min(a_hi + margin, geometry::DegToRad(0.5 * g.fan_deg));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    std::vector<Sample> samples;
    for (double pitch = p_lo; pitch < p_hi; pitch += step) {
        for (double az = a_lo; az < a_hi; az += step) {
            const double pj = std::min(pitch + step * jitter(rng), p_hi),
                         aj = std::min(az + step * jitter(rng), a_hi);
            const Eigen::Vector3d origin = T * geometry::RayOriginInRobot(g, pj);
            const Eigen::Vector3d dir = T.linear() * geometry::RayDirectionInRobot(pj, aj);
            int label = kLabelNothing;
            Eigen::Vector3d normal;
            const double t = Cast(origin, dir, &label, &normal);
            if (label == object && t >= g.min_range_m && t <= g.max_range_m) {
                samples.push_back(
                    {origin + t * dir, std::asin(std::min(1.0, std::abs(normal.dot(dir))))});
            }
        }
    }
    return samples;
}

SyntheticScene MakeOfficeScene() {
    SyntheticScene scene;
    constexpr double kHeight = 2.7, kT = 0.15, kDeg = std::numbers::pi / 180.0;
    scene.AddFloorAndCeiling(kHeight);
    scene.AddWall({2.5, -3.0 - 0.5 * kT}, 8.0 + 2 * kT, kT, 0.0, 0.0, kHeight);        // south
    scene.AddWall({6.5 + 0.5 * kT, 0.0}, 6.0 + 2 * kT, kT, 90 * kDeg, 0.0, kHeight);   // east
    scene.AddWall({-1.5 - 0.5 * kT, 0.0}, 6.0 + 2 * kT, kT, 90 * kDeg, 0.0, kHeight);  // west
    scene.AddWall({0.175, 3.0 + 0.5 * kT}, 3.65, kT, 0.0, 0.0, kHeight);  // north, left of the door
    scene.AddWall({4.775, 3.0 + 0.5 * kT}, 3.75, kT, 0.0, 0.0, kHeight);  // north, right of it
    scene.AddWall({2.45, 3.0 + 0.5 * kT}, 0.9, kT, 0.0, 2.05, kHeight);   // lintel
    scene.AddWall({2.5, 4.6}, 8.0, kT, 0.0, 0.0, kHeight);                // corridor behind
    scene.AddTable("table", {2.6, 0.9}, {1.2, 0.8}, 10 * kDeg, 0.75);
    scene.AddBox("box", {3.6, -1.3}, {0.5, 0.5}, 30 * kDeg, 0.0, 0.5);
    scene.AddBox("cupboard", {5.9, 1.9}, {0.5, 1.0}, 0.0, 0.0, 2.0);
    scene.AddCylinder("bin", {1.8, -1.6}, 0.2, 0.0, 0.6);
    scene.AddBox("sideboard", {4.6, -2.6}, {1.6, 0.45}, 0.0, 0.0, 0.9);
    scene.AddTable("far table", {5.4, -0.6}, {0.8, 0.8}, -20 * kDeg, 0.72);
    scene.AddCylinder("stool", {1.0, 1.6}, 0.17, 0.0, 0.45);
    return scene;
}

SyntheticScene MakeCorridorScene() {
    SyntheticScene scene;
    scene.AddRoom(-1.0, 15.0, -1.2, 1.2, 2.6);
    scene.AddBox("crate", {7.5, 0.7}, {0.6, 0.4}, 0.0, 0.0, 0.7);
    scene.AddCylinder("bin", {4.0, -0.8}, 0.25, 0.0, 1.0);
    scene.AddTable("desk", {6.0, -0.85}, {1.4, 0.6}, 0.0, 0.74);
    scene.AddBox("cabinet", {10.0, 0.9}, {0.8, 0.5}, 0.0, 0.0, 1.2);
    return scene;
}

}  // namespace ariadne::scan_processing::test
