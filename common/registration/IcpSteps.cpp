#include "registration/IcpSteps.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace ariadne::registration {

Eigen::Isometry3d ApplyIncrement(const Eigen::Isometry3d& T, const Vector6d& delta) {
    const Eigen::Vector3d omega = delta.tail<3>();
    const double angle = omega.norm();
    const Eigen::Matrix3d R = angle > 0.0
                                  ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix()
                                  : Eigen::Matrix3d::Identity();
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = R * T.linear();
    out.translation() = T.translation() + delta.head<3>();
    return out;
}

Vector6d IncrementOf(const Eigen::Isometry3d& delta_T, const Eigen::Vector3d& c) {
    const Eigen::AngleAxisd aa(delta_T.linear());
    Vector6d delta;
    delta.head<3>() = delta_T * c - c;  // where the source origin moves
    delta.tail<3>() = aa.angle() * aa.axis();
    return delta;
}

LinearSystem BuildPointToPlaneSystem(const std::vector<Eigen::Vector3d>& source_target,
                                     const std::vector<Correspondence>& matches,
                                     const Eigen::Vector3d& c, RobustLoss loss,
                                     double loss_scale_m) {
    LinearSystem s;
    for (const Correspondence& m : matches) {
        const Eigen::Vector3d& n = m.target_normal;
        if (n.squaredNorm() < 0.5) continue;  // no normal
        const Eigen::Vector3d& q = source_target[m.source_index];
        const double r = n.dot(q - m.target_point);
        const double w = RobustWeight(loss, r, loss_scale_m);
        Vector6d J;
        J.head<3>() = n;
        J.tail<3>() = (q - c).cross(n);
        s.H.selfadjointView<Eigen::Upper>().rankUpdate(J, w);
        s.g += w * r * J;
        s.weight_sum += w;
        s.weighted_squared_residuals += w * r * r;
        const double lever = (q - c).norm();
        if (lever > 1e-9) {
            const Eigen::Vector3d m = J.tail<3>() / lever;
            s.rotation_structure += w * m * m.transpose();
        }
        ++s.used;
    }
    s.H = s.H.selfadjointView<Eigen::Upper>();
    return s;
}

Eigen::Isometry3d SolvePointToPoint(const std::vector<Eigen::Vector3d>& source_target,
                                    const std::vector<Correspondence>& matches, RobustLoss loss,
                                    double loss_scale_m) {
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    if (matches.size() < 3) return delta;
    std::vector<double> w(matches.size());
    double wsum = 0.0;
    Eigen::Vector3d mean_q = Eigen::Vector3d::Zero(), mean_p = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < matches.size(); ++i) {
        w[i] = RobustWeight(loss, std::sqrt(matches[i].distance2), loss_scale_m);
        wsum += w[i];
        mean_q += w[i] * source_target[matches[i].source_index];
        mean_p += w[i] * matches[i].target_point;
    }
    mean_q /= wsum;
    mean_p /= wsum;
    Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();  // sum w (p - mean_p)(q - mean_q)^T
    for (std::size_t i = 0; i < matches.size(); ++i) {
        cross += w[i] * (matches[i].target_point - mean_p) *
                 (source_target[matches[i].source_index] - mean_q).transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    delta.linear() = svd.matrixU() * D * svd.matrixV().transpose();
    delta.translation() = mean_p - delta.linear() * mean_q;
    return delta;
}

ControlledStep ControlStep(const Vector6d& raw, const Vector6d& previous_raw, double previous_scale,
                           bool at_final_distance) {
    const auto scaled = [&raw](double scale) { return ControlledStep{scale * raw, scale}; };
    if (!at_final_distance || previous_raw.isZero()) return scaled(1.0);
    const double dot = raw.dot(previous_raw);
    if (dot < 0.0) return scaled(0.5);
    const double norm = raw.norm(), previous_norm = previous_raw.norm();
    if (previous_scale != 1.0 || norm == 0.0 || dot < 0.95 * norm * previous_norm)
        return scaled(1.0);
    const double rho = norm / previous_norm;
    return scaled(rho < 0.95 ? std::min(1.0 / (1.0 - rho), 4.0) : 1.0);
}

}  // namespace ariadne::registration
