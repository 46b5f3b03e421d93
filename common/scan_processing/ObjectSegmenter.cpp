#include "scan_processing/ObjectSegmenter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "scan_processing/ObjectExtent.hpp"
#include "scan_processing/ResidualMarking.hpp"
#include "scan_processing/UnionFind.hpp"
#include "scan_processing/WallPieces.hpp"

namespace ariadne::scan_processing {
namespace {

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

// Objects whose nearest return lies beyond max_object_range_m are left for a closer scan.
void SetFarObjectsApart(SegmentationResult& result, const SegmentationConfig& c) {
    std::vector<SegmentedObject> near;
    for (SegmentedObject& o : result.objects) {
        if (o.min_range_m <= c.max_object_range_m) {
            near.push_back(std::move(o));
            continue;
        }
        result.stats.beyond_object_range += o.num_points;
        ++result.stats.far_objects;
        result.far_objects.push_back(std::move(o));
    }
    result.objects = std::move(near);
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
    const SegmentationStats before_clustering = result.stats;
    std::vector<Cluster> clusters = CollectClusters(parent, level_points, in, config, result.stats);
    const WallPiecesTaken pieces = SplitOffWallPieces(clusters, parent, level_points, in, config);
    if (pieces.returns > 0) {
        // What is left of those clusters may fall apart without the wall between its parts.
        result.stats = before_clustering;
        result.stats.wall_clusters += pieces.pieces;
        result.stats.wall_band += pieces.returns;
        for (std::size_t i = 0; i < parent.size(); ++i) {
            if (parent[i] >= 0) parent[i] = static_cast<int>(i);
        }
        LinkNeighbours(in, config, level_points, parent);
        clusters = CollectClusters(parent, level_points, in, config, result.stats);
    }
    DropWallClusters(clusters, parent, level_points, in, config, result.stats);
    if (clusters.empty()) {
        result.note = std::to_string(result.stats.residual) +
                      " unexplained returns formed no cluster of at least " +
                      std::to_string(config.min_object_points) + " returns";
        return result;
    }
    ExtendIntoUnobserved(clusters, parent, level_points, in, config);
    result.objects = MergeAndFitBoxes(clusters, in, config);
    SetFarObjectsApart(result, config);
    if (result.objects.empty()) {
        result.note = "every object lies beyond max_object_range_m (" +
                      std::to_string(config.max_object_range_m) + " m)";
    }
    return result;
}

}  // namespace ariadne::scan_processing
