#include "scan_processing/SurfaceMerger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {
namespace {

// Closest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
double SegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                       const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
    constexpr double kEps = 1e-12;
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0.0, t = 0.0;
    if (a <= kEps && e <= kEps) return r.norm();
    if (a <= kEps) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kEps) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return (p1 + d1 * s - (p2 + d2 * t)).norm();
}

int RayOverlap(const SliceLine& a, const SliceLine& b) {
    return std::min(a.last_ray, b.last_ray) - std::max(a.first_ray, b.first_ray) + 1;
}

// |cos| of the angle between two lines.
double Parallelism(const SliceLine& a, const SliceLine& b) {
    const Eigen::Vector3d da = a.end - a.start, db = b.end - b.start;
    const double norms = da.norm() * db.norm();
    return norms > 0.0 ? std::abs(da.dot(db)) / norms : 0.0;
}

}  // namespace

SurfaceMerger::SurfaceMerger(const SurfaceMergeConfig& config, double pitch_step_rad)
    : config_(config),
      pitch_step_rad_(pitch_step_rad),
      min_parallelism_(std::cos(geometry::DegToRad(config.max_line_angle_deg))),
      sin_min_incidence_(std::sin(geometry::DegToRad(config.min_incidence_deg))) {}

double SurfaceMerger::RmsBound(double range_m) const {
    return config_.plane_rms_m + config_.plane_rms_per_m * range_m;
}

int SurfaceMerger::Root(int track) {
    while (tracks_[static_cast<std::size_t>(track)].parent >= 0) {
        track = tracks_[static_cast<std::size_t>(track)].parent;
    }
    return track;
}

bool SurfaceMerger::Matches(const SliceLine& line, const Track& track, int slice,
                            const Eigen::Vector3d& origin, double& score) const {
    // 1. Neighbourhood in the organised grid: a line of a recent slice sharing rays with this
    // one, and nearly parallel to it: neighbouring fans cut one plane in nearly parallel lines,
    // while two lines meeting at a corner (floor and wall) are coplanar but not parallel.
    double gap_m = std::numeric_limits<double>::infinity();
    for (int id : track.ref_lines) {
        const SliceLine& ref = lines_[static_cast<std::size_t>(id)];
        if (RayOverlap(line, ref) < config_.min_ray_overlap ||
            Parallelism(line, ref) < min_parallelism_)
            continue;
        gap_m = std::min(gap_m, SegmentDistance(line.start, line.end, ref.start, ref.end));
    }
    if (!std::isfinite(gap_m)) return false;
    // 2. Coplanarity: the merged fit stays tight and the new line lies on it, and on the
    // surface's own plane once it has one (so the plane cannot swing to take in a line behind).
    geometry::PointMoments joined = track.moments;
    joined.Add(line.moments);
    const PlaneFit fit = FitPlane(joined);
    const double bound = RmsBound(line.max_range_m);
    if (!fit.valid || fit.rms_m > bound || !LiesOn(line, fit, bound) ||
        (track.has_plane && !LiesOn(line, track.plane, bound))) {
        return false;
    }
    // 3. Proximity: slices k apart leave r * k * dpitch / sin(incidence) between their lines.
    // Grazing incidence excuses a wide gap only when the surface has a plane of its own (two
    // parallel lines always span some plane) and only between neighbouring slices (the rays of
    // a skipped slice crossed that plane and saw something else: free space).
    const Eigen::Vector3d mid = 0.5 * (line.start + line.end);
    const Eigen::Vector3d ray = (mid - origin).normalized();
    const int apart = slice - track.ref_slice;
    const double sin_incidence =
        track.has_plane && apart == 1
            ? std::max(std::abs(track.plane.normal.dot(ray)), sin_min_incidence_)
            : 1.0;
    const double spacing =
        (mid - origin).norm() * pitch_step_rad_ * static_cast<double>(apart) / sin_incidence;
    const double allowed_gap = config_.adjacency_m + config_.adjacency_spacing_factor * spacing;
    if (gap_m > allowed_gap) return false;
    // A surface continues where its nearest line is; the fit breaks ties.
    score = gap_m / allowed_gap + fit.rms_m / bound;
    return true;
}

bool SurfaceMerger::CanJoin(const Track& a, const Track& b, double range_m) const {
    geometry::PointMoments joined = a.moments;
    joined.Add(b.moments);
    const PlaneFit fit = FitPlane(joined);
    const double bound = RmsBound(range_m);
    return fit.valid && fit.rms_m <= bound &&
           std::sqrt(MeanSquaredDistance(a.moments, fit.normal, fit.offset_m)) <= 2.0 * bound &&
           std::sqrt(MeanSquaredDistance(b.moments, fit.normal, fit.offset_m)) <= 2.0 * bound;
}

