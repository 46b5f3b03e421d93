#include "evaluation/SurfaceCoverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "laser_sim/ParallelFor.hpp"
#include "registration/KdTree.hpp"

namespace ariadne::evaluation {

namespace {

constexpr std::size_t kNearestFirst = 16;  // viewpoints tried before all others
constexpr std::size_t kChunk = 2048;       // samples per parallel task

// What VisibleFrom needs about one sample.
struct Target {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
    bool two_sided;
};

bool VisibleFrom(const laser_sim::RayCaster& caster, const Target& t, const Eigen::Vector3d& v,
                 const SurfaceConfig& c, double sin_min, double sin_max) {
    const Eigen::Vector3d d = t.point - v;
    const double distance = d.norm();
    if (!(distance > c.occlusion_tolerance_m) || distance > c.max_range_m) return false;
    if (!t.two_sided && t.normal.dot(-d) <= 0.0) return false;  // the back of the face
    const double sin_elevation = d.z() / distance;
    if (sin_elevation < sin_min || sin_elevation > sin_max) return false;
    return !caster.Cast(v, d / distance, distance - c.occlusion_tolerance_m).Hit();
}

bool Visible(const laser_sim::RayCaster& caster, const registration::KdTree& tree,
             const std::vector<Eigen::Vector3d>& viewpoints, const Target& t,
             const SurfaceConfig& c, double sin_min, double sin_max) {
    std::vector<std::uint32_t> nearest;
    std::vector<float> distances2;
    tree.FindKnn(t.point, kNearestFirst, nearest, distances2, c.max_range_m * c.max_range_m);
    for (std::uint32_t i : nearest) {
        if (VisibleFrom(caster, t, viewpoints[i], c, sin_min, sin_max)) return true;
    }
    if (nearest.size() < kNearestFirst) return false;  // no other viewpoint is in range
    for (std::size_t i = 0; i < viewpoints.size(); ++i) {
        if (std::find(nearest.begin(), nearest.end(), i) != nearest.end()) continue;
        if (VisibleFrom(caster, t, viewpoints[i], c, sin_min, sin_max)) return true;
    }
    return false;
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
    const registration::KdTree tree(viewpoints);
    const double sin_min = std::sin(geometry::DegToRad(c.min_elevation_deg));
    const double sin_max = std::sin(geometry::DegToRad(c.max_elevation_deg));
    const int chunks = static_cast<int>((samples.size() + kChunk - 1) / kChunk);
    laser_sim::ParallelFor(chunks, c.threads, [&](int chunk) {
        const std::size_t end = std::min(samples.size(), (chunk + 1) * kChunk);
        for (std::size_t i = chunk * kChunk; i < end; ++i) {
            const world::WorldObject& object = world.objects[samples.object_index[i]];
            const Target t{samples.points[i], samples.normals[i], object.surface_only};
            visible[i] = Visible(caster, tree, viewpoints, t, c, sin_min, sin_max) ? 1 : 0;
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
