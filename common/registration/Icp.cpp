#include "registration/Icp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "registration/IcpSteps.hpp"
#include "registration/detail/IcpAssociation.hpp"
#include "registration/detail/IcpKernel.hpp"
#include "registration/detail/IcpPhases.hpp"

namespace ariadne::registration {
namespace {

using detail::Analyze;
using detail::CoarsePhase;
using detail::DataAssociation;
using detail::FacingApplies;
using detail::Fail;
using detail::Format;
using detail::GateScale;
using detail::IcpState;
using detail::Iterate;
using detail::Refine;
using detail::RemapTotalCorrection;
using detail::SourceView;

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
