#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ariadne::registration {

/// One correspondence of ICP's data association: a source point (given by its index) paired
/// with the nearest target point, both in the target frame, metres.
struct Correspondence {
    std::uint32_t source_index = 0;
    Eigen::Vector3d target_point = Eigen::Vector3d::Zero();
    Eigen::Vector3d target_normal = Eigen::Vector3d::Zero();  ///< unit, or zero when unknown
    double distance2 = 0.0;                                   ///< squared point distance, m^2
    /// Index of the target point in the finder's storage, when it has one (PointCloudTarget:
    /// its points()); -1 otherwise. Lets the next association start from this match.
    std::int32_t target_index = -1;
};

/// The facing rule for one pair: true when the oriented normals agree, n_query . n_target >=
/// min_cos_angle, or when either is unknown (zero: nothing to refute the pair with). Normals are
/// oriented towards the scanner that saw their point: a surface a scanner sees faces it, so the
/// two faces of a wall, seen from its two sides, have opposite normals and never pair.
inline bool Faces(const Eigen::Vector3d& n_query, const Eigen::Vector3d& n_target,
                  double min_cos_angle) {
    if (n_query.squaredNorm() < 0.5 || n_target.squaredNorm() < 0.5) return true;
    return n_query.dot(n_target) >= min_cos_angle;
}

/// What ICP registers against: anything that finds, for query points in its own (target)
/// frame, the nearest stored point within a distance. Implemented by PointCloudTarget (k-d tree
/// over one cloud) and VoxelHashMap (the incrementally grown scan-to-map map).
class CorrespondenceFinder {
  public:
    virtual ~CorrespondenceFinder() = default;

    /// Clears `out`, then appends for each query (target frame, m) with a stored point within
    /// max_distance_m its nearest one, in query order. `previous` (optional, not `out`) is an
    /// earlier association of the same queries, in query order, at a nearby pose (ICP's last
    /// iteration): a finder may bound each query's search by its previous match (warm start);
    /// the result is the same with or without it.
    virtual void FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                     double max_distance_m, std::vector<Correspondence>& out,
                                     const std::vector<Correspondence>* previous = nullptr) const = 0;

    /// FindCorrespondences with the facing rule (IcpConfig::facing_rule): the correspondence of
    /// queries_target[i] is its nearest stored point within max_distance_m that Faces() its
    /// oriented normal query_normals_target[i] (unit, target frame, zero = unknown; same size as
    /// the queries) at min_cos_angle. This default drops the nearest point when it faces away;
    /// PointCloudTarget and VoxelHashMap look further for the nearest point that faces the query.
    /// `previous`: as in FindCorrespondences.
    virtual void FindFacingCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                           const std::vector<Eigen::Vector3d>& query_normals_target,
                                           double max_distance_m, double min_cos_angle,
                                           std::vector<Correspondence>& out,
                                           const std::vector<Correspondence>* previous =
                                               nullptr) const;

    /// True when correspondences carry normals (needed for point-to-plane and the constraint
    /// analysis).
    virtual bool HasNormals() const = 0;

    /// Number of stored points.
    virtual std::size_t size() const = 0;
};

inline void CorrespondenceFinder::FindFacingCorrespondences(
    const std::vector<Eigen::Vector3d>& queries_target,
    const std::vector<Eigen::Vector3d>& query_normals_target, double max_distance_m,
    double min_cos_angle, std::vector<Correspondence>& out,
    const std::vector<Correspondence>* previous) const {
    FindCorrespondences(queries_target, max_distance_m, out, previous);
    std::erase_if(out, [&](const Correspondence& c) {
        return !Faces(query_normals_target[c.source_index], c.target_normal, min_cos_angle);
    });
}

}  // namespace ariadne::registration
