#include "scan_processing/ObjectSegmenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "scan_processing/ObjectExtent.hpp"
#include "scan_processing/ResidualMarking.hpp"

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

// Fraction of a cluster's boundary (its 4-neighbours on the grid outside it) where the scan saw
// an edge of the cluster's own: the neighbouring ray passed it, with no return or one that is
// neither nearer by occluder_step_m (an occluder) nor on the cluster's vertical plane `g` (the
// same wall further on, seen at grazing incidence). The rest is hidden by something nearer or by
// the edge of the field of view, and says nothing about where the surface ends.
double OwnEdgeFraction(const Cluster& cluster, const WallGroup& g, std::vector<int>& parent,
                       const SegmentationInput& in, const SegmentationConfig& c) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    constexpr int kNeighbours[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
    int boundary = 0, own = 0;
    for (std::uint32_t cell : cluster.cells) {
        const int s = static_cast<int>(cell) / rays, p = static_cast<int>(cell) % rays;
        const double range = (in.cell_points_robot[cell].cast<double>() - in.rays.Origin(s)).norm();
        for (const auto& o : kNeighbours) {
            const int ns = s + o[0], np = p + o[1];
            if (ns < 0 || ns >= slices || np < 0 || np >= rays) {
                ++boundary;  // the edge of the field of view
                continue;
            }
            const auto n = static_cast<std::size_t>(ns * rays + np);
            if (parent[n] >= 0 && Find(parent, static_cast<int>(n)) == cluster.label) continue;
            ++boundary;
            const Eigen::Vector3f& q = in.cell_points_robot[n];
            if (!q.allFinite()) {
                ++own;
                continue;
            }
            const bool nearer =
                (q.cast<double>() - in.rays.Origin(ns)).norm() < range - c.occluder_step_m;
            const bool on_plane =
                std::abs(g.normal.dot(in.T_level_robot * q.cast<double>()) - g.offset_m) <=
                c.occluder_step_m;
            own += nearer || on_plane ? 0 : 1;
        }
    }
    return boundary > 0 ? static_cast<double>(own) / boundary : 0.0;
}

// Step 3: a cluster that one vertical plane explains is a piece of wall that yielded no surface
// (seen at grazing incidence, or between occluders) when the wall rules call it a wall, or when
// the scan saw no edge of its own: a wall seen through a door or between furniture is bounded
// all round by the door frame, the floor in front of its foot, occluders and the field of view,
// so its narrowness and height say nothing; an object seen there shows at least its top edge or
// a side the rays passed. Pieces lower than wall_min_height_m stay objects (the plinth of a
// piece of furniture behind the plane of a wall).
void DropWallClusters(std::vector<Cluster>& clusters, std::vector<int>& parent,
                      const std::vector<Eigen::Vector3d>& pts, const SegmentationInput& in,
                      const SegmentationConfig& c, SegmentationStats& stats) {
    const int rays = in.rays.PointsPerSlice();
    const FieldOfViewTop fov = MakeFieldOfViewTop(in.rays, in.T_level_robot);
    std::erase_if(clusters, [&](Cluster& cluster) {
        std::vector<Eigen::Vector3d> points;
        int last_slice = 0;
        for (std::uint32_t cell : cluster.cells) {
            points.push_back(pts[cell]);
            last_slice = std::max(last_slice, static_cast<int>(cell) / rays);
        }
        auto group =
            VerticalPlaneGroup(points, last_slice, c.wall_cluster_rms_m, in.classification_config);
        if (!group) return false;
        ApplyWallRules(*group, in.classification, fov, in.classification_config);
        const bool seen_through_opening =
            group->Height() >= in.classification_config.wall_min_height_m &&
            OwnEdgeFraction(cluster, *group, parent, in, c) <= c.wall_max_own_edge_fraction;
        if (!group->is_wall && !seen_through_opening) return false;
        ++stats.wall_clusters;
        stats.wall_band += static_cast<int>(cluster.cells.size());
        --stats.clusters;
        return true;
    });
}

}  // namespace

SegmentationResult SegmentObjects(const SegmentationInput& in, const SegmentationConfig& config) {
    SegmentationResult result;
    CellStates states = MarkExplained(in, config, result.stats);
    std::vector<Eigen::Vector3d>& level_points = states.level_points;
    std::vector<int>& parent = states.parent;
    if (result.stats.residual == 0) {
        result.note = "no returns left once floor, ceiling and walls are removed";
        return result;
    }
    LinkNeighbours(in, config, level_points, parent);
    std::vector<Cluster> clusters = CollectClusters(parent, level_points, in, config, result.stats);
    DropWallClusters(clusters, parent, level_points, in, config, result.stats);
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
