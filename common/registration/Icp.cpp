#include "registration/Icp.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <utility>

#include "geometry/Transform3.hpp"
#include "registration/CeresRefinement.hpp"
#include "registration/EveryNth.hpp"
#include "registration/IcpSteps.hpp"

namespace ariadne::registration {
namespace {

/// The source: points (source frame, m) and their oriented unit normals (source frame; empty when
/// unknown, zero vectors for points without one).
struct SourceView {
    const std::vector<Eigen::Vector3d>& points;
    const std::vector<Eigen::Vector3d>& normals;
    std::size_t size() const { return points.size(); }
};

struct IcpState {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    double distance_m = 0.0;
    std::vector<Eigen::Vector3d> source_target;   // the source at T
    std::vector<Eigen::Vector3d> normals_target;  // its normals at T (facing rule only)
    std::vector<Correspondence> matches;
    std::vector<Correspondence> previous_matches;  // the association before `matches`
    // What `matches` was computed for: an association is reused when nothing changed.
    const std::vector<Eigen::Vector3d>* associated_source = nullptr;
    Eigen::Matrix4d associated_T = Eigen::Matrix4d::Zero();
    double associated_distance_m = -1.0;
};

/// Tuning constant of the kernel for 95 % efficiency at Gaussian residuals (in units of sigma).
double TuningConstant(RobustLoss loss) { return loss == RobustLoss::kCauchy ? 2.385 : 1.345; }

/// The kernel's scale from the gate alone at correspondence distance d (IcpConfig::
/// graduated_loss): d while it shrinks, d/3 at the final distance. The constraint analysis
/// weights the pairs with it: which directions the overlap's surfaces constrain is a question of
/// geometry, not of how tightly the residuals are fitted.
double GateScale(const IcpConfig& config, double distance_m) {
    if (config.loss_scale_m > 0.0) return config.loss_scale_m;
    const bool shrinking = distance_m > config.final_max_distance_m;
    return config.graduated_loss && shrinking ? distance_m : distance_m / 3.0;
}

/// The robust kernel's scale of the steps at correspondence distance d: GateScale, or where that
/// is d/3, the sensor's min(d/3, c sqrt(2) noise_sigma_m) when the noise is known
/// (IcpConfig::noise_sigma_m).
double KernelScale(const IcpConfig& config, double distance_m) {
    const double gate = GateScale(config, distance_m);
    const bool shrinking = distance_m > config.final_max_distance_m;
    const bool third = config.loss_scale_m <= 0.0 && !(config.graduated_loss && shrinking);
    if (!third || config.noise_sigma_m <= 0.0) return gate;
    return std::min(gate, TuningConstant(config.loss) * std::numbers::sqrt2 * config.noise_sigma_m);
}

/// True when the steps' kernel differs from the analysis' (a known sensor noise).
bool NoiseScaled(const IcpConfig& config, double distance_m) {
    return KernelScale(config, distance_m) != GateScale(config, distance_m);
}

/// True when the facing rule applies: on, with source and target normals.
bool FacingApplies(const SourceView& source, const CorrespondenceFinder& target,
                   const IcpConfig& config) {
    return config.facing_rule && !source.normals.empty() && target.HasNormals();
}

/// Step 1: nearest neighbours within d_k; with the facing rule, the nearest target point whose
/// oriented normal n_t satisfies (R n_s) . n_t >= cos(max_facing_angle) (Faces()).
void DataAssociation(const SourceView& source, const CorrespondenceFinder& target,
                     const IcpConfig& config, IcpState& s) {
    const bool same_source = s.associated_source == &source.points;
    if (same_source && s.associated_distance_m == s.distance_m && s.associated_T == s.T.matrix()) {
        return;  // e.g. the final analysis and statistics at an unchanged estimate
    }
    // The last association of these points warm-starts this one (same result, less search).
    std::swap(s.previous_matches, s.matches);
    const std::vector<Correspondence>* previous = same_source ? &s.previous_matches : nullptr;
    s.associated_source = &source.points;
    s.associated_T = s.T.matrix();
    s.associated_distance_m = s.distance_m;
    s.source_target.resize(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) s.source_target[i] = s.T * source.points[i];
    if (!FacingApplies(source, target, config)) {
        target.FindCorrespondences(s.source_target, s.distance_m, s.matches, previous);
        return;
    }
    const Eigen::Matrix3d R = s.T.linear();
    s.normals_target.resize(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) s.normals_target[i] = R * source.normals[i];
    target.FindFacingCorrespondences(s.source_target, s.normals_target, s.distance_m,
                                     std::cos(config.max_facing_angle_rad), s.matches, previous);
}

ConstraintAnalysis Analyze(const LinearSystem& system, const IcpConfig& config) {
    return AnalyzeConstraint(system.H.topLeftCorner<3, 3>(), system.rotation_structure,
                             system.weight_sum, config.degeneracy_threshold);
}

/// One ICP step at the current association; returns the increment (IcpSteps.hpp coordinates).
/// The degenerate directions come from this association's analysis, or from `locked` when set.
Vector6d ComputeStep(const IcpState& s, bool has_normals, const IcpConfig& config,
                     const ConstraintAnalysis* locked) {
    const Eigen::Vector3d c = s.T.translation();
    const double scale = KernelScale(config, s.distance_m);
    LinearSystem system;
    if (has_normals)
        system = BuildPointToPlaneSystem(s.source_target, s.matches, c, config.loss, scale);
    ConstraintAnalysis fresh;
    if (!locked && config.handle_degeneracy && system.used >= 6) {
        fresh = has_normals && NoiseScaled(config, s.distance_m)
                    ? Analyze(BuildPointToPlaneSystem(s.source_target, s.matches, c, config.loss,
                                                      GateScale(config, s.distance_m)),
                              config)
                    : Analyze(system, config);
    }
    const ConstraintAnalysis& analysis = locked ? *locked : fresh;
    if (config.method == IcpMethod::kPointToPlane)
        return SolveConstrained(system.H, system.g, analysis);
    const Eigen::Isometry3d delta_T =
        SolvePointToPoint(s.source_target, s.matches, config.loss, scale);
    return ProjectToConstrained(IncrementOf(delta_T, c), analysis);
}

bool Diverged(const Eigen::Isometry3d& guess, const Eigen::Isometry3d& T, const IcpConfig& config) {
    if (!T.matrix().allFinite()) return true;
    const geometry::PoseError e = geometry::ComparePoses(guess, T);
    return e.translation_m > config.max_correction_translation_m ||
           e.rotation_rad > config.max_correction_rotation_rad;
}

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer), fmt, a, b, c);
    return buffer;
}

