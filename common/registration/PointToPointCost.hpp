#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "registration/ConstraintAnalysis.hpp"

namespace ariadne::registration {

/// Ceres residual R(omega) (q - c) + c + t - p of one correspondence (3 components, m), with the
/// increment [t; omega] = B z as in PointToPlaneCost. B is shared, not owned.
class PointToPointCost {
  public:
    static ceres::CostFunction* Create(const Eigen::Vector3d& q_target, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& p_target, const Matrix6d* B) {
        return new ceres::AutoDiffCostFunction<PointToPointCost, 3 /* residuals */, 6 /* z */>(
            new PointToPointCost(q_target - c, c - p_target, B));
    }

    template <typename T>
    bool operator()(const T* const z, T* residual) const {
        const Eigen::Map<const Eigen::Matrix<T, 6, 1>> zv(z);
        const Eigen::Matrix<T, 6, 1> x = B_->template cast<T>() * zv;
        const T omega[3] = {x(3), x(4), x(5)};
        const T v[3] = {T(v_.x()), T(v_.y()), T(v_.z())};
        T rv[3];
        ceres::AngleAxisRotatePoint(omega, v, rv);
        for (int k = 0; k < 3; ++k) residual[k] = rv[k] + x(k) + T(cp_(k));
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
