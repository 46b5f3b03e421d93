#include "scan_processing/ObjectExtent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "scan_processing/BoxFitting.hpp"
#include "scan_processing/UnionFind.hpp"

namespace ariadne::scan_processing {
namespace {

std::uint64_t CellKey(const Eigen::Vector2d& xy, double cell_m) {
    const auto ix = static_cast<std::int64_t>(std::floor(xy.x() / cell_m));
    const auto iy = static_cast<std::int64_t>(std::floor(xy.y() / cell_m));
    return (static_cast<std::uint64_t>(ix) << 32) ^
           (static_cast<std::uint64_t>(iy) & 0xffffffffULL);
}

// Footprint raster cells a cluster touches: its returns and its shadow extensions.
std::vector<std::uint64_t> RasterCells(const Cluster& cluster, double cell_m) {
    std::vector<std::uint64_t> keys;
    keys.reserve(cluster.footprint.size());
    for (const auto& xy : cluster.returns_xy) keys.push_back(CellKey(xy, cell_m));
    for (const auto& xy : cluster.footprint) keys.push_back(CellKey(xy, cell_m));
    for (const auto& [a, b] : cluster.shadows) {
        const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.5 * cell_m)));
        for (int k = 1; k < steps; ++k)
            keys.push_back(CellKey(a + (b - a) * (k / static_cast<double>(steps)), cell_m));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
}

// Where the neighbouring ray (origin, dir) meets the extension of the line through the cell,
// or nothing when they are parallel or meet behind the origin.
std::optional<Eigen::Vector3d> RayMeetsLine(const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& dir, const SliceLine& line) {
    const Eigen::Vector3d u = (line.end - line.start).normalized();
    const Eigen::Vector3d w = origin - line.start;
    const double b = dir.dot(u), denom = 1.0 - b * b;
    if (denom < 1e-6) return std::nullopt;
    const double t = (b * u.dot(w) - dir.dot(w)) / denom;
    if (t <= 0.0) return std::nullopt;
    return origin + t * dir;
}

// The footprint point bounding the object beside a boundary cell. The neighbouring ray passed
// the object, so its edge lies before that ray: on a line, where the line's extension meets the
// ray (far beyond the same range at grazing incidence); off lines, where the surface runs is
// unknown, so anywhere in the wedge up to the ray's farther hit. At least one ray spacing (the
// ray at the cell's range), at most max_edge_extension_m beyond the cell.
Eigen::Vector2d BesideEdge(const Eigen::Vector3d& point, double range,
                           const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                           const Eigen::Vector3d& hit, double hit_range, int line,
                           const SegmentationInput& in, const SegmentationConfig& c) {
    const Eigen::Vector3d same_range = origin + range * dir;
    const Eigen::Vector2d spacing = same_range.head<2>() - point.head<2>();
    std::optional<Eigen::Vector3d> bound;
    if (line >= 0) {
        bound = RayMeetsLine(origin, dir, in.lines[static_cast<std::size_t>(line)]);
        if (bound && (*bound - origin).norm() > hit_range) bound.reset();  // occluded before
    } else if (std::isfinite(hit_range) && hit_range > range) {
        bound = hit;
    }
    if (!bound) return same_range.head<2>();
    Eigen::Vector2d reach = bound->head<2>() - point.head<2>();
    if (reach.norm() > c.max_edge_extension_m) reach *= c.max_edge_extension_m / reach.norm();
    return point.head<2>() + (reach.norm() > spacing.norm() ? reach : spacing);
}

// A top cell whose shadow is longer than the cap: the top may run on unseen along its own ray
// and along the rays beside it in its slice that are not part of the cluster (they pass the
// cell at its height, and further on below or above a thin top: slices 0.47 deg apart are
// 6.6 cm apart 8 m away and can pass under and over a 4 cm top), for the shadow's full length.
void AddOpenShadows(Cluster& cluster, std::uint32_t cell, const Eigen::Vector3d& point,
                    double range, double length, std::vector<int>& parent,
                    const SegmentationInput& in) {
    const int rays = in.rays.PointsPerSlice();
    const int s = static_cast<int>(cell) / rays, p = static_cast<int>(cell) % rays;
    const Eigen::Vector3d origin = in.T_level_robot * in.rays.Origin(s);
    for (int np : {p, p - 1, p + 1}) {
        if (np < 0 || np >= rays) continue;
        const int n = s * rays + np;
        if (np != p && parent[static_cast<std::size_t>(n)] >= 0 &&
            FindRoot(parent, n) == cluster.label)
            continue;
        const Eigen::Vector3d dir = in.T_level_robot.linear() * in.rays.Direction(s, np);
        const Eigen::Vector2d from = (origin + range * dir).head<2>();
        const Eigen::Vector2d along = dir.head<2>().normalized();
        cluster.open_shadows.push_back({from, from + length * along, point.z()});
    }
}

