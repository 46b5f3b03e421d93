#include "registration/ConstraintAnalysis.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>

namespace ariadne::registration {

ConstraintAnalysis AnalyzeConstraint(const Eigen::Matrix3d& translation_block,
                                     const Eigen::Matrix3d& rotation_block, double weight_sum,
                                     double degeneracy_threshold) {
    ConstraintAnalysis a;
    if (!(weight_sum > 0.0) || !translation_block.allFinite() || !rotation_block.allFinite())
        return a;
    a.available = true;
    a.weight_sum = weight_sum;
    const Eigen::Matrix3d T = translation_block / weight_sum;
    const Eigen::Matrix3d R = rotation_block / weight_sum;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig_t(T), eig_r(R);
    a.translation_eigenvalues = eig_t.eigenvalues();
    a.translation_eigenvectors = eig_t.eigenvectors();
    a.rotation_eigenvalues = eig_r.eigenvalues();
    a.rotation_eigenvectors = eig_r.eigenvectors();
    a.axis_constraint << T.diagonal(), R.diagonal();
    for (std::size_t i = 0; i < 3; ++i) {
        a.translation_degenerate[i] =
            a.translation_eigenvalues(static_cast<Eigen::Index>(i)) < degeneracy_threshold;
        a.rotation_degenerate[i] =
            a.rotation_eigenvalues(static_cast<Eigen::Index>(i)) < degeneracy_threshold;
        a.num_degenerate +=
            (a.translation_degenerate[i] ? 1 : 0) + (a.rotation_degenerate[i] ? 1 : 0);
    }
    return a;
}

Matrix6d ConstraintAnalysis::Basis() const {
    Matrix6d B = Matrix6d::Zero();
    int front = 0, back = 5;
    for (int i = 0; i < 3; ++i) {
        const int col = translation_degenerate[static_cast<std::size_t>(i)] ? back-- : front++;
        B.block<3, 1>(0, col) = translation_eigenvectors.col(i);
    }
    for (int i = 0; i < 3; ++i) {
        const int col = rotation_degenerate[static_cast<std::size_t>(i)] ? back-- : front++;
        B.block<3, 1>(3, col) = rotation_eigenvectors.col(i);
    }
    return B;
}

std::string ConstraintAnalysis::DescribeDegenerate() const {
    std::string out;
    const auto add = [&out](const char* what, const Eigen::Vector3d& v, double eigenvalue) {
        char buffer[128];
        std::snprintf(buffer, sizeof(buffer), "%s%s (%.2f, %.2f, %.2f) [share %.4f]",
                      out.empty() ? "" : "; ", what, v.x(), v.y(), v.z(), eigenvalue);
        out += buffer;
    };
    for (int i = 0; i < 3; ++i) {
        if (translation_degenerate[static_cast<std::size_t>(i)]) {
            add("translation along", translation_eigenvectors.col(i), translation_eigenvalues(i));
        }
    }
    for (int i = 0; i < 3; ++i) {
        if (rotation_degenerate[static_cast<std::size_t>(i)]) {
            add("rotation about", rotation_eigenvectors.col(i), rotation_eigenvalues(i));
        }
    }
    return out;
}

Vector6d SolveConstrained(const Matrix6d& H, const Vector6d& g, const ConstraintAnalysis& a) {
    if (!a.available || a.num_degenerate == 0) return H.ldlt().solve(-g);
    const int free = 6 - a.num_degenerate;
    if (free <= 0) return Vector6d::Zero();
    const Eigen::MatrixXd N = a.Basis().leftCols(free);
    const Eigen::MatrixXd reduced = N.transpose() * H * N;
    const Eigen::VectorXd z = reduced.ldlt().solve(-(N.transpose() * g));
    return N * z;
}

Vector6d ProjectToConstrained(const Vector6d& delta, const ConstraintAnalysis& a) {
    if (!a.available || a.num_degenerate == 0) return delta;
    const Matrix6d B = a.Basis();
    const Eigen::MatrixXd D = B.rightCols(a.num_degenerate);
    return delta - D * (D.transpose() * delta);
}

}  // namespace ariadne::registration
