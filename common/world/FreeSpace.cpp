#include "world/FreeSpace.hpp"

#include <algorithm>
#include <cmath>
#include <polyclipping/clipper.hpp>

#include "geometry/ConvexHull.hpp"
#include "world/Solids.hpp"
#include "world/WorldBuilder.hpp"

namespace ariadne::world {
namespace {

namespace cl = ClipperLib;
constexpr double kScale = 1e4;  // Clipper integer units per metre (0.1 mm)

cl::IntPoint ToInt(const Eigen::Vector2d& p) {
    return {static_cast<cl::cInt>(std::llround(p.x() * kScale)),
            static_cast<cl::cInt>(std::llround(p.y() * kScale))};
}

Eigen::Vector2d FromInt(const cl::IntPoint& p) {
    return {static_cast<double>(p.X) / kScale, static_cast<double>(p.Y) / kScale};
}

cl::Path ToPath(const geometry::Ring2& ring) {
    cl::Path path;
    for (const auto& p : ring) path.push_back(ToInt(p));
    return path;
}

geometry::LabeledRing ToRing(const cl::Path& path) {
    geometry::LabeledRing ring;
    for (const auto& p : path) ring.vertices.push_back(FromInt(p));
    ring.labels.assign(ring.vertices.size(), geometry::EdgeLabel::kSeen);
    return ring;
}

bool InBand(double z_min, double z_max, const FreeSpaceConfig& c) {
    return z_min <= c.z_max_m && z_max >= c.z_min_m;
}

// The part of a triangle inside the band, projected onto the plane (empty when outside).
std::vector<Eigen::Vector2d> TriangleInBand(std::vector<Eigen::Vector3d> poly,
                                            const FreeSpaceConfig& c) {
    for (const double sign : {1.0, -1.0}) {
        const double limit = sign > 0 ? c.z_min_m : -c.z_max_m;  // keep sign * z >= limit
        std::vector<Eigen::Vector3d> out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Eigen::Vector3d& p = poly[i];
            const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
            const double dp = sign * p.z() - limit, dq = sign * q.z() - limit;
            if (dp >= 0) out.push_back(p);
            if ((dp >= 0) != (dq >= 0)) out.push_back(p + (dp / (dp - dq)) * (q - p));
        }
        poly = std::move(out);
    }
    std::vector<Eigen::Vector2d> xy;
    for (const auto& p : poly) xy.push_back(p.head<2>());
    return xy;
}

void AddMeshCuts(const World& world, const WorldObject& object, const FreeSpaceConfig& c,
                 cl::Paths& areas, cl::ClipperOffset& widen) {
    const auto& m = world.mesh;
    for (std::uint32_t t = object.first_triangle; t < object.first_triangle + object.triangle_count;
         ++t) {
        const auto& tri = m.triangles[t];
        auto xy = TriangleInBand({m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]}, c);
        if (xy.empty()) continue;
        const cl::Path hull = ToPath(geometry::ConvexHull(xy));
        if (hull.empty()) continue;
        if (hull.size() >= 3) areas.push_back(hull);
        // The outline widened on both sides: vertical faces project onto lines without area.
        widen.AddPath(hull, cl::jtMiter, hull.size() >= 3 ? cl::etClosedLine : cl::etOpenSquare);
    }
}

cl::Paths ObstacleUnion(const World& world, const FreeSpaceConfig& c) {
    cl::Paths areas;
    cl::ClipperOffset widen;
    for (const auto& object : world.objects) {
        for (const auto& p : object.prisms) {
            if (InBand(p.z_min_m, p.z_max_m, c)) areas.push_back(ToPath(p.outline));
        }
        for (const auto& cyl : object.cylinders) {
            if (!InBand(cyl.z_min_m, cyl.z_max_m, c)) continue;
            const int n = CircleSegments(cyl.radius_m, kCircleMaxErrorM);
            areas.push_back(ToPath(CirclePolygon(cyl.center_xy, cyl.radius_m, n)));
        }
        if (object.surface_only) AddMeshCuts(world, object, c, areas, widen);
    }
    cl::Paths widened;
    widen.Execute(widened, 0.5 * c.mesh_thickness_m * kScale);
    areas.insert(areas.end(), widened.begin(), widened.end());
    cl::Clipper clipper;
    clipper.AddPaths(areas, cl::ptSubject, true);
    cl::Paths merged;
    clipper.Execute(cl::ctUnion, merged, cl::pftNonZero, cl::pftNonZero);
    return merged;
}

