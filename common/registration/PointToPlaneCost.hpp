#pragma once

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "registration/ConstraintAnalysis.hpp"
#include "registration/RotationJacobian.hpp"

namespace ariadne::registration {

/// Ceres residual r = n . (R(omega) (q - c) + c + t - p) of one correspondence (m), with the
/// increment [t; omega] = B z of the 6 refinement coordinates z (B maps the constraint basis to
/// the increment coordinates of IcpSteps.hpp). Analytic Jacobian:
///   dr/dt = n^T,  dr/domega = -n^T R(omega) [v]x J_r(omega),  dr/dz = [dr/dt, dr/domega] B,
/// with v = q - c and J_r the right Jacobian of SO(3). B is shared, not owned, and must outlive
/// the solve.
class PointToPlaneCost final : public ceres::SizedCostFunction<1 /* residual */, 6 /* z */> {
  public:
    static ceres::CostFunction* Create(const Eigen::Vector3d& q_target, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& p_target,
                                       const Eigen::Vector3d& n_target, const Matrix6d* B) {
        return new PointToPlaneCost(q_target - c, c - p_target, n_target, B);
    }

    bool Evaluate(double const* const* parameters, double* residuals,
                  double** jacobians) const override {
        const Vector6d x = *B_ * Eigen::Map<const Vector6d>(parameters[0]);
        const Eigen::Vector3d omega = x.tail<3>();
        const Eigen::Matrix3d R = ExpSo3(omega);
        const Eigen::Vector3d Rv = R * v_;
        residuals[0] = n_.dot(Rv + x.head<3>() + cp_);
        if (jacobians != nullptr && jacobians[0] != nullptr) {
            Eigen::Matrix<double, 1, 6> dr_dx;
            dr_dx.head<3>() = n_.transpose();
            dr_dx.tail<3>() = -n_.transpose() * R * Skew(v_) * RightJacobianSo3(omega);
            Eigen::Map<Eigen::Matrix<double, 1, 6>> jacobian(jacobians[0]);
            jacobian = dr_dx * *B_;
        }
        return true;
    }

  private:
    PointToPlaneCost(const Eigen::Vector3d& v, const Eigen::Vector3d& cp, const Eigen::Vector3d& n,
                     const Matrix6d* B)
        : v_(v), cp_(cp), n_(n), B_(B) {}

    Eigen::Vector3d v_;   // q - c
    Eigen::Vector3d cp_;  // c - p
    Eigen::Vector3d n_;
    const Matrix6d* B_;
};

}  // namespace ariadne::registration
