#include "scan_processing/ObjectSegmenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "scan_processing/ObjectExtent.hpp"

namespace ariadne::scan_processing {
namespace {

int Find(std::vector<int>& parent, int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
        const int grand = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
        parent[static_cast<std::size_t>(i)] = grand;
        i = grand;
    }
    return i;
}

void Unite(std::vector<int>& parent, int a, int b) {
    a = Find(parent, a);
    b = Find(parent, b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

bool InWallBand(const Eigen::Vector3d& p, const WallGroup& g, const SegmentationConfig& c,
                bool bounded) {
    const double in_front = g.normal.dot(p) - g.offset_m;
    // No limit in z: a wall runs from floor to ceiling even where furniture hides its foot.
    if (in_front > c.wall_band_front_m || in_front < -c.wall_band_back_m) return false;
    const double u = (p - g.origin_m).dot(g.axis);
    return !bounded ||
           (u >= g.u_min_m - c.wall_band_margin_m && u <= g.u_max_m + c.wall_band_margin_m);
}

int WallBandGroup(const Eigen::Vector3d& p, const ClassificationResult& classes,
                  const SegmentationConfig& c) {
    for (std::size_t k = 0; k < classes.groups.size(); ++k) {
        if (classes.groups[k].is_wall && InWallBand(p, classes.groups[k], c, true))
            return static_cast<int>(k);
    }
    return -1;
}

// Step 1: the returns floor, ceiling and walls leave unexplained, in the level frame.
// wall_of_cell receives the wall group of every cell explained by a wall (-1 otherwise).
void MarkResidual(const SegmentationInput& in, const SegmentationConfig& c,
                  SegmentationStats& stats, std::vector<Eigen::Vector3d>& level_points,
                  std::vector<int>& parent, std::vector<int>& wall_of_cell) {
    const std::size_t cells = in.cell_points_robot.size();
    level_points.assign(cells, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
    parent.assign(cells, -1);
    wall_of_cell.assign(cells, -1);
    for (std::size_t i = 0; i < cells; ++i) {
        const Eigen::Vector3f& q = in.cell_points_robot[i];
        if (!q.allFinite()) continue;
        const int line = in.cell_line[i];
        const int surface = line >= 0 ? in.lines[static_cast<std::size_t>(line)].surface : -1;
        if (surface >= 0) {
            const Surface& s = in.surfaces[static_cast<std::size_t>(surface)];
            if (s.surface_class != SurfaceClass::kOther) {
                if (s.surface_class == SurfaceClass::kWall) wall_of_cell[i] = s.wall_group;
                ++stats.explained_by_surfaces;
                continue;
            }
        }
        const Eigen::Vector3d p = in.T_level_robot * q.cast<double>();
        if (p.z() < -c.floor_band_m) {
            ++stats.below_floor;
            continue;
        }
        if (p.z() < c.floor_band_m) {
            ++stats.floor_band;
            continue;
        }
        if (in.classification.ceiling_found &&
            p.z() > in.classification.ceiling_z_m - c.ceiling_band_m) {
            ++stats.ceiling_band;
            continue;
        }
        wall_of_cell[i] = WallBandGroup(p, in.classification, c);
        if (wall_of_cell[i] >= 0) {
            ++stats.wall_band;
            continue;
        }
        level_points[i] = p;
        parent[i] = static_cast<int>(i);
        ++stats.residual;
    }
}

// Step 1b: walls seen at grazing incidence yield no slice lines, but their returns stay grid
// neighbours of the wall's lines: grow every wall over neighbouring returns in its band.
void GrowWalls(const SegmentationInput& in, const SegmentationConfig& c, SegmentationStats& stats,
               std::vector<int>& parent, std::vector<int>& wall_of_cell,
               const std::vector<Eigen::Vector3d>& pts) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    std::vector<int> queue;
    for (std::size_t i = 0; i < wall_of_cell.size(); ++i) {
        if (wall_of_cell[i] >= 0) queue.push_back(static_cast<int>(i));
    }
    constexpr int kOffsets[8][2] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0},
                                    {0, 2}, {0, -2}, {2, 0}, {-2, 0}};
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const int cell = queue[head];
        const WallGroup& wall =
            in.classification
                .groups[static_cast<std::size_t>(wall_of_cell[static_cast<std::size_t>(cell)])];
        for (const auto& o : kOffsets) {
            const int ns = cell / rays + o[0], np = cell % rays + o[1];
            if (ns < 0 || ns >= slices || np < 0 || np >= rays) continue;
            const auto n = static_cast<std::size_t>(ns * rays + np);
            if (parent[n] < 0 || !InWallBand(pts[n], wall, c, false)) continue;
            parent[n] = -1;
            wall_of_cell[n] = wall_of_cell[static_cast<std::size_t>(cell)];
            --stats.residual;
            ++stats.wall_band;
            queue.push_back(static_cast<int>(n));
        }
    }
}

