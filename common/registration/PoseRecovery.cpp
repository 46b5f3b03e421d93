#include "registration/PoseRecovery.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/Transform3.hpp"
#include "registration/EveryNth.hpp"
#include "registration/FreeSpace.hpp"
#include "registration/IcpSteps.hpp"

namespace ariadne::registration {
namespace {

/// A start pose of the search and its coarse score.
struct Hypothesis {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    double dx_m = 0.0, dy_m = 0.0, dyaw_rad = 0.0;  // offset from the guess (map frame)
    double score = 0.0;
};

/// The guess moved by (dx, dy) in the map frame and turned by dyaw about its own z axis.
Eigen::Isometry3d Offset(const Eigen::Isometry3d& guess, double dx, double dy, double dyaw) {
    Eigen::Isometry3d T = guess;
    T.linear() = guess.linear() * Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()).matrix();
    T.translation() += Eigen::Vector3d(dx, dy, 0.0);
    return T;
}

using Subsample = PointsWithNormals;  // every n-th source point (and normal)

/// The share of the subsample with a (facing) target point within the coarse distance at T.
double Score(const Subsample& sub, const CorrespondenceFinder& finder, const Eigen::Isometry3d& T,
             const IcpConfig& icp, const PoseRecoveryConfig& config,
             std::vector<Eigen::Vector3d>& q, std::vector<Eigen::Vector3d>& n,
             std::vector<Correspondence>& matches) {
    q.resize(sub.points.size());
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = T * sub.points[i];
    if (icp.facing_rule && !sub.normals.empty() && finder.HasNormals()) {
        n.resize(sub.normals.size());
        for (std::size_t i = 0; i < n.size(); ++i) n[i] = T.linear() * sub.normals[i];
        finder.FindFacingCorrespondences(q, n, config.coarse_distance_m,
                                         std::cos(icp.max_facing_angle_rad), matches);
    } else {
        finder.FindCorrespondences(q, config.coarse_distance_m, matches);
    }
    return q.empty() ? 0.0 : static_cast<double>(matches.size()) / static_cast<double>(q.size());
}

/// All start poses within the searched errors, scored, best first.
std::vector<Hypothesis> ScoredHypotheses(const Subsample& sub, const CorrespondenceFinder& finder,
                                         const Eigen::Isometry3d& guess, double t_max,
                                         double yaw_max, const IcpConfig& icp,
                                         const PoseRecoveryConfig& config) {
    std::vector<Hypothesis> all;
    const int nt = static_cast<int>(std::floor(t_max / config.translation_step_m));
    const int ny = static_cast<int>(std::floor(yaw_max / config.yaw_step_rad));
    std::vector<Eigen::Vector3d> q, n;
    std::vector<Correspondence> matches;
    for (int i = -nt; i <= nt; ++i) {
        for (int j = -nt; j <= nt; ++j) {
            const double dx = i * config.translation_step_m, dy = j * config.translation_step_m;
            if (std::hypot(dx, dy) > t_max + 1e-9) continue;
            for (int k = -ny; k <= ny; ++k) {
                Hypothesis h{Offset(guess, dx, dy, k * config.yaw_step_rad), dx, dy,
                             k * config.yaw_step_rad, 0.0};
                h.score = Score(sub, finder, h.T, icp, config, q, n, matches);
                all.push_back(h);
            }
        }
    }
    // Best first; ties go to the start nearest the guess (the odometry is the prior).
    std::stable_sort(all.begin(), all.end(), [](const Hypothesis& a, const Hypothesis& b) {
        if (a.score != b.score) return a.score > b.score;
        return std::hypot(a.dx_m, a.dy_m) + std::abs(a.dyaw_rad) <
               std::hypot(b.dx_m, b.dy_m) + std::abs(b.dyaw_rad);
    });
    return all;
}

/// Drops the hypotheses among the best free_space_candidates that the source's view of free
/// space contradicts (margin one grid step), and all after them; returns how many it dropped.
int DropContradicted(std::vector<Hypothesis>& sorted, const CheckedTarget& target,
                     const SourceRangeImage* view, const IcpConfig& icp,
                     const PoseRecoveryConfig& config) {
    sorted.resize(std::min(sorted.size(), static_cast<std::size_t>(config.free_space_candidates)));
    if (view == nullptr || !icp.free_space.enabled) return 0;
    const std::size_t before = sorted.size();
    std::erase_if(sorted, [&](const Hypothesis& h) {
        const FreeSpaceCheck c = CheckFreeSpace(*view, target.points, target.normals, h.T,
                                                config.translation_step_m, icp.free_space);
        return c.available && c.contradiction > icp.free_space.max_contradiction;
    });
    return static_cast<int>(before - sorted.size());
}

/// The best max_starts hypotheses at least one grid step apart (in position or heading).
std::vector<Hypothesis> DistinctStarts(const std::vector<Hypothesis>& sorted,
                                       const PoseRecoveryConfig& config) {
    std::vector<Hypothesis> starts;
    for (const Hypothesis& h : sorted) {
        if (static_cast<int>(starts.size()) >= config.max_starts || h.score <= 0.0) break;
        const bool near = std::any_of(starts.begin(), starts.end(), [&](const Hypothesis& s) {
            return std::hypot(h.dx_m - s.dx_m, h.dy_m - s.dy_m) <
                       config.translation_step_m * 1.01 &&
                   std::abs(h.dyaw_rad - s.dyaw_rad) < config.yaw_step_rad * 1.01;
        });
        if (!near) starts.push_back(h);
    }
    return starts;
}

/// The pose's offset from the guess within the searched errors (one grid step of slack).
bool WithinSearch(const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, double t_max,
                  double yaw_max, const PoseRecoveryConfig& config) {
    const geometry::PoseError e = geometry::ComparePoses(guess, T);
    return e.translation_m <= t_max + config.translation_step_m &&
           e.rotation_rad <= yaw_max + config.yaw_step_rad;
}

/// Converged, and the free-space check (when it ran) within the recovery's stricter share.
bool Passes(const IcpResult& r, const IcpConfig& icp, const PoseRecoveryConfig& config) {
    if (!r.converged) return false;
    return !r.free_space.available ||
           r.free_space.contradiction <=
               config.max_contradiction_share * icp.free_space.max_contradiction;
}

/// True when `other` lies elsewhere than `best` along best's constrained directions.
bool Elsewhere(const IcpResult& best, const IcpResult& other, const PoseRecoveryConfig& config) {
    const Eigen::Isometry3d& Tb = best.T_target_source;
    Vector6d d = IncrementOf(other.T_target_source * Tb.inverse(), Tb.translation());
    if (best.constraint.available) d = ProjectToConstrained(d, best.constraint);
    return d.head<3>().norm() > config.ambiguity_translation_m ||
           d.tail<3>().norm() > config.ambiguity_rotation_rad;
}

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0,
                   double e = 0.0) {
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer), fmt, a, b, c, d, e);
    return buffer;
}

