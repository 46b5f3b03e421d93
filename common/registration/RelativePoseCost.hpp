#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "registration/ConstraintAnalysis.hpp"

namespace ariadne::registration {

/// Pose-graph residual of one relative-pose measurement T_ab (Ceres pose_graph_3d's functor, with
/// the error taken as a right perturbation of the measurement, T_ab_meas^-1 T_ab_est = Exp(e)):
///   e = [R_ab_meas^T (p_ab_est - p_ab_meas); 2 vec(q_ab_meas^-1 q_ab_est)],
///   p_ab_est = q_a^-1 (p_b - p_a),  q_ab_est = q_a^-1 q_b,
/// whitened by the square root of the information (m and rad in, dimensionless out).
/// Parameters: p_a (3), q_a (4, Eigen x y z w), p_b (3), q_b (4).
class RelativePoseCost {
  public:
    static ceres::CostFunction* Create(const Eigen::Isometry3d& T_ab_measured,
                                       const Matrix6d& sqrt_information) {
        return new ceres::AutoDiffCostFunction<RelativePoseCost, 6 /* residuals */, 3, 4, 3, 4>(
            new RelativePoseCost(T_ab_measured, sqrt_information));
    }

    template <typename T>
    bool operator()(const T* const p_a_ptr, const T* const q_a_ptr, const T* const p_b_ptr,
                    const T* const q_b_ptr, T* residuals_ptr) const {
        const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(p_a_ptr), p_b(p_b_ptr);
        const Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr), q_b(q_b_ptr);
        const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
        const Eigen::Quaternion<T> q_ab_estimated = q_a_inverse * q_b;
        const Eigen::Matrix<T, 3, 1> p_ab_estimated = q_a_inverse * (p_b - p_a);
        const Eigen::Quaternion<T> delta_q =
            q_ab_measured_.template cast<T>().conjugate() * q_ab_estimated;
        Eigen::Map<Eigen::Matrix<T, 6, 1>> residuals(residuals_ptr);
        residuals.template head<3>() = q_ab_measured_.template cast<T>().conjugate() *
                                       (p_ab_estimated - p_ab_measured_.template cast<T>());
        residuals.template tail<3>() = T(2.0) * delta_q.vec();
        residuals.applyOnTheLeft(sqrt_information_.template cast<T>());
        return true;
    }

  private:
    RelativePoseCost(const Eigen::Isometry3d& T_ab, const Matrix6d& sqrt_information)
        : p_ab_measured_(T_ab.translation()),
          q_ab_measured_(T_ab.linear()),
          sqrt_information_(sqrt_information) {}

    Eigen::Vector3d p_ab_measured_;
    Eigen::Quaterniond q_ab_measured_;
    Matrix6d sqrt_information_;
};

}  // namespace ariadne::registration