// sin of the angle beta between the segment joining two returns and the ray of the farther one
// (Bogoslavskyi & Stachniss 2016): near 0 across a depth jump, the incidence angle on a surface.
double Slope(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& origin) {
    const bool a_far = (a - origin).squaredNorm() >= (b - origin).squaredNorm();
    const Eigen::Vector3d& far = a_far ? a : b;
    const Eigen::Vector3d& near = a_far ? b : a;
    const Eigen::Vector3d ray = (origin - far).normalized();
    const Eigen::Vector3d joint = near - far;
    const double length = joint.norm();
    return length > 0.0 ? joint.cross(ray).norm() / length : 1.0;
}

// Step 2: connected components of the organised grid with a range-adaptive link distance.
void LinkNeighbours(const SegmentationInput& in, const SegmentationConfig& c,
                    const std::vector<Eigen::Vector3d>& pts, std::vector<int>& parent) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    const double da = in.rays.AzimuthStepRad(), dp = in.rays.PitchStepRad();
    constexpr int kOffsets[6][2] = {{0, 1}, {0, 2}, {1, -1}, {1, 0}, {1, 1}, {2, 0}};
    const double min_slope = std::sin(geometry::DegToRad(c.link_min_angle_deg));
    for (int s = 0; s < slices; ++s) {
        const Eigen::Vector3d origin = in.T_level_robot * in.rays.Origin(s);
        for (int p = 0; p < rays; ++p) {
            const int a = s * rays + p;
            if (parent[static_cast<std::size_t>(a)] < 0) continue;
            const Eigen::Vector3d& pa = pts[static_cast<std::size_t>(a)];
            const double range = (pa - origin).norm();
            for (const auto& o : kOffsets) {
                const int ns = s + o[0], np = p + o[1];
                if (ns >= slices || np < 0 || np >= rays) continue;
                const int b = ns * rays + np;
                if (parent[static_cast<std::size_t>(b)] < 0) continue;
                const double angle = std::hypot(o[0] * dp, o[1] * da);
                const double link =
                    std::max(c.link_distance_m, c.link_spacing_factor * range * angle);
                const Eigen::Vector3d& pb = pts[static_cast<std::size_t>(b)];
                const double gap = (pb - pa).norm();
                if (gap <= link ||
                    (gap <= c.link_max_distance_m && Slope(pa, pb, origin) >= min_slope)) {
                    Unite(parent, a, b);
                }
            }
        }
    }
}

}  // namespace

SegmentationResult SegmentObjects(const SegmentationInput& in, const SegmentationConfig& config) {
    SegmentationResult result;
    std::vector<Eigen::Vector3d> level_points;
    std::vector<int> parent;
    std::vector<int> wall_of_cell;
    MarkResidual(in, config, result.stats, level_points, parent, wall_of_cell);
    GrowWalls(in, config, result.stats, parent, wall_of_cell, level_points);
    if (result.stats.residual == 0) {
        result.note = "no returns left once floor, ceiling and walls are removed";
        return result;
    }
    LinkNeighbours(in, config, level_points, parent);
    std::vector<Cluster> clusters = CollectClusters(parent, level_points, in, config, result.stats);
    if (clusters.empty()) {
        result.note = std::to_string(result.stats.residual) +
                      " unexplained returns formed no cluster of at least " +
                      std::to_string(config.min_object_points) + " returns";
        return result;
    }
    ExtendIntoUnobserved(clusters, parent, level_points, in, config);
    result.objects = MergeAndFitBoxes(clusters, in, config);
    return result;
}

}  // namespace ariadne::scan_processing
