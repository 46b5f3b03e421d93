#include "evaluation/SurfaceCoverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "evaluation/ViewpointGrid.hpp"
#include "geometry/Angles.hpp"
#include "laser_sim/ParallelFor.hpp"
#include "registration/KdTree.hpp"

namespace ariadne::evaluation {

namespace {

constexpr std::size_t kChunk = 2048;  // samples per parallel task

// What the visibility test needs about one sample.
struct Target {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
    bool two_sided;
};

// The viewing constraints of the scanner, precomputed.
struct Limits {
    double sin_min = 0.0;  ///< sine of the lowest elevation
    double sin_max = 0.0;  ///< sine of the highest elevation
    double tan_min = 0.0;  ///< tangent of -lowest elevation (looking down), inf at 90 deg
    double tan_max = 0.0;  ///< tangent of the highest elevation, inf at 90 deg
};

// Range, face side and elevation of viewpoint v for the sample (no ray).
bool InView(const Target& t, const Eigen::Vector3d& v, const SurfaceConfig& c, const Limits& l,
            double* distance) {
    const Eigen::Vector3d d = t.point - v;
    *distance = d.norm();
    if (!(*distance > c.occlusion_tolerance_m) || *distance > c.max_range_m) return false;
    if (!t.two_sided && t.normal.dot(-d) <= 0.0) return false;  // the back of the face
    const double sin_elevation = d.z() / *distance;
    return sin_elevation >= l.sin_min && sin_elevation <= l.sin_max;
}

// Viewpoints are visited ring by ring from the nearest horizontal distance the elevation limits
// allow; at most max_rays_per_sample rays are cast (the nearest candidates in view).
bool Visible(const laser_sim::RayCaster& caster, const ViewpointGrid& grid, const Target& t,
             const SurfaceConfig& c, const Limits& l, double viewpoint_z) {
    if (!t.two_sided && !grid.AnyInFront(t.point, t.normal)) return false;
    const double dz = t.point.z() - viewpoint_z;
    const double tan_limit = dz >= 0.0 ? l.tan_max : l.tan_min;
    const double min_h = std::isinf(tan_limit) ? 0.0 : std::abs(dz) / tan_limit;
    const double max_h2 = c.max_range_m * c.max_range_m - dz * dz;
    if (max_h2 < 0.0) return false;
    int rays = 0;
    bool visible = false;
    grid.VisitRings(t.point.head<2>(), min_h, std::sqrt(max_h2), [&](const Eigen::Vector3d& v) {
        double distance = 0.0;
        if (!InView(t, v, c, l, &distance)) return false;
        const Eigen::Vector3d direction = (t.point - v) / distance;
        visible = !caster.Cast(v, direction, distance - c.occlusion_tolerance_m).Hit();
        return visible || ++rays >= c.max_rays_per_sample;
    });
    return visible;
}

bool InsideAny(const std::vector<geometry::LabeledPolygon>& polygons, const Eigen::Vector2d& p) {
    return std::any_of(polygons.begin(), polygons.end(),
                       [&](const auto& polygon) { return geometry::PointInPolygon(polygon, p); });
}

// 1 for each visible sample with a cloud point within covered_distance_m.
std::vector<std::uint8_t> CoveredSamples(const world::SurfaceSamples& samples,
                                         const std::vector<std::uint8_t>& visible,
                                         const std::vector<Eigen::Vector3d>& cloud_world,
                                         const SurfaceConfig& c) {
    std::vector<std::uint8_t> covered(samples.size(), 0);
    if (cloud_world.empty()) return covered;
    const registration::KdTree cloud(cloud_world);
    const double near2 = c.covered_distance_m * c.covered_distance_m;
    const int chunks = static_cast<int>((samples.size() + kChunk - 1) / kChunk);
    laser_sim::ParallelFor(chunks, c.threads, [&](int chunk) {
        const std::size_t end = std::min(samples.size(), (chunk + 1) * kChunk);
        for (std::size_t i = chunk * kChunk; i < end; ++i) {
            covered[i] = visible[i] && cloud.FindNearestWithin(samples.points[i], near2).index >= 0;
        }
    });
    return covered;
}

}  // namespace

std::vector<Eigen::Vector3d> PlaceViewpoints(const world::CollisionChecker& checker,
                                             const std::vector<geometry::LabeledPolygon>& free,
                                             const SurfaceConfig& c) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const auto& polygon : free) {
        for (const Eigen::Vector2d& v : polygon.outer.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    std::vector<Eigen::Vector3d> viewpoints;
    if (free.empty()) return viewpoints;
    const double s = c.viewpoint_spacing_m;
    const int cols = static_cast<int>(std::ceil((hi.x() - lo.x()) / s));
    const int rows = static_cast<int>(std::ceil((hi.y() - lo.y()) / s));
    geometry::OrientedBox body;
    body.half_extent = Eigen::Vector2d::Constant(c.viewpoint_clearance_m);
    body.z_min_m = 0.0;
    body.z_max_m = c.scanner_height_m;
    for (int r = 0; r < rows; ++r) {
        for (int col = 0; col < cols; ++col) {
            const Eigen::Vector2d p = lo + s * Eigen::Vector2d(col + 0.5, r + 0.5);
            if (!InsideAny(free, p)) continue;
            body.center_xy = p;
            if (c.viewpoint_clearance_m > 0.0 && checker.Check(body).collides) continue;
            viewpoints.emplace_back(p.x(), p.y(), c.scanner_height_m);
        }
    }
    return viewpoints;
}

std::vector<std::uint8_t> VisibleSamples(const world::World& world,
                                         const laser_sim::RayCaster& caster,
                                         const world::SurfaceSamples& samples,
                                         const std::vector<Eigen::Vector3d>& viewpoints,
                                         const SurfaceConfig& c) {
    std::vector<std::uint8_t> visible(samples.size(), 0);
    if (viewpoints.empty() || samples.size() == 0) return visible;
    const ViewpointGrid grid(viewpoints, std::max(c.viewpoint_spacing_m, 0.25));
    const auto tan_of = [](double deg) {
        return deg >= 90.0 ? std::numeric_limits<double>::infinity()
                           : std::tan(geometry::DegToRad(deg));
    };
    const Limits limits{std::sin(geometry::DegToRad(c.min_elevation_deg)),
                        std::sin(geometry::DegToRad(c.max_elevation_deg)),
                        tan_of(-c.min_elevation_deg), tan_of(c.max_elevation_deg)};
    const double viewpoint_z = viewpoints.front().z();
    const int chunks = static_cast<int>((samples.size() + kChunk - 1) / kChunk);
    laser_sim::ParallelFor(chunks, c.threads, [&](int chunk) {
        const std::size_t end = std::min(samples.size(), (chunk + 1) * kChunk);
        for (std::size_t i = chunk * kChunk; i < end; ++i) {
            const world::WorldObject& object = world.objects[samples.object_index[i]];
            const Target t{samples.points[i], samples.normals[i], object.surface_only};
            visible[i] = Visible(caster, grid, t, c, limits, viewpoint_z) ? 1 : 0;
        }
    });
    return visible;
}

SurfaceCoverageResult EvaluateSurfaceCoverage(const world::World& world,
                                              const std::vector<geometry::LabeledPolygon>& free,
                                              const std::vector<Eigen::Vector3d>& cloud_world,
                                              const SurfaceConfig& c) {
    SurfaceCoverageResult r;
    r.sample_spacing_m = c.sample_spacing_m;
    r.cloud_points = cloud_world.size();
    std::string error;
    const auto caster = laser_sim::RayCaster::Create(world, &error);
    if (!caster) {
        r.error = "ray caster: " + error;
        return r;
    }
    const world::CollisionChecker checker(world);
    const std::vector<Eigen::Vector3d> viewpoints = PlaceViewpoints(checker, free, c);
    r.viewpoints = viewpoints.size();
    if (viewpoints.empty()) {
        r.error = "no viewpoint fits into the reachable free space";
        return r;
    }
    world::SurfaceSamplingConfig sampling;
    sampling.spacing_m = c.sample_spacing_m;
    sampling.seed = c.seed;
    const world::SurfaceSamples samples = world::SampleSurfaces(world, sampling);
    if (!samples.error.empty()) {
        r.error = "surface samples: " + samples.error;
        return r;
    }
    r.samples = samples.size();
    const std::vector<std::uint8_t> visible =
        VisibleSamples(world, *caster, samples, viewpoints, c);
    const std::vector<std::uint8_t> covered = CoveredSamples(samples, visible, cloud_world, c);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        r.visible_samples += visible[i];
        r.covered_samples += covered[i];
    }
    const double cell = c.sample_spacing_m * c.sample_spacing_m;
    r.visible_m2 = static_cast<double>(r.visible_samples) * cell;
    r.covered_m2 = static_cast<double>(r.covered_samples) * cell;
    r.coverage = r.visible_samples > 0 ? static_cast<double>(r.covered_samples) /
                                             static_cast<double>(r.visible_samples)
                                       : 0.0;
    return r;
}

}  // namespace ariadne::evaluation