void ExtendCell(Cluster& cluster, std::uint32_t cell, std::vector<int>& parent,
                const std::vector<Eigen::Vector3d>& pts, const SegmentationInput& in,
                const SegmentationConfig& c) {
    const int rays = in.rays.PointsPerSlice();
    const int s = static_cast<int>(cell) / rays, p = static_cast<int>(cell) % rays;
    const Eigen::Vector3d& point = pts[cell];
    const double range = (point - in.T_level_robot * in.rays.Origin(s)).norm();
    constexpr int kNeighbours[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
    for (const auto& o : kNeighbours) {
        const int ns = s + o[0], np = p + o[1];
        if (ns < 0 || ns >= in.rays.Slices() || np < 0 || np >= rays) continue;
        const int n = ns * rays + np;
        if (parent[static_cast<std::size_t>(n)] >= 0 && FindRoot(parent, n) == cluster.label)
            continue;
        const Eigen::Vector3d origin = in.T_level_robot * in.rays.Origin(ns);
        const Eigen::Vector3d dir = in.T_level_robot.linear() * in.rays.Direction(ns, np);
        const Eigen::Vector3f& hit = in.cell_points_robot[static_cast<std::size_t>(n)];
        const double hit_range = hit.allFinite() ? (hit.cast<double>() - in.rays.Origin(ns)).norm()
                                                 : std::numeric_limits<double>::infinity();
        const Eigen::Vector3d beside = origin + range * dir;
        if (o[0] == 0) {
            // The unseen edge lies in the wedge between the two rays: its near corner (the
            // neighbouring ray at the cell's range) and its far end both bound the footprint.
            const Eigen::Vector3d hit_level = in.T_level_robot * hit.cast<double>();
            cluster.footprint.push_back(beside.head<2>());
            cluster.footprint.push_back(BesideEdge(point, range, origin, dir, hit_level, hit_range,
                                                   in.cell_line[cell], in, c));
            continue;
        }
        cluster.footprint.push_back(beside.head<2>());
        cluster.z_top_m = std::max(cluster.z_top_m, beside.z());
        cluster.z_bottom_m = std::min(cluster.z_bottom_m, beside.z());
        if (dir.z() >= 0.0 || beside.z() <= point.z()) continue;
        // Shadow behind a top seen from above: the neighbouring ray passes over the object and
        // reaches the top's height again only at t_down, or it hits something before that.
        const double t_down = (point.z() - origin.z()) / dir.z();
        if (hit_range <= range) continue;  // an occluder in front: this ray says nothing here
        Eigen::Vector2d reach =
            (origin + std::min(t_down, hit_range) * dir).head<2>() - point.head<2>();
        if (reach.norm() > c.max_shadow_extension_m) {
            AddOpenShadows(cluster, cell, point, range, reach.norm(), parent, in);
            reach *= c.max_shadow_extension_m / reach.norm();
        }
        cluster.shadows.emplace_back(point.head<2>(), point.head<2>() + reach);
        cluster.footprint.push_back(point.head<2>() + reach);
    }
}

}  // namespace

