#include "scan_processing/PointMoments.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace ariadne::scan_processing {

Eigen::Matrix3d PointMoments::Covariance() const {
    if (count <= 0.0) return Eigen::Matrix3d::Zero();
    const Eigen::Vector3d mean = Mean();
    Eigen::Matrix3d cov = sum_outer / count - mean * mean.transpose();
    return 0.5 * (cov + cov.transpose());
}

PointMoments TransformMoments(const Eigen::Isometry3d& T_a_b, const PointMoments& m) {
    // sum(R p + t) and sum((R p + t)(R p + t)^T) expanded in the moments of p.
    const Eigen::Matrix3d R = T_a_b.linear();
    const Eigen::Vector3d t = T_a_b.translation();
    PointMoments out;
    out.count = m.count;
    out.sum = R * m.sum + m.count * t;
    const Eigen::Vector3d Rs = R * m.sum;
    out.sum_outer = R * m.sum_outer * R.transpose() + Rs * t.transpose() + t * Rs.transpose() +
                    m.count * t * t.transpose();
    return out;
}

PlaneFit FitPlane(const PointMoments& moments) {
    PlaneFit fit;
    if (moments.count < 3.0) return fit;
    fit.centroid = moments.Mean();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(moments.Covariance());
    const Eigen::Vector3d eigenvalues = solver.eigenvalues().cwiseMax(0.0);  // ascending
    fit.normal = solver.eigenvectors().col(0).normalized();
    fit.major_axis = solver.eigenvectors().col(2).normalized();
    fit.offset_m = fit.normal.dot(fit.centroid);
    fit.rms_m = std::sqrt(eigenvalues(0));
    fit.minor_spread_m = std::sqrt(eigenvalues(1));
    fit.major_spread_m = std::sqrt(eigenvalues(2));
    fit.valid = fit.normal.allFinite();
    return fit;
}

double MeanSquaredDistance(const PointMoments& m, const Eigen::Vector3d& n, double offset_m) {
    if (m.count <= 0.0) return 0.0;
    // sum (n.p - d)^2 = n^T S n - 2 d n.sum + N d^2
    const double total =
        n.dot(m.sum_outer * n) - 2.0 * offset_m * n.dot(m.sum) + m.count * offset_m * offset_m;
    return std::max(0.0, total / m.count);
}

}  // namespace ariadne::scan_processing
