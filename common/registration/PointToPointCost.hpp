#pragma once

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/RotationJacobian.hpp"

namespace ariadne::registration {

/// Ceres residual r = R(omega) (q - c) + c + t - p of one correspondence (3 components, m), with
/// the increment [t; omega] = B z as in PointToPlaneCost. Analytic Jacobian:
/// dr/dt = I, dr/domega = -R(omega) [v]x J_r(omega). B is shared, not owned.
class PointToPointCost final : public ceres::SizedCostFunction<3 /* residuals */, 6 /* z */> {
  public:
    static ceres::CostFunction* Create(const Eigen::Vector3d& q_target, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& p_target, const Matrix6d* B) {
        return new PointToPointCost(q_target - c, c - p_target, B);
    }

    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override {
        const Vector6d x = *B_ * Eigen::Map<const Vector6d>(parameters[0]);
        const Eigen::Vector3d omega = x.tail<3>();
        const Eigen::Matrix3d R = ExpSo3(omega);
        Eigen::Map<Eigen::Vector3d> r(residuals);
        r = R * v_ + x.head<3>() + cp_;
        if (jacobians != nullptr && jacobians[0] != nullptr) {
            Eigen::Matrix<double, 3, 6> dr_dx;
            dr_dx.leftCols<3>().setIdentity();
            dr_dx.rightCols<3>() = -R * Skew(v_) * RightJacobianSo3(omega);
            Eigen::Map<Eigen::Matrix<double, 3, 6, Eigen::RowMajor>> jacobian(
                jacobians[0]);  // Ceres: row-major
            jacobian = dr_dx * *B_;
        }
        return true;
    }

  private:
    PointToPointCost(const Eigen::Vector3d& v, const Eigen::Vector3d& cp, const Matrix6d* B)
        : v_(v), cp_(cp), B_(B) {}

    Eigen::Vector3d v_;   // q - c
    Eigen::Vector3d cp_;  // c - p
    const Matrix6d* B_;
};

}  // namespace ariadne::registration