/// Fills the final statistics (step 5) from an association at the final distance.
void FinalStatistics(const SourceView& source, const CorrespondenceFinder& target,
                     const IcpConfig& config, IcpState& s, IcpResult& result) {
    s.distance_m = config.final_max_distance_m;
    DataAssociation(source, target, config, s);
    result.num_inliers = s.matches.size();
    result.inlier_fraction = source.size() == 0 ? 0.0
                                                : static_cast<double>(s.matches.size()) /
                                                      static_cast<double>(source.size());
    double sum2 = 0.0;
    for (const Correspondence& m : s.matches) {
        const bool plane =
            config.method == IcpMethod::kPointToPlane && m.target_normal.squaredNorm() > 0.5;
        const double r = plane
                             ? m.target_normal.dot(s.source_target[m.source_index] - m.target_point)
                             : std::sqrt(m.distance2);
        sum2 += r * r;
    }
    result.rmse_m =
        s.matches.empty() ? 0.0 : std::sqrt(sum2 / static_cast<double>(s.matches.size()));
    if (!target.HasNormals()) return;
    const LinearSystem system =
        BuildPointToPlaneSystem(s.source_target, s.matches, s.T.translation(), config.loss,
                                GateScale(config, s.distance_m));
    if (system.used < 6) return;
    result.constraint = Analyze(system, config);
    // Information for a right perturbation T Exp([e_t; e_r]): the increment of IcpSteps.hpp is
    // [t; omega] = blockdiag(R, R) [e_t; e_r], so H_right = A^T H A with A = blockdiag(R, R).
    const double sigma = std::max(result.rmse_m, config.min_residual_sigma_m);
    Matrix6d A = Matrix6d::Zero();
    A.topLeftCorner<3, 3>() = s.T.linear();
    A.bottomRightCorner<3, 3>() = s.T.linear();
    result.information = A.transpose() * system.H * A / (sigma * sigma);
}