/// The accepted result with the guess kept along its unconstrained directions: when keeping
/// them moves the estimate (the search moved it along them), ICP at the final distance from the
/// guess corrected along the constrained directions only.
IcpResult KeepGuessAlongDegenerate(const IcpResult& best,
                                   const std::vector<Eigen::Vector3d>& source_points,
                                   const std::vector<Eigen::Vector3d>& source_normals,
                                   const CheckedTarget& target, const SourceRangeImage* view,
                                   const Eigen::Isometry3d& guess, const IcpConfig& icp) {
    if (!best.kept_guess_in_degenerate_directions) return best;
    const Vector6d correction =
        IncrementOf(best.T_target_source * guess.inverse(), guess.translation());
    const Eigen::Isometry3d start =
        ApplyIncrement(guess, ProjectToConstrained(correction, best.constraint));
    const geometry::PoseError e = geometry::ComparePoses(start, best.T_target_source);
    if (e.translation_m < icp.final_max_distance_m * 0.01 && e.rotation_rad < 1e-3) return best;
    IcpConfig fine = icp;
    fine.initial_max_distance_m = fine.final_max_distance_m;
    return AlignIcpChecked(source_points, source_normals, target, view, start, fine);
}

}  // namespace

PoseRecovery RecoverPose(const std::vector<Eigen::Vector3d>& source_points,
                         const std::vector<Eigen::Vector3d>& source_normals,
                         const CheckedTarget& target, const SourceRangeImage* view,
                         const Eigen::Isometry3d& guess, const GuessBound& bound,
                         const IcpConfig& icp, const PoseRecoveryConfig& config) {
    PoseRecovery out;
    out.attempted = true;
    out.bound = bound;
    const double t_max =
        std::clamp(bound.translation_m, config.min_translation_m, config.max_translation_m);
    const double yaw_max = std::clamp(bound.yaw_rad, config.min_yaw_rad, config.max_yaw_rad);
    out.searched_translation_m = t_max;
    out.searched_yaw_rad = yaw_max;
    const std::size_t stride = StrideFor(source_points.size(), config.coarse_points);
    const Subsample sub = EveryNth(source_points, source_normals, stride);
    std::vector<Hypothesis> sorted =
        ScoredHypotheses(sub, target.finder, guess, t_max, yaw_max, icp, config);
    out.hypotheses = sorted.size();
    out.best_score = sorted.empty() ? 0.0 : sorted.front().score;
    out.contradicted = DropContradicted(sorted, target, view, icp, config);
    // Each start only refines locally: its correspondences start at 1.5 grid steps (the truth
    // lies within 0.71 steps of the nearest start) and its correction stays within two.
    IcpConfig local = icp;
    local.initial_max_distance_m = std::clamp(1.5 * config.translation_step_m,
                                              icp.final_max_distance_m, icp.initial_max_distance_m);
    local.max_correction_translation_m = 2.0 * config.translation_step_m;
    local.max_correction_rotation_rad = 2.0 * config.yaw_step_rad + 0.05;
    std::vector<IcpResult> passing;
    for (const Hypothesis& h : DistinctStarts(sorted, config)) {
        IcpResult r = AlignIcpChecked(source_points, source_normals, target, view, h.T, local);
        ++out.starts;
        if (Passes(r, icp, config) &&
            WithinSearch(guess, r.T_target_source, t_max, yaw_max, config))
            passing.push_back(std::move(r));
    }
    out.passed = static_cast<int>(passing.size());
    const std::string searched = Format(
        "searched %.2f m / %.1f deg around the guess (odometry %.1f m, %.1f rad since the "
        "last registered scan): ",
        t_max, yaw_max * 180.0 / std::numbers::pi, bound.distance_m, bound.turn_rad);
    const std::string counts =
        Format(
            "%.0f hypotheses (best coarse share %.2f), %.0f of the best %.0f contradicted by "
            "free space, ",
            static_cast<double>(out.hypotheses), out.best_score, out.contradicted,
            config.free_space_candidates) +
        Format("%.0f starts, %.0f passed", out.starts, out.passed);
    if (passing.empty()) {
        out.message = searched + counts + "; none passed, the guess is kept";
        return out;
    }
    std::sort(passing.begin(), passing.end(), [](const IcpResult& a, const IcpResult& b) {
        return a.inlier_fraction > b.inlier_fraction;
    });
    const IcpResult& best = passing.front();
    for (std::size_t i = 1; i < passing.size(); ++i) {
        if (passing[i].inlier_fraction >= config.ambiguity_inlier_ratio * best.inlier_fraction &&
            Elsewhere(best, passing[i], config)) {
            out.message =
                searched + counts +
                Format(
                    "; ambiguous: poses %.2f m apart with %.0f%% and %.0f%% inliers, "
                    "the guess is kept",
                    (passing[i].T_target_source.translation() - best.T_target_source.translation())
                        .norm(),
                    100.0 * best.inlier_fraction, 100.0 * passing[i].inlier_fraction);
            return out;
        }
    }
    IcpResult accepted =
        KeepGuessAlongDegenerate(best, source_points, source_normals, target, view, guess, icp);
    if (!Passes(accepted, icp, config)) {
        out.message = searched + counts +
                      "; the guess kept along the unconstrained directions did not converge (" +
                      accepted.message + "), the guess is kept";
        return out;
    }
    const geometry::PoseError moved = geometry::ComparePoses(guess, accepted.T_target_source);
    out.recovered = true;
    out.icp = std::move(accepted);
    out.message = searched + counts +
                  Format("; recovered %.2f m / %.1f deg from the guess", moved.translation_m,
                         moved.rotation_rad * 180.0 / std::numbers::pi);
    return out;
}

