// Corner snapping and clusters of leftover points: the parts of line detection after the Hough.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "mapping/LineDetection.hpp"
#include "mapping/LineFit.hpp"

namespace ariadne::mapping {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
}

/// One possible corner: endpoint `end_i` of line i and `end_j` of line j both move to `corner`.
struct CornerCandidate {
    std::size_t i = 0, j = 0;
    int end_i = 0, end_j = 0;
    Eigen::Vector2d corner = Eigen::Vector2d::Zero();
    double cost = 0.0;
};

Eigen::Vector2d& End(DetectedLine& line, int end) { return end == 0 ? line.a_m : line.b_m; }

std::vector<CornerCandidate> CornerCandidates(std::vector<DetectedLine>& lines,
                                              const LineDetectionConfig& c) {
    std::vector<CornerCandidate> out;
    const double min_sin = std::sin(c.min_corner_angle_rad);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        for (std::size_t j = i + 1; j < lines.size(); ++j) {
            const Eigen::Vector2d di = lines[i].b_m - lines[i].a_m;
            const Eigen::Vector2d dj = lines[j].b_m - lines[j].a_m;
            const double denom = Cross(di, dj);
            if (lines[i].IsPoint() || lines[j].IsPoint() ||
                std::abs(denom) < min_sin * di.norm() * dj.norm()) {
                continue;
            }
            const double t = Cross(lines[j].a_m - lines[i].a_m, dj) / denom;
            const Eigen::Vector2d corner = lines[i].a_m + t * di;
            for (int ei = 0; ei < 2; ++ei) {
                for (int ej = 0; ej < 2; ++ej) {
                    const double move_i = (End(lines[i], ei) - corner).norm();
                    const double move_j = (End(lines[j], ej) - corner).norm();
                    if (move_i <= c.corner_snap_m && move_j <= c.corner_snap_m) {
                        out.push_back({i, j, ei, ej, corner, move_i + move_j});
                    }
                }
            }
        }
    }
    std::sort(out.begin(), out.end(),
              [](const CornerCandidate& a, const CornerCandidate& b) { return a.cost < b.cost; });
    return out;
}

/// Splits a cluster along its principal axis until every part is narrower than max_extent.
void SplitCluster(const std::vector<Eigen::Vector2d>& points, std::vector<std::size_t> members,
                  double max_extent, std::vector<DetectedLine>& out) {
    const LineFit fit = FitLine(points, members);
    double extent = 0.0;
    for (std::size_t i : members)
        extent = std::max(extent, 2.0 * (points[i] - fit.centroid).norm());
    if (extent <= max_extent || members.size() < 2) {
        double sq = 0.0;
        for (std::size_t i : members) sq += (points[i] - fit.centroid).squaredNorm();
        DetectedLine line;
        line.a_m = line.b_m = fit.centroid;
        line.num_inliers = members.size();
        line.rms_m = std::sqrt(sq / static_cast<double>(members.size()));
        out.push_back(line);
        return;
    }
    std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
        return fit.Along(points[a]) < fit.Along(points[b]);
    });
    const auto half = static_cast<std::ptrdiff_t>(members.size() / 2);
    SplitCluster(points, {members.begin(), members.begin() + half}, max_extent, out);
    SplitCluster(points, {members.begin() + half, members.end()}, max_extent, out);
}

/// Union-find root with path halving.
std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

std::uint64_t CellKey(std::int64_t ix, std::int64_t iy) {
    return (static_cast<std::uint64_t>(ix) << 32) ^
           (static_cast<std::uint64_t>(iy) & 0xffffffffULL);
}

}  // namespace

void SnapCorners(std::vector<DetectedLine>& lines, const LineDetectionConfig& config) {
    if (config.corner_snap_m <= 0.0) return;
    std::vector<std::uint8_t> snapped(2 * lines.size(), 0);
    for (const CornerCandidate& cand : CornerCandidates(lines, config)) {
        std::uint8_t& si = snapped[2 * cand.i + static_cast<std::size_t>(cand.end_i)];
        std::uint8_t& sj = snapped[2 * cand.j + static_cast<std::size_t>(cand.end_j)];
        if (si || sj) continue;
        // Never let a snap fold a line: each keeps at least half of its length.
        const auto keeps_half = [&](std::size_t k, int end) {
            const Eigen::Vector2d& other = end == 0 ? lines[k].b_m : lines[k].a_m;
            return (cand.corner - other).norm() >= 0.5 * lines[k].Length();
        };
        if (!keeps_half(cand.i, cand.end_i) || !keeps_half(cand.j, cand.end_j)) continue;
        End(lines[cand.i], cand.end_i) = cand.corner;
        End(lines[cand.j], cand.end_j) = cand.corner;
        si = sj = 1;
    }
}

ClusterResult ClusterPoints(const std::vector<Eigen::Vector2d>& points,
                            const LineDetectionConfig& config) {
    ClusterResult result;
    const double r = config.cluster_radius_m;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    const auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / r)); };
    for (std::size_t i = 0; i < points.size(); ++i) {
        grid[CellKey(cell(points[i].x()), cell(points[i].y()))].push_back(i);
    }
    std::vector<std::size_t> parent(points.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::int64_t cx = cell(points[i].x()), cy = cell(points[i].y());
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const auto it = grid.find(CellKey(cx + dx, cy + dy));
                if (it == grid.end()) continue;
                for (std::size_t j : it->second) {
                    if (j < i && (points[i] - points[j]).norm() < r) {
                        parent[Root(parent, i)] = Root(parent, j);
                    }
                }
            }
        }
    }
    std::unordered_map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i) groups[Root(parent, i)].push_back(i);
    // Deterministic output: clusters in order of their first point.
    std::vector<std::vector<std::size_t>> ordered;
    for (auto& [root, members] : groups) ordered.push_back(std::move(members));
    std::sort(ordered.begin(), ordered.end(),
              [](const auto& a, const auto& b) { return a.front() < b.front(); });
    for (auto& members : ordered) {
        if (members.size() < static_cast<std::size_t>(config.min_cluster_points)) {
            result.unclustered += members.size();
            continue;
        }
        SplitCluster(points, std::move(members), config.max_cluster_extent_m, result.points);
    }
    return result;
}

}  // namespace ariadne::mapping
