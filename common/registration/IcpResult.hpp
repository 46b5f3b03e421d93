#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/FreeSpace.hpp"

namespace ariadne::registration {

/// Outcome of one registration.
enum class IcpStatus : std::uint8_t {
    kConverged,      ///< steps fell below the convergence thresholds at the final distance
    kMaxIterations,  ///< iteration limit reached first: the estimate may be usable, check rmse
    kTooFewPoints,   ///< source or target below IcpConfig::min_source_points
    kTooFewCorrespondences,  ///< too few correspondences (or final inlier fraction too low)
    kDiverged,               ///< non-finite pose or a correction beyond the configured limits
    kInvalidConfig,  ///< Validate(IcpConfig) failed, or point-to-plane without target normals
    /// The estimate contradicts what the source's scanner saw: too many target surfaces lie in
    /// the space it saw through (FreeSpaceConfig::max_contradiction): a wrong local minimum.
    kInconsistent,
};

/// "converged", "max_iterations", ...
std::string ToString(IcpStatus status);

/// Result of AlignIcp (small_gicp's RegistrationResult plus the constraint analysis).
struct IcpResult {
    /// The estimate, mapping source coordinates into the target frame. When the registration
    /// failed (any status but kConverged and kMaxIterations) this is the initial guess.
    Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
    IcpStatus status = IcpStatus::kTooFewPoints;
    bool converged = false;  ///< status == kConverged
    int iterations = 0;      ///< closed-form/Gauss-Newton iterations done
    int ceres_rounds = 0;    ///< Ceres refinement rounds done
    /// The period (iterations) of the association cycle the fine iterations ended in
    /// (IcpConfig::cycle_window); 0 when they converged by the step thresholds or did not end.
    int association_cycle = 0;
    std::size_t num_source_points = 0;
    std::size_t num_inliers = 0;   ///< correspondences within final_max_distance_m at the estimate
    double inlier_fraction = 0.0;  ///< num_inliers / num_source_points
    double rmse_m = 0.0;           ///< RMS of the metric's residuals over the inliers, m
    /// Per-direction constraint of the final point-to-plane normal equations.
    ConstraintAnalysis constraint;
    /// True when the final analysis found degenerate directions (and handle_degeneracy is on):
    /// the steps then kept the initial guess along them.
    bool kept_guess_in_degenerate_directions = false;
    /// True when the correspondences obeyed the facing rule (IcpConfig::facing_rule on, source
    /// and target normals given); false when the rule could not be applied.
    bool facing_applied = false;
    /// Information (inverse covariance) of T_target_source for a right perturbation
    /// T_target_source * Exp([dt; dtheta]) (dt in m in the source frame, dtheta in rad):
    /// the weighted Gauss-Newton Hessian over sigma^2, sigma = max(rmse, min_residual_sigma_m).
    Matrix6d information = Matrix6d::Zero();
    /// The free-space check of the estimate (RejectIfContradicted; not run by AlignIcp itself):
    /// filled also when it rejected the estimate, for the record.
    FreeSpaceCheck free_space;
    /// True when this is AlignIcpChecked's second attempt (without the coarse phase), taken
    /// because the first ended kInconsistent or kMaxIterations.
    bool retried = false;
    std::string message;  ///< one line for people: what happened and why
};

}  // namespace ariadne::registration