bool Fail(IcpResult& result, IcpStatus status, std::string message) {
    result.status = status;
    result.converged = false;
    result.message = std::move(message);
    return false;
}

bool CheckInputs(const SourceView& source, const CorrespondenceFinder& target,
                 const IcpConfig& config, IcpResult& result) {
    const std::vector<std::string> errors = Validate(config);
    if (!errors.empty())
        return Fail(result, IcpStatus::kInvalidConfig,
                    "invalid ICP configuration: " + errors.front());
    if (config.method == IcpMethod::kPointToPlane && !target.HasNormals()) {
        return Fail(result, IcpStatus::kInvalidConfig, "point-to-plane ICP needs target normals");
    }
    if (source.size() < config.min_source_points || target.size() < config.min_source_points) {
        return Fail(result, IcpStatus::kTooFewPoints,
                    Format("too few points: source %.0f, target %.0f, need %.0f",
                           static_cast<double>(source.size()), static_cast<double>(target.size()),
                           static_cast<double>(config.min_source_points)));
    }
    return true;
}

/// The association's fingerprint: its pairs (source index, target point), hashed.
std::uint64_t AssociationFingerprint(const std::vector<Correspondence>& matches) {
    std::uint64_t h = 1469598103934665603ULL ^ matches.size();
    const auto mix = [&h](std::uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    };
    for (const Correspondence& m : matches) {
        mix(m.source_index);
        for (int k = 0; k < 3; ++k) mix(std::bit_cast<std::uint64_t>(m.target_point[k]));
    }
    return h;
}

/// The associations and estimates of the last iterations at the final distance
/// (IcpConfig::cycle_window): finds the period of an association cycle.
class CycleDetector {
  public:
    explicit CycleDetector(const IcpConfig& config) : config_(config) {}

    /// Records this iteration's association (at estimate T); returns the lag (>= 2) of an
    /// earlier iteration with the same association and the same estimate, or 0.
    int Record(const std::vector<Correspondence>& matches, const Eigen::Isometry3d& T) {
        if (config_.cycle_window < 2) return 0;
        const std::uint64_t fingerprint = AssociationFingerprint(matches);
        int period = 0;
        const int n = static_cast<int>(history_.size());
        for (int lag = 2; lag <= std::min(n, config_.cycle_window) && period == 0; ++lag) {
            const auto& [f, T_then] = history_[static_cast<std::size_t>(n - lag)];
            const geometry::PoseError e = geometry::ComparePoses(T_then, T);
            if (f == fingerprint && e.translation_m < config_.convergence_translation_m &&
                e.rotation_rad < config_.convergence_rotation_rad)
                period = lag;
        }
        history_.emplace_back(fingerprint, T);
        return period;
    }

  private:
    const IcpConfig& config_;
    std::vector<std::pair<std::uint64_t, Eigen::Isometry3d>> history_;
};

