#include "registration/detail/IcpPhases.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <utility>

#include "geometry/Transform3.hpp"
#include "registration/CeresRefinement.hpp"
#include "registration/EveryNth.hpp"
#include "registration/detail/AssociationCycle.hpp"
#include "registration/detail/IcpKernel.hpp"

namespace ariadne::registration::detail {
namespace {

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

}  // namespace

ConstraintAnalysis Analyze(const LinearSystem& system, const IcpConfig& config) {
    return AnalyzeConstraint(system.H.topLeftCorner<3, 3>(), system.rotation_structure,
                             system.weight_sum, config.degeneracy_threshold);
}

std::string Format(const char* fmt, double a, double b, double c) {
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer), fmt, a, b, c);
    return buffer;
}

bool Fail(IcpResult& result, IcpStatus status, std::string message) {
    result.status = status;
    result.converged = false;
    result.message = std::move(message);
    return false;
}

bool Iterate(const SourceView& source, const CorrespondenceFinder& target,
             const Eigen::Isometry3d& guess, const IcpConfig& config,
             const ConstraintAnalysis* locked, IcpState& s, IcpResult& result, double looseness) {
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

bool CoarsePhase(const SourceView& source, const CorrespondenceFinder& target,
                 const Eigen::Isometry3d& guess, const IcpConfig& config, IcpState& s,
                 IcpResult& result) {
    const std::size_t stride = static_cast<std::size_t>(std::max(1, config.coarse_stride));
    if (stride == 1 || source.size() / stride < config.coarse_min_points) return true;
    const PointsWithNormals coarse = EveryNth(source.points, source.normals, stride);
    return Iterate(SourceView{coarse.points, coarse.normals}, target, guess, config, nullptr, s,
                   result, config.coarse_looseness);
}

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

}  // namespace ariadne::registration::detail
