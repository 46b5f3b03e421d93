#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/Correspondence.hpp"
#include "registration/RobustLoss.hpp"

/// The per-iteration building blocks of AlignIcp, exposed for tests. All increments use the
/// coordinates of ConstraintAnalysis: delta = [t; omega] moves the current estimate T to
/// T' = [R(omega) R | c + t] with c = T.translation() (the source origin in the target frame),
/// i.e. target points move as q' = R(omega) (q - c) + c + t.
namespace ariadne::registration {

/// Applies an increment delta (see above) to T_target_source.
Eigen::Isometry3d ApplyIncrement(const Eigen::Isometry3d& T_target_source, const Vector6d& delta);

/// The increment that turns T into delta_T * T, in the coordinates above.
Vector6d IncrementOf(const Eigen::Isometry3d& delta_T, const Eigen::Vector3d& c);

/// Point-to-plane normal equations (Chen-Medioni, linearised: r_i = n_i . (q_i - p_i),
/// J_i = [n_i^T, ((q_i - c) x n_i)^T]) with IRLS weights w_i = RobustWeight(r_i).
struct LinearSystem {
    Matrix6d H = Matrix6d::Zero();  ///< sum w J^T J
    Vector6d g = Vector6d::Zero();  ///< sum w J^T r
    double weight_sum = 0.0;
    double weighted_squared_residuals = 0.0;  ///< sum w r^2, m^2
    /// sum w m m^T with m = ((q - c) x n) / |q - c|: the rotational structure of
    /// ConstraintAnalysis (each lever normalised by its point's distance).
    Eigen::Matrix3d rotation_structure = Eigen::Matrix3d::Zero();
    std::size_t used = 0;  ///< correspondences with a normal
};

/// Builds the system from correspondences whose source points, transformed into the target
/// frame, are `source_target`; those without a normal are skipped.
LinearSystem BuildPointToPlaneSystem(const std::vector<Eigen::Vector3d>& source_target,
                                     const std::vector<Correspondence>& matches,
                                     const Eigen::Vector3d& c, RobustLoss loss,
                                     double loss_scale_m);

/// Weighted closed-form rigid fit (Besl-McKay's step; Arun/Horn SVD solution with Umeyama's
/// reflection fix): the delta_T minimising sum w |delta_T q_i - p_i|^2, IRLS weights from the
/// point distances. Returns identity for fewer than 3 matches.
Eigen::Isometry3d SolvePointToPoint(const std::vector<Eigen::Vector3d>& source_target,
                                    const std::vector<Correspondence>& matches, RobustLoss loss,
                                    double loss_scale_m);

/// A controlled step: the increment to apply and the factor it is of the raw step.
struct ControlledStep {
    Vector6d delta = Vector6d::Zero();
    double scale = 1.0;  ///< delta = scale * raw
};

/// Step control at the final correspondence distance, where the association changes little and
/// ICP converges linearly. A step reversing the previous one is the discrete association
/// toggling between two states (a limit cycle): it is halved, so the cycle contracts. A step
/// continuing the previous one (cosine > 0.95) with ratio rho = |step| / |previous| < 0.95 is
/// extrapolated along the geometric series to step / (1 - rho), at most 4 times (Besl and
/// McKay's accelerated ICP, in a simpler form); an overshoot then reverses and is halved.
/// rho estimates the contraction only when the previous step was applied as computed
/// (previous_scale == 1): after a halved or extrapolated step the ratio reflects that scaling
/// (a halved step leaves about half of itself to do), so the raw step is applied unchanged.
/// Returns `raw` unchanged when not at the final distance or without a previous step.
ControlledStep ControlStep(const Vector6d& raw, const Vector6d& previous_raw, double previous_scale,
                           bool at_final_distance);

}  // namespace ariadne::registration
