#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "registration/ConstraintAnalysis.hpp"

namespace ariadne::registration {

/// Ceres residual n . (R(omega) (q - c) + c + t - p) of one correspondence (m), with the
/// increment [t; omega] = B z of the 6 refinement coordinates z (B maps the constraint
/// eigenbasis to the increment coordinates, see IcpSteps.hpp). B is shared, not owned, and must
/// outlive the solve.
class PointToPlaneCost {
  public:
    static ceres::CostFunction* Create(const Eigen::Vector3d& q_target, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& p_target,
                                       const Eigen::Vector3d& n_target, const Matrix6d* B) {
        return new ceres::AutoDiffCostFunction<PointToPlaneCost, 1 /* residual */, 6 /* z */>(
            new PointToPlaneCost(q_target - c, c - p_target, n_target, B));
    }

    template <typename T>
    bool operator()(const T* const z, T* residual) const {
        const Eigen::Map<const Eigen::Matrix<T, 6, 1>> zv(z);
        const Eigen::Matrix<T, 6, 1> x = B_->template cast<T>() * zv;
        const T omega[3] = {x(3), x(4), x(5)};
        const T v[3] = {T(v_.x()), T(v_.y()), T(v_.z())};
        T rv[3];
        ceres::AngleAxisRotatePoint(omega, v, rv);
        residual[0] = T(n_.x()) * (rv[0] + x(0) + T(cp_.x())) +
                      T(n_.y()) * (rv[1] + x(1) + T(cp_.y())) +
                      T(n_.z()) * (rv[2] + x(2) + T(cp_.z()));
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
