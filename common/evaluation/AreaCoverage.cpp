#include "evaluation/AreaCoverage.hpp"

#include <algorithm>
#include <cmath>
#include <polyclipping/clipper.hpp>

#include "world/FreeSpace.hpp"

namespace ariadne::evaluation {

namespace {

namespace cl = ClipperLib;

constexpr double kScale = 1e4;  // 0.1 mm grid, as world::ComputeFreeSpace

cl::Path ToPath(const geometry::Ring2& ring) {
    cl::Path path;
    path.reserve(ring.size());
    for (const Eigen::Vector2d& p : ring) {
        path.push_back({static_cast<cl::cInt>(std::llround(p.x() * kScale)),
                        static_cast<cl::cInt>(std::llround(p.y() * kScale))});
    }
    return path;
}

cl::Paths ToPaths(const std::vector<geometry::LabeledPolygon>& polygons) {
    cl::Paths paths;
    for (const geometry::LabeledPolygon& p : polygons) {
        paths.push_back(ToPath(p.outer.vertices));
        for (const geometry::LabeledRing& hole : p.holes) paths.push_back(ToPath(hole.vertices));
    }
    return paths;
}

// Net area of Clipper's output (outer rings positive, holes negative), m^2.
double NetArea(const cl::Paths& paths) {
    double area = 0.0;
    for (const cl::Path& p : paths) area += cl::Area(p);
    return area / (kScale * kScale);
}

}  // namespace

double IntersectionArea(const std::vector<geometry::LabeledPolygon>& a,
                        const std::vector<geometry::LabeledPolygon>& b) {
    cl::Clipper clipper;
    clipper.AddPaths(ToPaths(a), cl::ptSubject, true);
    clipper.AddPaths(ToPaths(b), cl::ptClip, true);
    cl::Paths result;
    clipper.Execute(cl::ctIntersection, result, cl::pftEvenOdd, cl::pftEvenOdd);
    return NetArea(result);
}

AreaCoverageResult EvaluateAreaCoverage(const world::World& world, const mapping::SliceMap& map,
                                        const AreaConfig& config) {
    AreaCoverageResult r;
    r.height_m = map.spec.height_m;
    r.half_thickness_m = map.spec.half_thickness_m;
    world::FreeSpaceConfig cut;
    cut.z_min_m = map.spec.height_m - map.spec.half_thickness_m;
    cut.z_max_m = map.spec.height_m + map.spec.half_thickness_m;
    cut.region = world::FreeRegion::kReachable;
    if (!std::isnan(config.seed_x_m))
        cut.seed_xy = Eigen::Vector2d(config.seed_x_m, config.seed_y_m);
    cut.mesh_thickness_m = config.mesh_thickness_m;
    world::FreeSpaceResult truth = world::ComputeFreeSpace(world, cut);
    if (!truth.error.empty()) {
        r.error = "true free space at " + std::to_string(r.height_m) + " m: " + truth.error;
        return r;
    }
    r.true_free_m2 = truth.free_area_m2;
    for (const geometry::LabeledPolygon& p : map.polygons) r.map_m2 += geometry::Area(p);
    r.covered_m2 = IntersectionArea(map.polygons, truth.free);
    r.false_free_m2 = IntersectionArea(map.polygons, truth.obstacles);
    r.map_unreachable_m2 = std::max(0.0, r.map_m2 - r.covered_m2 - r.false_free_m2);
    r.coverage = r.true_free_m2 > 0.0 ? r.covered_m2 / r.true_free_m2 : 0.0;
    r.false_free_share = r.map_m2 > 0.0 ? r.false_free_m2 / r.map_m2 : 0.0;
    r.reachable_free = std::move(truth.free);
    return r;
}

}  // namespace ariadne::evaluation
