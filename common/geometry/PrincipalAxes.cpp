#include "geometry/PrincipalAxes.hpp"

#include <Eigen/Eigenvalues>

namespace ariadne::geometry {

PrincipalAxes PrincipalAxesOf(const PointMoments& moments) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(moments.Covariance());
    PrincipalAxes out;
    out.variances_m2 = solver.eigenvalues();
    out.axes = solver.eigenvectors();
    return out;
}

Eigen::Matrix3d CentredCovariance(const std::vector<Eigen::Vector3d>& points,
                                  std::span<const std::uint32_t> indices) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const std::uint32_t j : indices) mean += points[j];
    mean /= static_cast<double>(indices.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const std::uint32_t j : indices) {
        const Eigen::Vector3d d = points[j] - mean;
        C += d * d.transpose();
    }
    C /= static_cast<double>(indices.size());
    return C;
}

Eigen::Vector3d PrincipalVariances(const Eigen::Matrix3d& covariance) {
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly)
        .eigenvalues();
}

}  // namespace ariadne::geometry
