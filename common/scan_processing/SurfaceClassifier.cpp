#include "scan_processing/SurfaceClassifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "geometry/Angles.hpp"
#include "scan_processing/UnionFind.hpp"

namespace ariadne::scan_processing {
namespace {

// Two vertical surfaces on one vertical plane. Only the horizontal parts of the normals count:
// wall candidates are vertical by definition, and on real scans the normals of a wall's pieces
// tilt by a few degrees each way (nodding calibration), which must not keep them apart.
bool Coplanar(const Surface& a, const Surface& b, const ClassificationConfig& c) {
    const Eigen::Vector2d na = a.normal.head<2>().normalized(),
                          nb = b.normal.head<2>().normalized();
    const Eigen::Vector2d d = (b.centroid_m - a.centroid_m).head<2>();
    return na.dot(nb) >= std::cos(geometry::DegToRad(c.coplanar_angle_deg)) &&
           std::abs(na.dot(d)) <= c.coplanar_distance_m &&
           std::abs(nb.dot(d)) <= c.coplanar_distance_m;
}

// Plane and extent of a group of coplanar vertical surfaces.
WallGroup DescribeGroup(const std::vector<Surface>& surfaces, std::vector<int> members) {
    WallGroup g;
    g.surfaces = std::move(members);
    geometry::PointMoments joined;
    for (int i : g.surfaces) joined.Add(surfaces[static_cast<std::size_t>(i)].moments);
    const PlaneFit fit = FitPlane(joined);
    const Eigen::Vector3d reference = surfaces[static_cast<std::size_t>(g.surfaces.front())].normal;
    Eigen::Vector3d n = fit.normal.dot(reference) < 0.0 ? Eigen::Vector3d(-fit.normal) : fit.normal;
    n.z() = 0.0;  // a wall candidate is vertical: keep its plane exactly so in the level frame
    g.normal = n.norm() > 1e-9 ? n.normalized()
                               : Eigen::Vector3d(reference.x(), reference.y(), 0.0).normalized();
    g.origin_m = fit.centroid;
    g.offset_m = g.normal.dot(g.origin_m);
    g.axis = Eigen::Vector3d::UnitZ().cross(g.normal).normalized();
    g.u_min_m = g.z_min_m = std::numeric_limits<double>::infinity();
    g.u_max_m = g.z_max_m = -std::numeric_limits<double>::infinity();
    for (int i : g.surfaces) {
        g.last_slice = std::max(g.last_slice, surfaces[static_cast<std::size_t>(i)].last_slice);
        for (const Eigen::Vector3d& v : surfaces[static_cast<std::size_t>(i)].outline) {
            const double u = (v - g.origin_m).dot(g.axis);
            g.u_min_m = std::min(g.u_min_m, u);
            g.u_max_m = std::max(g.u_max_m, u);
            g.z_min_m = std::min(g.z_min_m, v.z());
            g.z_max_m = std::max(g.z_max_m, v.z());
        }
    }
    return g;
}

}  // namespace

double FieldOfViewGapAbove(const WallGroup& g, const FieldOfViewTop& fov) {
    // The fan's top meets a vertical plane along a straight line, so over the extent it is
    // highest at one of the two ends.
    double top = -std::numeric_limits<double>::infinity();
    for (double u : {g.u_min_m, g.u_max_m})
        top = std::max(top, FieldOfViewTopZ(fov, (g.origin_m + u * g.axis).head<2>()));
    return top - g.z_max_m;
}

void ApplyWallRules(WallGroup& g, const ClassificationResult& r, const FieldOfViewTop& fov,
                    const ClassificationConfig& c) {
    if (g.Length() < c.wall_min_width_m) {
        // A pillar up to the ceiling is an obstacle, not a wall: the facets its curved surface
        // yields are far shorter than a wall (a flat face of a square pillar is short too).
        g.reason = "too narrow for a wall";
    } else if (r.ceiling_found && g.z_max_m >= r.ceiling_z_m - c.wall_ceiling_gap_m &&
               g.Height() >= c.wall_min_height_m) {
        g.is_wall = true;
        g.reason = "reaches the ceiling";
    } else if (g.z_max_m >= c.wall_min_top_m && g.Height() >= c.wall_min_height_tall_m) {
        g.is_wall = true;
        g.reason = "taller than furniture";
    } else if (g.Length() >= c.wall_min_length_m && g.z_max_m >= c.wall_long_min_top_m &&
               (!r.ceiling_found || g.z_max_m >= r.ceiling_z_m - c.wall_long_ceiling_gap_m)) {
        // Under a seen ceiling, a long shelf row far below it is furniture (it must get a box);
        // a wall whose top is hidden (cupboards, the field of view) still comes close to it.
        g.is_wall = true;
        g.reason = "long and high";
    } else if (g.last_slice >= fov.slices - c.fov_top_slices &&
               g.z_max_m >= c.wall_fov_min_top_m && g.Height() >= c.wall_min_height_tall_m &&
               FieldOfViewGapAbove(g, fov) <= c.wall_fov_top_gap_m) {
        // Reaching the last slices is not enough: beside the scanner the sideways rays of every
        // slice hit a cupboard low down. A wall is cut off where the fan's top meets it; where
        // the fan reached well above the top of what it saw (a shelf's top edge, the wall
        // behind it above), the surface ends there.
        g.is_wall = true;
        g.reason = "continues above the field of view";
    } else {
        g.reason = "too small for a wall";
    }
}

std::optional<WallGroup> VerticalPlaneGroup(const std::vector<Eigen::Vector3d>& points,
                                            int last_slice, double max_rms_m,
                                            const ClassificationConfig& c) {
    geometry::PointMoments moments;
    for (const auto& p : points) moments.Add(p);
    const PlaneFit fit = FitPlane(moments);
    if (!fit.valid || fit.rms_m > max_rms_m ||
        std::abs(fit.normal.z()) > std::sin(geometry::DegToRad(c.vertical_tolerance_deg))) {
        return std::nullopt;
    }
    WallGroup g;
    g.normal = Eigen::Vector3d(fit.normal.x(), fit.normal.y(), 0.0).normalized();
    g.origin_m = fit.centroid;
    g.offset_m = g.normal.dot(g.origin_m);
    g.axis = Eigen::Vector3d::UnitZ().cross(g.normal).normalized();
    g.last_slice = last_slice;
    g.u_min_m = g.z_min_m = std::numeric_limits<double>::infinity();
    g.u_max_m = g.z_max_m = -std::numeric_limits<double>::infinity();
    for (const auto& p : points) {
        const double u = (p - g.origin_m).dot(g.axis);
        g.u_min_m = std::min(g.u_min_m, u);
        g.u_max_m = std::max(g.u_max_m, u);
        g.z_min_m = std::min(g.z_min_m, p.z());
        g.z_max_m = std::max(g.z_max_m, p.z());
    }
    return g;
}

namespace {

void ClassifyHorizontal(std::vector<Surface>& surfaces, const ClassificationConfig& c,
                        ClassificationResult& result) {
    int best_ceiling_points = 0;
    for (Surface& s : surfaces) {
        s.surface_class = SurfaceClass::kOther;
        s.wall_group = -1;
        if (!IsHorizontal(s, c.horizontal_tolerance_deg)) continue;
        if (s.normal.z() > 0.0 && std::abs(s.centroid_m.z()) <= c.floor_max_abs_z_m) {
            s.surface_class = SurfaceClass::kFloor;
        } else if (s.normal.z() < 0.0 && s.centroid_m.z() >= c.ceiling_min_z_m) {
            s.surface_class = SurfaceClass::kCeiling;
            if (s.num_points > best_ceiling_points) {
                best_ceiling_points = s.num_points;
                result.ceiling_found = true;
                result.ceiling_z_m = s.centroid_m.z();
            }
        }
    }
}

}  // namespace

namespace {

// Coplanar vertical surfaces, grouped (union-find over pairs): a wall seen in pieces is judged
// as one. Returns the members of every group.
std::vector<std::vector<int>> GroupCoplanarVertical(const std::vector<Surface>& surfaces,
                                                    const ClassificationConfig& config) {
    std::vector<int> vertical;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        if (IsVertical(surfaces[i], config.vertical_tolerance_deg))
            vertical.push_back(static_cast<int>(i));
    }
    std::vector<int> parent(surfaces.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t a = 0; a < vertical.size(); ++a) {
        for (std::size_t b = a + 1; b < vertical.size(); ++b) {
            const int i = vertical[a], j = vertical[b];
            if (Coplanar(surfaces[static_cast<std::size_t>(i)],
                         surfaces[static_cast<std::size_t>(j)], config)) {
                Unite(parent, i, j);
            }
        }
    }
    std::vector<int> group_of_root(surfaces.size(), -1);
    std::vector<std::vector<int>> members;
    for (int i : vertical) {
        auto& group = group_of_root[static_cast<std::size_t>(FindRoot(parent, i))];
        if (group < 0) {
            group = static_cast<int>(members.size());
            members.emplace_back();
        }
        members[static_cast<std::size_t>(group)].push_back(i);
    }
    return members;
}

}  // namespace

ClassificationResult ClassifySurfaces(std::vector<Surface>& surfaces, const FieldOfViewTop& fov,
                                      const ClassificationConfig& config) {
    ClassificationResult result;
    ClassifyHorizontal(surfaces, config, result);
    if (!result.ceiling_found && std::isfinite(config.assumed_ceiling_z_m)) {
        result.ceiling_found = true;
        result.ceiling_assumed = true;
        result.ceiling_z_m = config.assumed_ceiling_z_m;
    }
    for (auto& members : GroupCoplanarVertical(surfaces, config)) {
        WallGroup group = DescribeGroup(surfaces, std::move(members));
        ApplyWallRules(group, result, fov, config);
        const int id = static_cast<int>(result.groups.size());
        for (int i : group.surfaces) {
            Surface& s = surfaces[static_cast<std::size_t>(i)];
            s.wall_group = id;
            if (group.is_wall) s.surface_class = SurfaceClass::kWall;
        }
        result.groups.push_back(std::move(group));
    }
    return result;
}

}  // namespace ariadne::scan_processing
