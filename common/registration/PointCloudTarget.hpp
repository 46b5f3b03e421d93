#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"

namespace ariadne::registration {

/// A registration target made of one cloud: it owns the points (target frame, m), their k-d tree
/// and their normals, all built once in the constructor and reused by every ICP iteration and
/// every registration against it.
class PointCloudTarget final : public CorrespondenceFinder {
  public:
    /// Builds the tree; estimates normals (oriented towards `viewpoint`, the sensor origin in the
    /// target frame) unless `normals` is nullopt, keeping their neighbourhoods for the
    /// warm-started search of FindCorrespondences.
    explicit PointCloudTarget(std::vector<Eigen::Vector3d> points,
                              const std::optional<NormalConfig>& normals = NormalConfig{},
                              const Eigen::Vector3d& viewpoint = Eigen::Vector3d::Zero());

    /// Takes points with known normals (same size; zero vectors mean "no normal").
    PointCloudTarget(std::vector<Eigen::Vector3d> points, std::vector<Eigen::Vector3d> normals);

    /// With `previous`, each query's search starts from its previous match (see Nearest()): the
    /// same correspondences, found faster.
    void FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                             double max_distance_m, std::vector<Correspondence>& out,
                             const std::vector<Correspondence>* previous = nullptr) const override;
    /// The nearest point within max_distance_m that faces the query (see Faces()): the nearest
    /// point, or, when it faces away, the nearest facing one among the kFacingCandidates nearest.
    /// `previous` bounds the search for the nearest point as in FindCorrespondences (the nearest
    /// is never farther than the previous match, facing or not).
    void FindFacingCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                   const std::vector<Eigen::Vector3d>& query_normals_target,
                                   double max_distance_m, double min_cos_angle,
                                   std::vector<Correspondence>& out,
                                   const std::vector<Correspondence>* previous =
                                       nullptr) const override;
    bool HasNormals() const override { return !normals_.empty(); }

    /// How many nearest points FindFacingCorrespondences examines when the nearest faces away.
    static constexpr std::size_t kFacingCandidates = 16;
    std::size_t size() const override { return points_.size(); }

    /// The points (target frame, m), their normals (zero = none; empty when not estimated) and
    /// their tree, owned by this target.
    const std::vector<Eigen::Vector3d>& points() const { return points_; }
    const std::vector<Eigen::Vector3d>& normals() const { return normals_; }
    const KdTree& tree() const { return tree_; }

    /// Candidates per point for the warm-started nearest-neighbour search (see Nearest()).
    static constexpr std::size_t kShellNeighbours = 10;

  private:
    /// Nearest point within max_d2 of q (the k-d tree's answer, exactly). With a hint (q's
    /// previous match) and the hint's neighbours known, tries those first: when the nearest of
    /// them is nearer than the hint's shell radius minus q's distance to the hint (no other
    /// point can be nearer, by the triangle inequality) and unique, it is the answer; otherwise
    /// the tree is searched, bounded by the hint.
    KdTree::Nearest Nearest(const Eigen::Vector3d& q, double max_d2, std::int32_t hint) const;

    std::vector<Eigen::Vector3d> points_;
    std::vector<Eigen::Vector3d> normals_;
    KdTree tree_;
    // From the normals' neighbourhoods (only when estimated here; 56 bytes per point): the
    // points as the tree stores them, per point its kShellNeighbours nearest points (itself
    // among them; padded with itself) and its shell radius, the distance of its next nearest
    // (or the normals' radius when there is none), within which every point is among them, m.
    std::vector<Eigen::Vector3f> points_f_;
    std::vector<std::uint32_t> shell_neighbours_;
    std::vector<float> shell_radius_;
};

}  // namespace ariadne::registration
