#include "mission/StandingRegion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "mapping/LabeledUnion.hpp"

namespace ariadne::mission {

double TurningRadius(const control::RobotFootprint& f, double margin_m) {
    const double fx = std::abs(f.offset_x_m) + 0.5 * f.length_m;
    const double fy = std::abs(f.offset_y_m) + 0.5 * f.width_m;
    return std::hypot(fx, fy) + margin_m;
}

std::vector<Eigen::Vector2d> PointsAlong(const std::vector<Eigen::Vector2d>& polyline,
                                         double step_m) {
    std::vector<Eigen::Vector2d> out;
    if (polyline.empty()) return out;
    out.push_back(polyline.front());
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const Eigen::Vector2d a = polyline[i], d = polyline[i + 1] - a;
        const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / step_m)));
        for (int k = 1; k < steps; ++k) out.push_back(a + (static_cast<double>(k) / steps) * d);
        out.push_back(polyline[i + 1]);
    }
    return out;
}

geometry::LabeledPolygon Disc(const geometry::Pose2& T_map_robot, double radius_m) {
    constexpr int kSides = 16;
    const double r = radius_m / std::cos(std::numbers::pi / kSides);
    geometry::LabeledPolygon polygon;
    for (int k = 0; k < kSides; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kSides;
        polygon.outer.vertices.push_back(
            geometry::TransformPoint(T_map_robot, Eigen::Vector2d(r * std::cos(a), r * std::sin(a))));
    }
    polygon.outer.labels.assign(kSides, geometry::EdgeLabel::kUnseen);
    return polygon;
}

geometry::LabeledPolygon TurningDisc(const control::RobotFootprint& f,
                                     const geometry::Pose2& T_map_robot, double margin_m) {
    return Disc(T_map_robot, TurningRadius(f, margin_m));
}

double NearestInBand(const geometry::PointCloud& cloud_map, const Eigen::Vector2d& centre,
                     double z_min_m, double z_max_m) {
    double nearest2 = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : cloud_map.points) {
        if (!(p.z() > z_min_m && p.z() <= z_max_m)) continue;
        nearest2 = std::min(nearest2, (p.head<2>() - centre).squaredNorm());
    }
    return std::sqrt(nearest2);
}

std::vector<geometry::LabeledPolygon> StandingRegion(const control::RobotFootprint& f,
                                                     const geometry::Pose2& T_map_robot,
                                                     double margin_m, double nearest_return_m) {
    if (nearest_return_m - margin_m >= TurningRadius(f, margin_m))
        return {TurningDisc(f, T_map_robot, margin_m)};
    std::vector<geometry::LabeledPolygon> region = {StandingFootprint(f, T_map_robot, margin_m)};
    // The 16-gon circumscribes its disc: its corners reach 2 % farther than the radius.
    const double r = (nearest_return_m - margin_m) * std::cos(std::numbers::pi / 16);
    if (r > 0.0) region.push_back(Disc(T_map_robot, r));
    return region;
}

geometry::LabeledPolygon StandingFootprint(const control::RobotFootprint& f,
                                           const geometry::Pose2& T_map_robot, double margin_m) {
    const double hx = 0.5 * f.length_m + margin_m, hy = 0.5 * f.width_m + margin_m;
    geometry::LabeledPolygon polygon;
    for (const auto& [x, y] : {std::pair{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}) {
        polygon.outer.vertices.push_back(geometry::TransformPoint(
            T_map_robot, Eigen::Vector2d(f.offset_x_m + x, f.offset_y_m + y)));
    }
    polygon.outer.labels.assign(4, geometry::EdgeLabel::kUnseen);
    return polygon;
}

void AddStandingFootprint(mapping::ScanMapResult& scan, const geometry::LabeledPolygon& footprint,
                          const mapping::UnionConfig& config) {
    for (mapping::SliceScanResult& slice : scan.slices) {
        if (!slice.polygon.valid) {
            slice.polygon.polygon = footprint;
            slice.polygon.valid = true;
            continue;
        }
        mapping::UnionResult u = mapping::LabeledUnion({slice.polygon.polygon, footprint}, config);
        if (u.polygons.size() == 1) slice.polygon.polygon = std::move(u.polygons.front());
    }
}

}  // namespace ariadne::mission