/// Steps 1-3; returns false (result filled) on failure.
/// `looseness` multiplies the convergence thresholds (the coarse phase stops early).
bool Iterate(const SourceView& source, const CorrespondenceFinder& target,
             const Eigen::Isometry3d& guess, const IcpConfig& config,
             const ConstraintAnalysis* locked, IcpState& s, IcpResult& result,
             double looseness = 1.0) {
    Vector6d previous_raw = Vector6d::Zero();
    double previous_scale = 1.0;
    CycleDetector cycles(config);
    result.association_cycle = 0;
    for (int k = 0; k < config.max_iterations; ++k) {
        DataAssociation(source, target, config, s);
        if (s.matches.size() < config.min_correspondences) {
            return Fail(result, IcpStatus::kTooFewCorrespondences,
                        Format("only %.0f correspondences within %.3f m at iteration %.0f",
                               static_cast<double>(s.matches.size()), s.distance_m, k));
        }
        if (s.distance_m <= config.final_max_distance_m) {
            result.association_cycle = cycles.Record(s.matches, s.T);
            if (result.association_cycle > 0) {
                result.status = IcpStatus::kConverged;  // the steps would only repeat the cycle
                return true;
            }
        }
        const Vector6d raw = ComputeStep(s, target.HasNormals(), config, locked);  // step 2
        const ControlledStep step = config.step_control
                                        ? ControlStep(raw, previous_raw, previous_scale,
                                                      s.distance_m <= config.final_max_distance_m)
                                        : ControlledStep{raw, 1.0};
        const Vector6d& delta = step.delta;
        previous_raw = raw;
        previous_scale = step.scale;
        s.T = ApplyIncrement(s.T, delta);
        ++result.iterations;
        if (Diverged(guess, s.T, config)) {
            return Fail(
                result, IcpStatus::kDiverged,
                Format("diverged at iteration %.0f: the correction exceeds %.2f m / %.1f deg", k,
                       config.max_correction_translation_m,
                       config.max_correction_rotation_rad * 180.0 / std::numbers::pi));
        }
        const bool at_final = s.distance_m <= config.final_max_distance_m;
        const Vector6d& moved = delta.norm() < raw.norm() ? delta : raw;  // extrapolation aside
        if (at_final && moved.head<3>().norm() < looseness * config.convergence_translation_m &&
            moved.tail<3>().norm() < looseness * config.convergence_rotation_rad) {
            result.status = IcpStatus::kConverged;
            return true;
        }
        s.distance_m =
            std::max(config.final_max_distance_m, s.distance_m * config.distance_shrink_factor);
    }
    result.status = IcpStatus::kMaxIterations;
    return true;
}

/// Coarse phase: every coarse_stride-th source point until the steps are below
/// coarse_looseness times the thresholds at the final distance. Most iterations of a far start
/// are spent here, at a fraction of the cost; the full cloud then takes a few steps.
bool CoarsePhase(const SourceView& source, const CorrespondenceFinder& target,
                 const Eigen::Isometry3d& guess, const IcpConfig& config, IcpState& s,
                 IcpResult& result) {
    const std::size_t stride = static_cast<std::size_t>(std::max(1, config.coarse_stride));
    if (stride == 1 || source.size() / stride < config.coarse_min_points) return true;
    const PointsWithNormals coarse = EveryNth(source.points, source.normals, stride);
    return Iterate(SourceView{coarse.points, coarse.normals}, target, guess, config, nullptr, s,
                   result, config.coarse_looseness);
}

/// The constraint analysis of the current estimate at the final distance (unavailable without
/// normals or with degeneracy handling off).
ConstraintAnalysis FinalAnalysis(const SourceView& source, const CorrespondenceFinder& target,
                                 const IcpConfig& config, IcpState& s) {
    if (!target.HasNormals() || !config.handle_degeneracy) return {};
    s.distance_m = config.final_max_distance_m;
    DataAssociation(source, target, config, s);
    const LinearSystem system =
        BuildPointToPlaneSystem(s.source_target, s.matches, s.T.translation(), config.loss,
                                GateScale(config, s.distance_m));
    return system.used >= 6 ? Analyze(system, config) : ConstraintAnalysis{};
}

/// Solution remapping of the total correction: directions found degenerate at the end may have
/// drifted during the coarse iterations (wrong matches, poor normals), so the correction
/// T * guess^-1 loses its components along them and the fine iterations re-converge with them
/// locked. The estimate then keeps the guess along the unconstrained directions.
bool RemapTotalCorrection(const SourceView& source, const CorrespondenceFinder& target,
                          const Eigen::Isometry3d& guess, const IcpConfig& config,
                          ConstraintAnalysis& locked, IcpState& s, IcpResult& result) {
    locked = FinalAnalysis(source, target, config, s);
    if (!locked.available || locked.num_degenerate == 0) return true;
    const Vector6d correction = IncrementOf(s.T * guess.inverse(), guess.translation());
    s.T = ApplyIncrement(guess, ProjectToConstrained(correction, locked));
    s.distance_m = config.final_max_distance_m;
    return Iterate(source, target, guess, config, &locked, s, result);
}

