#include "geometry/PointMoments.hpp"

namespace ariadne::geometry {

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

PointMoments MomentsAbout(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& points,
                          std::span<const std::uint32_t> indices) {
    PointMoments moments;
    for (const std::uint32_t j : indices) moments.Add(points[j] - origin);
    return moments;
}

}  // namespace ariadne::geometry