std::vector<Cluster> CollectClusters(std::vector<int>& parent,
                                     const std::vector<Eigen::Vector3d>& pts,
                                     const SegmentationInput& in, const SegmentationConfig& c,
                                     SegmentationStats& stats) {
    std::unordered_map<int, std::size_t> index_of_root;
    std::vector<Cluster> all;
    const int rays = in.rays.PointsPerSlice();
    for (std::size_t i = 0; i < parent.size(); ++i) {
        if (parent[i] < 0) continue;
        const int root = FindRoot(parent, static_cast<int>(i));
        auto [it, inserted] = index_of_root.try_emplace(root, all.size());
        if (inserted) {
            Cluster cluster;
            cluster.label = root;
            cluster.z_min_m = std::numeric_limits<double>::infinity();
            cluster.z_max_m = -std::numeric_limits<double>::infinity();
            all.push_back(std::move(cluster));
        }
        Cluster& cluster = all[it->second];
        cluster.cells.push_back(static_cast<std::uint32_t>(i));
        cluster.z_min_m = std::min(cluster.z_min_m, pts[i].z());
        cluster.z_max_m = std::max(cluster.z_max_m, pts[i].z());
        const Eigen::Vector3d origin =
            in.T_level_robot * in.rays.Origin(static_cast<int>(i) / rays);
        const double range = (pts[i] - origin).norm();
        cluster.min_range_m =
            cluster.cells.size() == 1 ? range : std::min(cluster.min_range_m, range);
        cluster.max_range_m = std::max(cluster.max_range_m, range);
        cluster.returns_xy.push_back(pts[i].head<2>());
    }
    std::vector<Cluster> kept;
    for (Cluster& cluster : all) {
        if (static_cast<int>(cluster.cells.size()) < c.min_object_points) {
            ++stats.clutter_clusters;
            stats.clutter_points += static_cast<int>(cluster.cells.size());
            continue;
        }
        cluster.grounded = cluster.z_min_m <= c.extend_to_floor_below_m;
        cluster.z_top_m = cluster.z_max_m;
        cluster.z_bottom_m = cluster.z_min_m;
        kept.push_back(std::move(cluster));
    }
    stats.clusters = static_cast<int>(kept.size());
    return kept;
}

void ExtendIntoUnobserved(std::vector<Cluster>& clusters, std::vector<int>& parent,
                          const std::vector<Eigen::Vector3d>& pts, const SegmentationInput& in,
                          const SegmentationConfig& c) {
    for (Cluster& cluster : clusters) {
        for (std::uint32_t cell : cluster.cells) ExtendCell(cluster, cell, parent, pts, in, c);
    }
}

namespace {

// Grounded clusters sharing a footprint cell stand on one footprint: one object. Returns the
// union-find array over clusters.
std::vector<int> GroupByFootprint(const std::vector<Cluster>& clusters, double cell_m) {
    std::vector<int> group(clusters.size());
    std::iota(group.begin(), group.end(), 0);
    std::unordered_map<std::uint64_t, int> owner;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        if (!clusters[k].grounded) continue;
        for (std::uint64_t key : RasterCells(clusters[k], cell_m)) {
            auto [it, inserted] = owner.try_emplace(key, static_cast<int>(k));
            if (inserted) continue;
            const int a = FindRoot(group, it->second), b = FindRoot(group, static_cast<int>(k));
            if (a != b) group[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        }
    }
    return group;
}

// Grounded clusters standing wholly below a top (z_max under the top cell): candidates for
// what holds the top up, by footprint raster cell.
using SupportCells = std::unordered_map<std::uint64_t, std::vector<int>>;

SupportCells GroundedCells(const std::vector<Cluster>& clusters, double cell_m) {
    SupportCells cells;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        if (!clusters[k].grounded) continue;
        for (std::uint64_t key : RasterCells(clusters[k], cell_m))
            cells[key].push_back(static_cast<int>(k));
    }
    return cells;
}

// The first cluster lower than the top that the open shadow reaches, walking from its start
// in half raster cells, or -1.
int FirstSupport(const OpenShadow& shadow, int top, const std::vector<Cluster>& clusters,
                 const SupportCells& cells, double cell_m) {
    const double length = (shadow.to - shadow.from).norm();
    const int steps = static_cast<int>(std::ceil(length / (0.5 * cell_m)));
    for (int k = 0; k <= steps; ++k) {
        const Eigen::Vector2d xy =
            shadow.from + (shadow.to - shadow.from) * (k / static_cast<double>(std::max(steps, 1)));
        const auto it = cells.find(CellKey(xy, cell_m));
        if (it == cells.end()) continue;
        for (int other : it->second) {
            if (other != top && clusters[static_cast<std::size_t>(other)].z_max_m < shadow.z_m)
                return other;
        }
    }
    return -1;
}

// A top whose shadow the cap cut off rests on something under its unseen part: join it to the
// first lower grounded cluster each of its open shadows reaches.
void JoinSupports(const std::vector<Cluster>& clusters, double cell_m, std::vector<int>& group) {
    const SupportCells cells = GroundedCells(clusters, cell_m);
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        for (const OpenShadow& shadow : clusters[k].open_shadows) {
            const int support = FirstSupport(shadow, static_cast<int>(k), clusters, cells, cell_m);
            if (support < 0) continue;
            const int a = FindRoot(group, static_cast<int>(k)), b = FindRoot(group, support);
            if (a != b) group[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
        }
    }
}