void Refine(const SourceView& source, const CorrespondenceFinder& target, const IcpConfig& config,
            const ConstraintAnalysis& locked, IcpState& s, IcpResult& result) {
    s.distance_m = config.final_max_distance_m;
    for (int round = 0; round < config.ceres_rounds; ++round) {
        DataAssociation(source, target, config, s);
        if (s.matches.size() < config.min_correspondences) return;
        const CeresRefinementResult refined = RefineWithCeres(
            s.source_target, s.matches, s.T, locked, config, KernelScale(config, s.distance_m));
        if (!refined.solved) return;
        s.T = refined.T_target_source;
        ++result.ceres_rounds;
    }
}

std::string Describe(const IcpResult& r) {
    std::string msg = ToString(r.status) + Format(" after %.0f iterations (+%.0f Ceres rounds)",
                                                  r.iterations, r.ceres_rounds);
    msg += Format(": %.0f inliers (%.0f%%), rmse %.4f m", static_cast<double>(r.num_inliers),
                  100.0 * r.inlier_fraction, r.rmse_m);
    if (r.association_cycle > 0) {
        msg += Format("; the association cycled with period %.0f at the final distance",
                      r.association_cycle);
    }
    if (r.kept_guess_in_degenerate_directions) {
        msg += "; degenerate geometry: kept the initial guess along " +
               r.constraint.DescribeDegenerate();
    }
    return msg;
}

}  // namespace

std::string ToString(IcpStatus status) {
    switch (status) {
        case IcpStatus::kConverged:
            return "converged";
        case IcpStatus::kMaxIterations:
            return "max_iterations";
        case IcpStatus::kTooFewPoints:
            return "too_few_points";
        case IcpStatus::kTooFewCorrespondences:
            return "too_few_correspondences";
        case IcpStatus::kDiverged:
            return "diverged";
        case IcpStatus::kInvalidConfig:
            return "invalid_config";
        case IcpStatus::kInconsistent:
            return "inconsistent";
    }
    return "unknown";
}

IcpResult AlignIcp(const std::vector<Eigen::Vector3d>& source_points,
                   const CorrespondenceFinder& target, const Eigen::Isometry3d& guess,
                   const IcpConfig& config) {
    return AlignIcp(source_points, {}, target, guess, config);
}

IcpResult AlignIcp(const std::vector<Eigen::Vector3d>& source_points,
                   const std::vector<Eigen::Vector3d>& source_normals,
                   const CorrespondenceFinder& target, const Eigen::Isometry3d& guess,
                   const IcpConfig& config) {
    const std::vector<Eigen::Vector3d> none;
    const SourceView source{source_points,
                            source_normals.size() == source_points.size() ? source_normals : none};
    IcpResult result;
    result.facing_applied = FacingApplies(source, target, config);
    result.T_target_source = guess;
    result.num_source_points = source.size();
    if (!CheckInputs(source, target, config, result)) return result;
    IcpState s;
    s.T = guess;
    s.distance_m = config.initial_max_distance_m;
    ConstraintAnalysis locked;
    if (!CoarsePhase(source, target, guess, config, s, result) ||
        !Iterate(source, target, guess, config, nullptr, s, result) ||
        !RemapTotalCorrection(source, target, guess, config, locked, s, result)) {
        return result;  // failed: T stays the guess
    }
    if (config.ceres_refinement) Refine(source, target, config, locked, s, result);
    result.T_target_source = s.T;
    FinalStatistics(source, target, config, s, result);
    result.converged = result.status == IcpStatus::kConverged;
    result.kept_guess_in_degenerate_directions = config.handle_degeneracy &&
                                                 result.constraint.available &&
                                                 result.constraint.num_degenerate > 0;
    if (result.inlier_fraction < config.min_inlier_fraction) {
        result.T_target_source = guess;
        Fail(result, IcpStatus::kTooFewCorrespondences,
             Format("final inlier fraction %.3f below %.3f (poor overlap)", result.inlier_fraction,
                    config.min_inlier_fraction));
    }
    if (result.message.empty()) result.message = Describe(result);
    if (config.facing_rule && !result.facing_applied) {
        result.message += source.normals.empty() ? "; facing rule not applied: no source normals"
                                                 : "; facing rule not applied: no target normals";
    }
    return result;
}

}  // namespace ariadne::registration
