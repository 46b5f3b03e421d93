#include "mapping/LineDetection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <unordered_set>

#include "geometry/Polygon2.hpp"
#include "mapping/LineFit.hpp"

namespace ariadne::mapping {
namespace {

using Indices = std::vector<std::size_t>;

/// Points of the slice relative to the viewpoint (m), their bearings (rad, increasing: the
/// slice's order) and which of them a line has explained.
struct Workspace {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> bearing_rad;
    std::vector<std::uint8_t> used;
};

/// Keeps the first point (in bearing order) of every grid cell: near walls get many more returns
/// than far ones, and the Hough votes should weigh length, not proximity.
void FillDecimated(const Slice2D& slice, double cell_m, Workspace& ws) {
    ws.points.reserve(slice.size());
    std::unordered_set<std::uint64_t> taken;
    taken.reserve(slice.size());
    for (std::size_t k = 0; k < slice.size(); ++k) {
        const Eigen::Vector2d local = slice.points_m[k] - slice.viewpoint.position_m;
        if (cell_m > 0.0) {
            const auto ix = static_cast<std::int64_t>(std::floor(local.x() / cell_m));
            const auto iy = static_cast<std::int64_t>(std::floor(local.y() / cell_m));
            const std::uint64_t key = (static_cast<std::uint64_t>(ix) << 32) ^
                                      (static_cast<std::uint64_t>(iy) & 0xffffffffULL);
            if (!taken.insert(key).second) continue;
        }
        ws.points.push_back(local);
        ws.bearing_rad.push_back(slice.bearing_rad[k]);
    }
    ws.used.assign(ws.points.size(), 0);
}

/// Strongest Hough peaks (votes, rho, theta) of the points not yet explained.
std::vector<cv::Vec3d> HoughPeaks(const Workspace& ws, const LineDetectionConfig& config) {
    std::vector<cv::Point2f> pts;
    double max_norm = 0.0;
    for (std::size_t i = 0; i < ws.points.size(); ++i) {
        if (ws.used[i]) continue;
        pts.emplace_back(static_cast<float>(ws.points[i].x()),
                         static_cast<float>(ws.points[i].y()));
        max_norm = std::max(max_norm, ws.points[i].norm());
    }
    std::vector<cv::Vec3d> peaks;
    if (pts.size() < static_cast<std::size_t>(config.min_line_points)) return peaks;
    // OpenCV does not bound-check rho: the range must cover every point's |rho| <= |p|.
    const double rho_max = max_norm + 2.0 * config.rho_step_m;
    cv::HoughLinesPointSet(pts, peaks, config.max_candidates, config.min_line_points - 1, -rho_max,
                           rho_max, config.rho_step_m, 0.0, CV_PI, config.theta_step_rad);
    return peaks;
}

Indices Gather(const Workspace& ws, const LineFit& line, double tolerance) {
    Indices out;
    for (std::size_t i = 0; i < ws.points.size(); ++i) {
        if (!ws.used[i] && std::abs(line.Distance(ws.points[i])) <= tolerance) out.push_back(i);
    }
    return out;
}

/// Whether some return seen between the bearings of a and b lies behind the segment a-b by more
/// than tolerance_m: the scanner saw through the gap (a door), so it is no missing return.
bool SeenThrough(const Workspace& ws, std::size_t a, std::size_t b, double tolerance_m) {
    double lo = ws.bearing_rad[a], hi = ws.bearing_rad[b];
    if (lo > hi) std::swap(lo, hi);
    const bool wraps = hi - lo > std::numbers::pi;  // across the backward ray of a full circle
    const Eigen::Vector2d& pa = ws.points[a];
    const Eigen::Vector2d d = (ws.points[b] - pa).normalized();
    const double origin_side = d.x() * (-pa.y()) - d.y() * (-pa.x());
    const auto behind = [&](std::size_t k) {
        const Eigen::Vector2d r = ws.points[k] - pa;
        const double side = d.x() * r.y() - d.y() * r.x();
        return side * origin_side < 0.0 && std::abs(side) > tolerance_m;
    };
    const auto first = std::upper_bound(ws.bearing_rad.begin(), ws.bearing_rad.end(), lo);
    const auto last = std::lower_bound(ws.bearing_rad.begin(), ws.bearing_rad.end(), hi);
    if (!wraps) {
        for (auto it = first; it < last; ++it) {
            if (behind(static_cast<std::size_t>(it - ws.bearing_rad.begin()))) return true;
        }
        return false;
    }
    for (std::size_t k = 0; k < ws.points.size(); ++k) {
        if ((ws.bearing_rad[k] < lo || ws.bearing_rad[k] > hi) && behind(k)) return true;
    }
    return false;
}

/// Consecutive inliers a and b of a line belong to one run when they are at most max_gap_m apart
/// along it, or when the gap subtends at most max_gap_angle_rad at the viewpoint (the origin of
/// the workspace: far walls are sampled an angular step apart, not a fixed distance) and no
/// return between them lies behind the line (a door seen at a grazing angle subtends less than
/// the angular bound, but rays through it return from beyond).
bool Bridged(const Workspace& ws, std::size_t a, std::size_t b, double gap_m,
             const LineDetectionConfig& c) {
    if (gap_m <= c.max_gap_m) return true;
    const Eigen::Vector2d& pa = ws.points[a];
    const Eigen::Vector2d& pb = ws.points[b];
    const double cross = pa.x() * pb.y() - pa.y() * pb.x();
    if (std::atan2(std::abs(cross), pa.dot(pb)) > c.max_gap_angle_rad) return false;
    return !SeenThrough(ws, a, b, c.see_through_depth_m);
}

/// Splits inliers into runs along the line wherever consecutive ones are not Bridged.
std::vector<Indices> SplitRuns(const Workspace& ws, const LineFit& line, Indices inliers,
                               const LineDetectionConfig& c) {
    std::sort(inliers.begin(), inliers.end(), [&](std::size_t a, std::size_t b) {
        return line.Along(ws.points[a]) < line.Along(ws.points[b]);
    });
    std::vector<Indices> runs;
    for (std::size_t k = 0; k < inliers.size(); ++k) {
        const Eigen::Vector2d& p = ws.points[inliers[k]];
        if (k == 0) {
            runs.emplace_back();
        } else {
            const Eigen::Vector2d& q = ws.points[inliers[k - 1]];
            if (!Bridged(ws, inliers[k - 1], inliers[k], line.Along(p) - line.Along(q), c)) {
                runs.emplace_back();
            }
        }
        runs.back().push_back(inliers[k]);
    }
    return runs;
}

/// The run of `runs` that holds the most indices of `previous`.
Indices BestOverlap(const std::vector<Indices>& runs, const Indices& previous) {
    std::unordered_set<std::size_t> before(previous.begin(), previous.end());
    std::size_t best = 0, best_count = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const auto count = static_cast<std::size_t>(std::count_if(
            runs[r].begin(), runs[r].end(), [&](std::size_t i) { return before.count(i) > 0; }));
        if (count > best_count) best = r, best_count = count;
    }
    return best_count > 0 ? runs[best] : Indices{};
}

/// The line of `fit` from t_lo to t_hi along it (m), with `inliers` points.
DetectedLine LinePiece(const LineFit& fit, double t_lo, double t_hi, std::size_t inliers) {
    DetectedLine line;
    line.a_m = fit.centroid + t_lo * fit.direction;
    line.b_m = fit.centroid + t_hi * fit.direction;
    line.num_inliers = inliers;
    line.rms_m = fit.rms_m;
    return line;
}

/// The line of a run (its positions t along `fit`, m), in pieces wherever consecutive inliers lie
/// more than max_seen_gap_m apart: the run bridged those gaps by their angle, but nothing was
/// seen in them, so the polygon joins the pieces by unseen edges along the wall. A piece of one
/// inlier is a line of length 0.
std::vector<DetectedLine> SeenPieces(const LineFit& fit, std::vector<double> t,
                                     const LineDetectionConfig& c) {
    std::sort(t.begin(), t.end());
    std::vector<DetectedLine> pieces;
    std::size_t first = 0;
    for (std::size_t k = 1; k <= t.size(); ++k) {
        if (k < t.size() && t[k] - t[k - 1] <= c.max_seen_gap_m) continue;
        pieces.push_back(LinePiece(fit, t[first], t[k - 1], k - first));
        first = k;
    }
    return pieces;
}

/// Grows a seed run into a line: refit by total least squares, gather the inliers of the fit,
/// keep the gap-free run that continues the seed, until it stops changing. Empty when the run
/// falls below the line thresholds; several pieces when it has unseen gaps (SeenPieces).
std::vector<DetectedLine> GrowLine(Workspace& ws, Indices run, const LineDetectionConfig& c) {
    for (int iteration = 0; iteration < 4; ++iteration) {
        const LineFit fit = FitLine(ws.points, run);
        Indices next =
            BestOverlap(SplitRuns(ws, fit, Gather(ws, fit, c.inlier_distance_m), c), run);
        if (next.size() < static_cast<std::size_t>(c.min_line_points)) return {};
        const bool stable = next.size() == run.size();
        run = std::move(next);
        if (stable) break;
    }
    const LineFit fit = FitLine(ws.points, run);
    std::vector<double> t;
    t.reserve(run.size());
    for (std::size_t i : run) t.push_back(fit.Along(ws.points[i]));
    const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
    if (*hi - *lo < c.min_line_length_m) return {};
    for (std::size_t i : run) ws.used[i] = 1;
    return SeenPieces(fit, std::move(t), c);
}

/// One Hough round: every peak, strongest first, seeds lines on the points still unexplained.
std::size_t HoughRound(Workspace& ws, const LineDetectionConfig& c,
                       std::vector<DetectedLine>& lines) {
    std::size_t accepted = 0;
    for (const cv::Vec3d& peak : HoughPeaks(ws, c)) {
        LineFit coarse;
        const double theta = peak[2];
        coarse.centroid = peak[1] * Eigen::Vector2d(std::cos(theta), std::sin(theta));
        coarse.direction = Eigen::Vector2d(-std::sin(theta), std::cos(theta));
        for (Indices& run : SplitRuns(ws, coarse, Gather(ws, coarse, c.inlier_distance_m), c)) {
            std::erase_if(run, [&](std::size_t i) { return ws.used[i] != 0; });
            if (run.size() < static_cast<std::size_t>(c.min_line_points)) continue;
            const std::vector<DetectedLine> pieces = GrowLine(ws, std::move(run), c);
            lines.insert(lines.end(), pieces.begin(), pieces.end());
            accepted += pieces.empty() ? 0 : 1;
        }
    }
    return accepted;
}

/// Points not on a line that still lie next to one (its ends, its noise) are explained by it.
std::vector<Eigen::Vector2d> Leftovers(const Workspace& ws, const std::vector<DetectedLine>& lines,
                                       double tolerance) {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < ws.points.size(); ++i) {
        if (ws.used[i]) continue;
        const bool near_line = std::any_of(lines.begin(), lines.end(), [&](const DetectedLine& l) {
            return geometry::DistanceToSegment(ws.points[i], l.a_m, l.b_m) <= tolerance;
        });
        if (!near_line) out.push_back(ws.points[i]);
    }
    return out;
}

}  // namespace

LineDetectionResult DetectLines(const Slice2D& slice, const LineDetectionConfig& config) {
    LineDetectionResult result;
    result.input_points = slice.size();
    Workspace ws;
    FillDecimated(slice, config.decimation_cell_m, ws);
    result.hough_points = ws.points.size();

    std::vector<DetectedLine> lines;  // in coordinates relative to the viewpoint
    for (int round = 0; round < config.max_rounds; ++round) {
        ++result.hough_rounds;
        if (HoughRound(ws, config, lines) == 0) break;
    }
    SnapCorners(lines, config);
    ClusterResult clusters =
        ClusterPoints(Leftovers(ws, lines, 1.5 * config.inlier_distance_m), config);
    result.unexplained_points = clusters.unclustered;
    lines.insert(lines.end(), clusters.points.begin(), clusters.points.end());
    // Lines of positive length first (pieces of one inlier are lines of length 0).
    std::stable_partition(lines.begin(), lines.end(),
                          [](const DetectedLine& l) { return !l.IsPoint(); });

    for (DetectedLine& line : lines) {
        line.a_m += slice.viewpoint.position_m;
        line.b_m += slice.viewpoint.position_m;
    }
    result.lines = std::move(lines);
    return result;
}

}  // namespace ariadne::mapping