std::vector<std::string> Validate(const PoseRecoveryConfig& c) {
    std::vector<std::string> errors = Validate(c.odometry);
    if (!(c.min_translation_m >= 0.0 && c.max_translation_m >= c.min_translation_m))
        errors.push_back("recovery translation range must satisfy 0 <= min <= max");
    if (!(c.min_yaw_rad >= 0.0 && c.max_yaw_rad >= c.min_yaw_rad))
        errors.push_back("recovery yaw range must satisfy 0 <= min <= max");
    if (!(c.translation_step_m > 0.0) || !(c.yaw_step_rad > 0.0))
        errors.push_back("recovery steps must be > 0");
    if (c.coarse_points < 10) errors.push_back("recovery coarse_points must be at least 10");
    if (!(c.coarse_distance_m > 0.0)) errors.push_back("recovery coarse_distance_m must be > 0");
    if (c.free_space_candidates < 1)
        errors.push_back("recovery free_space_candidates must be at least 1");
    if (c.max_starts < 1) errors.push_back("recovery max_starts must be at least 1");
    if (!(c.max_contradiction_share > 0.0 && c.max_contradiction_share <= 1.0))
        errors.push_back("recovery max_contradiction_share must be in (0, 1]");
    if (!(c.ambiguity_inlier_ratio > 0.0 && c.ambiguity_inlier_ratio <= 1.0))
        errors.push_back("recovery ambiguity_inlier_ratio must be in (0, 1]");
    return errors;
}

}  // namespace ariadne::registration