void SurfaceMerger::UpdatePlane(Track& track) {
    // Lines spread 2 cm across their direction define the plane; fewer are one line's worth.
    constexpr double kMinSpreadM = 0.02;
    track.plane = FitPlane(track.moments);
    track.has_plane =
        track.has_plane || (track.lines.size() >= 2 && track.plane.minor_spread_m >= kMinSpreadM);
}

bool SurfaceMerger::LiesOn(const SliceLine& line, const PlaneFit& plane, double bound) const {
    const double endpoint_bound = config_.endpoint_distance_factor * bound;
    return std::abs(plane.normal.dot(line.start) - plane.offset_m) <= endpoint_bound &&
           std::abs(plane.normal.dot(line.end) - plane.offset_m) <= endpoint_bound &&
           std::sqrt(MeanSquaredDistance(line.moments, plane.normal, plane.offset_m)) <=
               2.0 * bound;
}

void SurfaceMerger::Join(int from, int into) {
    Track& a = tracks_[static_cast<std::size_t>(from)];
    Track& b = tracks_[static_cast<std::size_t>(into)];
    b.moments.Add(a.moments);
    b.lines.insert(b.lines.end(), a.lines.begin(), a.lines.end());
    b.ref_lines.insert(b.ref_lines.end(), a.ref_lines.begin(), a.ref_lines.end());
    b.new_lines.insert(b.new_lines.end(), a.new_lines.begin(), a.new_lines.end());
    b.ref_slice = std::max(a.ref_slice, b.ref_slice);
    UpdatePlane(b);
    a = Track{};
    a.parent = into;
}

void SurfaceMerger::Place(int id, int slice, const Eigen::Vector3d& origin) {
    const SliceLine& line = lines_[static_cast<std::size_t>(id)];
    std::vector<int> matches;
    int best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (int t : open_) {
        double score = 0.0;
        if (tracks_[static_cast<std::size_t>(t)].parent >= 0 ||
            !Matches(line, tracks_[static_cast<std::size_t>(t)], slice, origin, score)) {
            continue;
        }
        matches.push_back(t);
        if (score < best_score) {
            best_score = score;
            best = t;
        }
    }
    if (best < 0) {  // a new surface; it has no reference lines before the next slice
        Track track;
        track.moments = line.moments;
        track.plane = FitPlane(line.moments);
        track.lines = {id};
        track.new_lines = {id};
        track.ref_slice = slice;
        tracks_.push_back(std::move(track));
        open_.push_back(static_cast<int>(tracks_.size()) - 1);
        return;
    }
    Track& target = tracks_[static_cast<std::size_t>(best)];
    target.moments.Add(line.moments);
    target.lines.push_back(id);
    target.new_lines.push_back(id);
    UpdatePlane(target);
    // A line bridging two surfaces (e.g. a floor both sides of an occluder) joins them.
    for (int t : matches) {
        if (t == best || tracks_[static_cast<std::size_t>(t)].parent >= 0) continue;
        if (CanJoin(tracks_[static_cast<std::size_t>(t)], target, line.max_range_m)) Join(t, best);
    }
}

void SurfaceMerger::AddSlice(int slice, const std::vector<SliceLine>& lines,
                             const Eigen::Vector3d& origin) {
    std::erase_if(open_, [&](int t) {
        const Track& track = tracks_[static_cast<std::size_t>(t)];
        return track.parent >= 0 || track.ref_slice < slice - 1 - config_.max_slice_gap;
    });
    for (const SliceLine& line : lines) {
        lines_.push_back(line);
        Place(static_cast<int>(lines_.size()) - 1, slice, origin);
    }
    // This slice's lines become the references for the next ones.
    for (int t : open_) {
        Track& track = tracks_[static_cast<std::size_t>(t)];
        if (track.parent >= 0 || track.new_lines.empty()) continue;
        track.ref_lines = std::move(track.new_lines);
        track.new_lines.clear();
        track.ref_slice = slice;
    }
}

SurfaceMergeResult SurfaceMerger::Finish() {
    SurfaceMergeResult result;
    for (auto& line : lines_) line.surface = -1;
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
        Track& track = tracks_[t];
        if (track.parent >= 0 || static_cast<int>(track.lines.size()) < config_.min_lines) continue;
        std::sort(track.lines.begin(), track.lines.end());
        MergedSurface surface;
        surface.moments = track.moments;
        surface.lines = track.lines;
        for (int id : surface.lines) {
            lines_[static_cast<std::size_t>(id)].surface = static_cast<int>(result.surfaces.size());
        }
        result.surfaces.push_back(std::move(surface));
    }
    result.lines = std::move(lines_);
    lines_.clear();
    tracks_.clear();
    open_.clear();
    return result;
}

}  // namespace ariadne::scan_processing
