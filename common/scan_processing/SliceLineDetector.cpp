#include "scan_processing/SliceLineDetector.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/Angles.hpp"
#include "geometry/PrincipalAxes.hpp"

namespace ariadne::scan_processing {
namespace {

struct Line3 {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

double DistanceToLine(const Line3& line, const Eigen::Vector3d& p) {
    return (p - line.point).cross(line.direction).norm();
}

// Total least squares line through the points behind the moments.
Line3 FitLine(const geometry::PointMoments& moments) {
    return {moments.Mean(), geometry::PrincipalAxesOf(moments).axes.col(2).normalized()};
}

geometry::PointMoments MomentsOf(const SliceProfile& profile, int first, int last) {
    geometry::PointMoments moments;
    for (int i = first; i <= last; ++i)
        moments.Add(profile.points[static_cast<std::size_t>(i)].p_robot);
    return moments;
}

}  // namespace

SliceLineDetector::SliceLineDetector(const LineDetectionConfig& config, double azimuth_step_rad)
    : config_(config), azimuth_step_rad_(azimuth_step_rad) {
    // sin(dphi) / sin(lambda - dphi) for neighbours 1 .. max_missing_rays + 1 rays apart; 0
    // where dphi reaches lambda (always a break).
    const double lambda = geometry::DegToRad(config_.breakpoint_incidence_deg);
    breakpoint_factor_.assign(static_cast<std::size_t>(config_.max_missing_rays) + 2, 0.0);
    for (std::size_t gap = 1; gap < breakpoint_factor_.size(); ++gap) {
        const double dphi = azimuth_step_rad_ * static_cast<double>(gap);
        if (dphi < lambda) breakpoint_factor_[gap] = std::sin(dphi) / std::sin(lambda - dphi);
    }
}

double SliceLineDetector::SplitThreshold(double range_m) const {
    return config_.split_distance_m + config_.split_distance_per_m * range_m;
}

std::vector<SliceLineDetector::Range> SliceLineDetector::Breakpoints(
    const SliceProfile& profile) const {
    // Adaptive breakpoint detector (Borges & Aldon 2004): neighbouring returns belong to one
    // surface when their distance stays below r sin(dphi) / sin(lambda - dphi) + 3 sigma, the
    // gap a surface seen at incidence lambda would leave between two rays dphi apart.
    std::vector<Range> runs;
    const auto& pts = profile.points;
    if (pts.empty()) return runs;
    int first = 0;
    for (int i = 1; i < static_cast<int>(pts.size()); ++i) {
        const auto& prev = pts[static_cast<std::size_t>(i - 1)];
        const auto& cur = pts[static_cast<std::size_t>(i)];
        const auto ray_gap = static_cast<std::size_t>(cur.ray - prev.ray);
        bool split = ray_gap >= breakpoint_factor_.size() || breakpoint_factor_[ray_gap] <= 0.0;
        if (!split) {
            const double d_max =
                prev.range_m * breakpoint_factor_[ray_gap] + 3.0 * config_.range_noise_m;
            split = (cur.p_robot - prev.p_robot).norm() > d_max;
        }
        if (split) {
            runs.push_back({first, i - 1});
            first = i;
        }
    }
    runs.push_back({first, static_cast<int>(pts.size()) - 1});
    return runs;
}

void SliceLineDetector::Split(const SliceProfile& profile, Range range,
                              std::vector<Range>& out) const {
    // Iterative end-point fit: split at the point farthest from the chord while it lies beyond
    // the range-adaptive threshold.
    if (range.last - range.first < 2) {
        out.push_back(range);
        return;
    }
    const auto& pts = profile.points;
    const Eigen::Vector3d a = pts[static_cast<std::size_t>(range.first)].p_robot;
    const Eigen::Vector3d b = pts[static_cast<std::size_t>(range.last)].p_robot;
    const double chord = (b - a).norm();
    if (chord < 1e-9) {
        out.push_back(range);
        return;
    }
    const Line3 line{a, (b - a) / chord};
    int worst = -1;
    double worst_excess = 0.0;
    for (int i = range.first + 1; i < range.last; ++i) {
        const auto& p = pts[static_cast<std::size_t>(i)];
        const double excess = DistanceToLine(line, p.p_robot) - SplitThreshold(p.range_m);
        if (excess > worst_excess) {
            worst_excess = excess;
            worst = i;
        }
    }
    if (worst < 0) {
        out.push_back(range);
        return;
    }
    Split(profile, {range.first, worst}, out);
    Split(profile, {worst + 1, range.last}, out);
}

bool SliceLineDetector::FitsOneLine(const SliceProfile& profile, Range range) const {
    const Line3 line = FitLine(MomentsOf(profile, range.first, range.last));
    for (int i = range.first; i <= range.last; ++i) {
        const auto& p = profile.points[static_cast<std::size_t>(i)];
        if (DistanceToLine(line, p.p_robot) > SplitThreshold(p.range_m)) return false;
    }
    return true;
}

std::vector<SliceLineDetector::Range> SliceLineDetector::MergeCollinear(
    const SliceProfile& profile, const std::vector<Range>& pieces) const {
    // The merge step: end-point fits over-split noisy runs; neighbours that one total least
    // squares line explains within the threshold are joined again.
    std::vector<Range> merged;
    if (pieces.empty()) return merged;
    Range current = pieces.front();
    for (std::size_t k = 1; k < pieces.size(); ++k) {
        const Range joined{current.first, pieces[k].last};
        if (FitsOneLine(profile, joined)) {
            current = joined;
        } else {
            merged.push_back(current);
            current = pieces[k];
        }
    }
    merged.push_back(current);
    return merged;
}

bool SliceLineDetector::MakeLine(const SliceProfile& profile, Range range, SliceLine& line) const {
    const int count = range.last - range.first + 1;
    if (count < config_.min_points) return false;
    line.moments = MomentsOf(profile, range.first, range.last);
    const Line3 fit = FitLine(line.moments);
    const auto& first = profile.points[static_cast<std::size_t>(range.first)];
    const auto& last = profile.points[static_cast<std::size_t>(range.last)];
    line.start = fit.point + fit.direction * fit.direction.dot(first.p_robot - fit.point);
    line.end = fit.point + fit.direction * fit.direction.dot(last.p_robot - fit.point);
    if (line.Length() < config_.min_length_m) return false;
    line.slice = profile.slice;
    line.first_ray = first.ray;
    line.last_ray = last.ray;
    line.num_points = count;
    double sum_sq = 0.0;
    line.max_range_m = 0.0;
    for (int i = range.first; i <= range.last; ++i) {
        const auto& p = profile.points[static_cast<std::size_t>(i)];
        sum_sq += std::pow(DistanceToLine(fit, p.p_robot), 2);
        line.max_range_m = std::max(line.max_range_m, p.range_m);
    }
    line.rms_m = std::sqrt(sum_sq / count);
    return true;
}

std::vector<SliceLine> SliceLineDetector::Detect(const SliceProfile& profile) const {
    std::vector<SliceLine> lines;
    std::vector<Range> pieces;
    for (const Range& run : Breakpoints(profile)) {
        if (run.last - run.first + 1 < config_.min_points) continue;
        pieces.clear();
        Split(profile, run, pieces);
        for (const Range& range : MergeCollinear(profile, pieces)) {
            SliceLine line;
            if (MakeLine(profile, range, line)) lines.push_back(line);
        }
    }
    return lines;
}

}  // namespace ariadne::scan_processing