// Every outer ring of the tree with its direct holes.
std::vector<geometry::LabeledPolygon> Components(const cl::PolyTree& tree) {
    std::vector<geometry::LabeledPolygon> out;
    for (const cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
        if (node->IsHole()) continue;
        geometry::LabeledPolygon polygon;
        polygon.outer = ToRing(node->Contour);
        for (const cl::PolyNode* hole : node->Childs)
            polygon.holes.push_back(ToRing(hole->Contour));
        out.push_back(std::move(polygon));
    }
    return out;
}

cl::Path Frame(const cl::Paths& obstacles, double margin_m) {
    cl::cInt x0 = cl::hiRange, y0 = cl::hiRange, x1 = -cl::hiRange, y1 = -cl::hiRange;
    for (const auto& path : obstacles) {
        for (const auto& p : path) {
            x0 = std::min(x0, p.X);
            y0 = std::min(y0, p.Y);
            x1 = std::max(x1, p.X);
            y1 = std::max(y1, p.Y);
        }
    }
    const auto m = static_cast<cl::cInt>(std::llround(margin_m * kScale));
    return {{x0 - m, y0 - m}, {x1 + m, y0 - m}, {x1 + m, y1 + m}, {x0 - m, y1 + m}};
}

bool TouchesFrame(const geometry::LabeledPolygon& p, const cl::Path& frame) {
    const Eigen::Vector2d lo = FromInt(frame[0]);
    const Eigen::Vector2d hi = FromInt(frame[2]);
    return std::any_of(p.outer.vertices.begin(), p.outer.vertices.end(), [&](const auto& v) {
        return std::abs(v.x() - lo.x()) < 1e-6 || std::abs(v.y() - lo.y()) < 1e-6 ||
               std::abs(v.x() - hi.x()) < 1e-6 || std::abs(v.y() - hi.y()) < 1e-6;
    });
}

std::vector<geometry::LabeledPolygon> Select(std::vector<geometry::LabeledPolygon> components,
                                             const cl::Path& frame, const World& world,
                                             const FreeSpaceConfig& c, std::string& error) {
    if (c.region == FreeRegion::kAll) return components;
    std::vector<geometry::LabeledPolygon> kept;
    const Eigen::Vector2d seed = c.seed_xy.value_or(world.robot_start.Translation());
    for (auto& p : components) {
        const bool keep = c.region == FreeRegion::kAllEnclosed ? !TouchesFrame(p, frame)
                                                               : geometry::PointInPolygon(p, seed);
        if (keep) kept.push_back(std::move(p));
    }
    if (kept.empty()) {
        error = c.region == FreeRegion::kReachable ? "the seed lies inside an obstacle of the cut"
                                                   : "no free region is enclosed by obstacles";
    }
    return kept;
}

}  // namespace

std::vector<std::string> Validate(const FreeSpaceConfig& c) {
    std::vector<std::string> errors;
    if (!(std::isfinite(c.z_min_m) && std::isfinite(c.z_max_m) && c.z_min_m <= c.z_max_m)) {
        errors.push_back("z_min_m must be finite and not above z_max_m");
    }
    if (!(c.mesh_thickness_m > 0.0)) errors.push_back("mesh_thickness_m must be positive");
    if (!(c.margin_m > 0.0)) errors.push_back("margin_m must be positive");
    return errors;
}

FreeSpaceResult ComputeFreeSpace(const World& world, const FreeSpaceConfig& config) {
    FreeSpaceResult result;
    try {
        const cl::Paths obstacles = ObstacleUnion(world, config);
        cl::PolyTree obstacle_tree;
        {
            cl::Clipper clipper;
            clipper.AddPaths(obstacles, cl::ptSubject, true);
            clipper.Execute(cl::ctUnion, obstacle_tree, cl::pftNonZero, cl::pftNonZero);
        }
        result.obstacles = Components(obstacle_tree);
        if (obstacles.empty()) {
            result.error = "no obstacle reaches into the band: the free space is unbounded";
            return result;
        }
        const cl::Path frame = Frame(obstacles, config.margin_m);
        cl::Clipper clipper;
        clipper.AddPath(frame, cl::ptSubject, true);
        clipper.AddPaths(obstacles, cl::ptClip, true);
        cl::PolyTree free_tree;
        clipper.Execute(cl::ctDifference, free_tree, cl::pftNonZero, cl::pftNonZero);
        result.free = Select(Components(free_tree), frame, world, config, result.error);
        for (const auto& p : result.free) result.free_area_m2 += geometry::Area(p);
    } catch (const std::exception& e) {
        result = {};
        result.error = std::string("cannot cut the world: ") + e.what();
    }
    return result;
}

}  // namespace ariadne::world
