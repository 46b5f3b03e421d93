#include "scan_processing/WallPieces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "scan_processing/FieldOfView.hpp"
#include "scan_processing/SurfaceClassifier.hpp"
#include "scan_processing/UnionFind.hpp"

namespace ariadne::scan_processing {
namespace {

// Fraction of a point set's boundary (its 4-neighbours on the grid outside it, `member` says
// which cells are in it) where the scan saw an edge of the set's own: the neighbouring ray
// passed it, with no return or one that is neither nearer by occluder_step_m (an occluder) nor
// on the set's vertical plane `g` (the same wall further on, seen at grazing incidence). The
// rest is hidden by something nearer or by the edge of the field of view, and says nothing
// about where the surface ends.
template <typename Member>
double OwnEdgeFraction(const std::vector<std::uint32_t>& cells, const WallGroup& g, Member member,
                       const SegmentationInput& in, const SegmentationConfig& c) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    constexpr int kNeighbours[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
    int boundary = 0, own = 0;
    for (std::uint32_t cell : cells) {
        const int s = static_cast<int>(cell) / rays, p = static_cast<int>(cell) % rays;
        const double range = (in.cell_points_robot[cell].cast<double>() - in.rays.Origin(s)).norm();
        for (const auto& o : kNeighbours) {
            const int ns = s + o[0], np = p + o[1];
            if (ns < 0 || ns >= slices || np < 0 || np >= rays) {
                ++boundary;  // the edge of the field of view
                continue;
            }
            const auto n = static_cast<std::size_t>(ns * rays + np);
            if (member(n)) continue;
            ++boundary;
            const Eigen::Vector3f& q = in.cell_points_robot[n];
            if (!q.allFinite()) {
                ++own;
                continue;
            }
            const bool nearer =
                (q.cast<double>() - in.rays.Origin(ns)).norm() < range - c.occluder_step_m;
            const bool on_plane = std::abs(g.normal.dot(in.T_level_robot * q.cast<double>()) -
                                           g.offset_m) <= c.occluder_step_m;
            own += nearer || on_plane ? 0 : 1;
        }
    }
    return boundary > 0 ? static_cast<double>(own) / boundary : 0.0;
}

// The wall the classification found whose plane holds every point within wall_band_front_m,
// wherever along the wall they lie; nullptr when none does. A wall's plane runs on beyond the
// extent its surfaces showed: through a door the scan sees a spot of the same wall in the next
// room, too small or too degenerate (the sideways rays of every slice hit nearly one point) for
// a plane of its own.
const WallGroup* KnownWallPlaneOf(const std::vector<Eigen::Vector3d>& points,
                                  const SegmentationInput& in, const SegmentationConfig& c) {
    for (const WallGroup& g : in.classification.groups) {
        if (!g.is_wall) continue;
        const bool on_plane = std::all_of(points.begin(), points.end(), [&](const auto& p) {
            return std::abs(g.normal.dot(p) - g.offset_m) <= c.wall_band_front_m;
        });
        if (on_plane) return &g;
    }
    return nullptr;
}

// A point set on the plane of a known wall with no edge of its own is a piece of that wall seen
// through an opening. A point set one vertical plane explains is a piece of wall that yielded no
// surface (seen at grazing incidence, or between occluders) when the wall rules call it a wall, or
// when the scan saw no edge of its own: a wall seen through a door or between furniture is bounded
// all round by the door frame, the floor in front of its foot, occluders and the field of view, so
// its narrowness and height say nothing; an object seen there shows at least its top edge or a side
// the rays passed. Pieces lower than wall_min_height_m stay objects (the plinth of a piece of
// furniture behind the plane of a wall).
template <typename Member>
bool IsWallPiece(const std::vector<std::uint32_t>& cells, const std::vector<Eigen::Vector3d>& pts,
                 Member member, const FieldOfViewTop& fov, const SegmentationInput& in,
                 const SegmentationConfig& c) {
    const int rays = in.rays.PointsPerSlice();
    std::vector<Eigen::Vector3d> points;
    points.reserve(cells.size());
    int last_slice = 0;
    for (std::uint32_t cell : cells) {
        points.push_back(pts[cell]);
        last_slice = std::max(last_slice, static_cast<int>(cell) / rays);
    }
    const WallGroup* wall = KnownWallPlaneOf(points, in, c);
    if (wall && OwnEdgeFraction(cells, *wall, member, in, c) <= c.wall_max_own_edge_fraction)
        return true;
    auto group =
        VerticalPlaneGroup(points, last_slice, c.wall_cluster_rms_m, in.classification_config);
    if (!group) return false;
    ApplyWallRules(*group, in.classification, fov, in.classification_config);
    return group->is_wall ||
           (group->Height() >= in.classification_config.wall_min_height_m &&
            OwnEdgeFraction(cells, *group, member, in, c) <= c.wall_max_own_edge_fraction);
}

// The cells of a cluster within 2 wall_cluster_rms_m of its best supported vertical plane:
// vertical planes through the xy of pairs of its returns drawn by a fixed linear congruential
// sequence (the same result on every run), the one with the most returns near it.
std::vector<std::uint32_t> DominantVerticalPlane(const Cluster& cluster,
                                                 const std::vector<Eigen::Vector3d>& pts,
                                                 const SegmentationConfig& c) {
    constexpr int kTrials = 64;
    const double tolerance = 2.0 * c.wall_cluster_rms_m;
    const std::size_t n = cluster.cells.size();
    std::uint64_t state = 0x9e3779b97f4a7c15ULL ^ n;
    const auto draw = [&]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::size_t>((state >> 33) % n);
    };
    Eigen::Vector2d best_normal = Eigen::Vector2d::Zero();
    double best_offset = 0.0;
    std::size_t best_count = 0;
    for (int t = 0; t < kTrials; ++t) {
        const Eigen::Vector2d a = pts[cluster.cells[draw()]].head<2>();
        const Eigen::Vector2d d = pts[cluster.cells[draw()]].head<2>() - a;
        if (d.norm() < 2.0 * tolerance) continue;  // too close to fix a direction
        const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
        const double offset = normal.dot(a);
        const auto count = static_cast<std::size_t>(
            std::count_if(cluster.cells.begin(), cluster.cells.end(), [&](std::uint32_t cell) {
                return std::abs(normal.dot(pts[cell].head<2>()) - offset) <= tolerance;
            }));
        if (count > best_count) {
            best_count = count;
            best_normal = normal;
            best_offset = offset;
        }
    }
    std::vector<std::uint32_t> inliers;
    if (best_count == 0) return inliers;
    for (std::uint32_t cell : cluster.cells) {
        if (std::abs(best_normal.dot(pts[cell].head<2>()) - best_offset) <= tolerance)
            inliers.push_back(cell);
    }
    return inliers;
}

// True when the piece (cells marked in `in_piece`) meets the rest of its cluster only across
// depth jumps: every 4-neighbour pair of a piece cell and a cluster cell outside it differs in
// range by more than occluder_step_m. A curved face (a pillar) continues smoothly beyond the
// band of any plane; a wall strip linked to an object in front of it does not.
bool MeetsRestOnlyAcrossJumps(const std::vector<std::uint32_t>& piece,
                              const std::vector<std::uint8_t>& in_piece,
                              const std::vector<std::uint8_t>& in_cluster,
                              const SegmentationInput& in, const SegmentationConfig& c) {
    const int slices = in.rays.Slices(), rays = in.rays.PointsPerSlice();
    constexpr int kNeighbours[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
    const auto range = [&](std::size_t cell, int slice) {
        return (in.cell_points_robot[cell].cast<double>() - in.rays.Origin(slice)).norm();
    };
    for (std::uint32_t cell : piece) {
        const int s = static_cast<int>(cell) / rays, p = static_cast<int>(cell) % rays;
        for (const auto& o : kNeighbours) {
            const int ns = s + o[0], np = p + o[1];
            if (ns < 0 || ns >= slices || np < 0 || np >= rays) continue;
            const auto n = static_cast<std::size_t>(ns * rays + np);
            if (!in_cluster[n] || in_piece[n]) continue;
            if (std::abs(range(n, ns) - range(cell, s)) <= c.occluder_step_m) return false;
        }
    }
    return true;
}

}  // namespace

void DropWallClusters(std::vector<Cluster>& clusters, std::vector<int>& parent,
                      const std::vector<Eigen::Vector3d>& pts, const SegmentationInput& in,
                      const SegmentationConfig& c, SegmentationStats& stats) {
    const FieldOfViewTop fov = MakeFieldOfViewTop(in.rays, in.T_level_robot);
    std::erase_if(clusters, [&](Cluster& cluster) {
        const auto member = [&](std::size_t n) {
            return parent[n] >= 0 && FindRoot(parent, static_cast<int>(n)) == cluster.label;
        };
        if (!IsWallPiece(cluster.cells, pts, member, fov, in, c)) return false;
        ++stats.wall_clusters;
        stats.wall_band += static_cast<int>(cluster.cells.size());
        --stats.clusters;
        return true;
    });
}

WallPiecesTaken SplitOffWallPieces(const std::vector<Cluster>& clusters, std::vector<int>& parent,
                                   const std::vector<Eigen::Vector3d>& pts,
                                   const SegmentationInput& in, const SegmentationConfig& c) {
    const FieldOfViewTop fov = MakeFieldOfViewTop(in.rays, in.T_level_robot);
    std::vector<std::uint8_t> in_piece(parent.size(), 0), in_cluster(parent.size(), 0);
    std::vector<std::uint32_t> taken;
    WallPiecesTaken result;
    for (const Cluster& cluster : clusters) {
        std::vector<Eigen::Vector3d> points;
        for (std::uint32_t cell : cluster.cells) points.push_back(pts[cell]);
        if (VerticalPlaneGroup(points, 0, c.wall_cluster_rms_m, in.classification_config))
            continue;  // one plane: step 3 judges it whole
        const std::vector<std::uint32_t> piece = DominantVerticalPlane(cluster, pts, c);
        if (static_cast<int>(piece.size()) < c.min_object_points ||
            piece.size() == cluster.cells.size()) {
            continue;
        }
        for (std::uint32_t cell : piece) in_piece[cell] = 1;
        for (std::uint32_t cell : cluster.cells) in_cluster[cell] = 1;
        const auto member = [&](std::size_t n) { return in_piece[n] != 0; };
        const bool wall = MeetsRestOnlyAcrossJumps(piece, in_piece, in_cluster, in, c) &&
                          IsWallPiece(piece, pts, member, fov, in, c);
        for (std::uint32_t cell : piece) in_piece[cell] = 0;
        for (std::uint32_t cell : cluster.cells) in_cluster[cell] = 0;
        if (!wall) continue;
        ++result.pieces;
        taken.insert(taken.end(), piece.begin(), piece.end());
    }
    for (std::uint32_t cell : taken) parent[cell] = -1;
    result.returns = static_cast<int>(taken.size());
    return result;
}

}  // namespace ariadne::scan_processing