// An object being assembled from its clusters.
struct ObjectBuild {
    SegmentedObject object;
    std::vector<Eigen::Vector2d> footprint;  // returns and extension points
    std::vector<Eigen::Vector2d> returns;    // returns alone
    double z_bottom_m = std::numeric_limits<double>::infinity();
    double z_top_m = -std::numeric_limits<double>::infinity();
};

void AddCluster(ObjectBuild& build, const Cluster& cl) {
    SegmentedObject& object = build.object;
    object.grounded = object.grounded || cl.grounded;
    object.num_points += static_cast<int>(cl.cells.size());
    object.observed_z_min_m = std::min(object.observed_z_min_m, cl.z_min_m);
    object.observed_z_max_m = std::max(object.observed_z_max_m, cl.z_max_m);
    object.min_range_m = std::min(object.min_range_m, cl.min_range_m);
    object.max_range_m = std::max(object.max_range_m, cl.max_range_m);
    object.cells.insert(object.cells.end(), cl.cells.begin(), cl.cells.end());
    build.footprint.insert(build.footprint.end(), cl.footprint.begin(), cl.footprint.end());
    build.footprint.insert(build.footprint.end(), cl.returns_xy.begin(), cl.returns_xy.end());
    build.returns.insert(build.returns.end(), cl.returns_xy.begin(), cl.returns_xy.end());
    build.z_bottom_m = std::min(build.z_bottom_m, cl.z_bottom_m);
    build.z_top_m = std::max(build.z_top_m, cl.z_top_m);
}

SegmentedObject Finalise(ObjectBuild build, const SegmentationInput& in,
                         const SegmentationConfig& c) {
    SegmentedObject object = std::move(build.object);
    const double z_min = object.grounded ? 0.0 : build.z_bottom_m - c.box_margin_m;
    // The smallest box holding what was measured and what the object may occupy unseen.
    object.box =
        FitFootprintBox(build.footprint, z_min, build.z_top_m + c.box_margin_m, c.box_margin_m);
    object.observed_box = FitFootprintBox(
        build.returns, object.grounded ? 0.0 : object.observed_z_min_m - c.box_margin_m,
        object.observed_z_max_m + c.box_margin_m, c.box_margin_m);
    std::sort(object.cells.begin(), object.cells.end());
    for (std::uint32_t cell : object.cells) {
        const int line = in.cell_line[cell];
        const int surface = line >= 0 ? in.lines[static_cast<std::size_t>(line)].surface : -1;
        if (surface >= 0 && std::find(object.surfaces.begin(), object.surfaces.end(), surface) ==
                                object.surfaces.end()) {
            object.surfaces.push_back(surface);
        }
    }
    return object;
}

}  // namespace

std::vector<SegmentedObject> MergeAndFitBoxes(const std::vector<Cluster>& clusters,
                                              const SegmentationInput& in,
                                              const SegmentationConfig& c) {
    std::vector<int> group = GroupByFootprint(clusters, c.footprint_cell_m);
    JoinSupports(clusters, c.footprint_cell_m, group);
    std::vector<ObjectBuild> builds;
    std::vector<int> build_of_root(clusters.size(), -1);
    for (std::size_t k = 0; k < clusters.size(); ++k) {
        const auto root = static_cast<std::size_t>(FindRoot(group, static_cast<int>(k)));
        if (build_of_root[root] < 0) {
            build_of_root[root] = static_cast<int>(builds.size());
            builds.emplace_back();
            builds.back().object.observed_z_min_m = std::numeric_limits<double>::infinity();
            builds.back().object.min_range_m = std::numeric_limits<double>::infinity();
            builds.back().object.observed_z_max_m = -std::numeric_limits<double>::infinity();
        }
        AddCluster(builds[static_cast<std::size_t>(build_of_root[root])], clusters[k]);
    }
    std::vector<SegmentedObject> objects;
    objects.reserve(builds.size());
    for (ObjectBuild& build : builds) objects.push_back(Finalise(std::move(build), in, c));
    return objects;
}

}  // namespace ariadne::scan_processing
