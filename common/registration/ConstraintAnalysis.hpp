#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace ariadne::registration {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// How well each direction of the 6-DoF pose is constrained by the point-to-plane normal
/// equations H = sum_i w_i J_i^T J_i, J_i = [n_i^T, ((q_i - c) x n_i)^T], around the source origin
/// c. The six increment coordinates are: translation of the source origin along the target
/// frame's x, y, z (m), and rotation about the target frame's x, y, z axes through c (rad).
///
/// Translations (m) and rotations (rad) have different units, so the two halves are analysed
/// separately (as X-ICP, Tuna et al. 2023, does; one 6x6 spectrum would need an arbitrary length
/// scale, and with one scale for all points a corridor's well-constrained roll looks weak):
///  - translation: eigen-decomposition of T = sum w n n^T / sum w. Its eigenvalues (summing to 1)
///    are the share of correspondences whose normals constrain that direction: 1/3 each for a
///    cube seen from inside, about 1e-3 (the normals' noise) along a corridor's axis;
///  - rotation: eigen-decomposition of R = sum w m m^T / sum w with m = (v x n) / |v|, v = q - c:
///    each point's rotational lever normalised by its distance, so again a share in [0, 1].
/// A direction is degenerate when its eigenvalue is below the threshold (the eigenvalue test of
/// Zhang, Kaess, Singh, ICRA 2016, on these normalised blocks). The steps then solve the normal
/// equations only in the subspace orthogonal to the degenerate directions, which keeps the prior
/// (the initial guess) along them.
struct ConstraintAnalysis {
    bool available = false;   ///< false without normals or correspondences
    double weight_sum = 0.0;  ///< sum of the weights the blocks were built with
    Eigen::Vector3d translation_eigenvalues = Eigen::Vector3d::Zero();  ///< ascending, 0..1
    Eigen::Matrix3d translation_eigenvectors =
        Eigen::Matrix3d::Identity();                                 ///< columns, target frame
    Eigen::Vector3d rotation_eigenvalues = Eigen::Vector3d::Zero();  ///< ascending, 0..1
    Eigen::Matrix3d rotation_eigenvectors =
        Eigen::Matrix3d::Identity();  ///< columns (axes), target frame
    /// Per increment coordinate (tx, ty, tz, rx, ry, rz): the diagonal of the normalised blocks,
    /// i.e. the share of correspondences constraining that axis alone.
    Vector6d axis_constraint = Vector6d::Zero();
    std::array<bool, 3> translation_degenerate{};  ///< per translation eigenvector
    std::array<bool, 3> rotation_degenerate{};     ///< per rotation eigenvector
    int num_degenerate = 0;

    /// Orthonormal basis of the increment space: the constrained directions first, then the
    /// degenerate ones (the last num_degenerate columns). Built from the eigenvectors above.
    Matrix6d Basis() const;

    /// "translation along (0.99, 0.05, 0.00)": each degenerate direction; empty when none.
    std::string DescribeDegenerate() const;
};

/// Analyses the blocks: translation_block = sum w n n^T, rotation_block = sum w m m^T (see above),
/// built with weights summing to weight_sum.
ConstraintAnalysis AnalyzeConstraint(const Eigen::Matrix3d& translation_block,
                                     const Eigen::Matrix3d& rotation_block, double weight_sum,
                                     double degeneracy_threshold);

/// The Gauss-Newton increment minimising delta^T H delta + 2 g^T delta subject to zero components
/// along the degenerate directions: delta = N (N^T H N)^-1 (-N^T g), N the constrained columns of
/// analysis.Basis(). Without degenerate directions (or analysis) this is -H^-1 g.
Vector6d SolveConstrained(const Matrix6d& H, const Vector6d& g, const ConstraintAnalysis& analysis);

/// Removes the components of an increment along the degenerate directions.
Vector6d ProjectToConstrained(const Vector6d& delta, const ConstraintAnalysis& analysis);

}  // namespace ariadne::registration
