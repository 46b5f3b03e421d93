#pragma once

#include <Eigen/Core>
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
};

/// What ICP registers against: anything that finds, for query points in its own (target)
/// frame, the nearest stored point within a distance. Implemented by PointCloudTarget (k-d tree
/// over one cloud) and VoxelHashMap (the incrementally grown scan-to-map map).
class CorrespondenceFinder {
  public:
    virtual ~CorrespondenceFinder() = default;

    /// Clears `out`, then appends for each query (target frame, m) with a stored point within
    /// max_distance_m its nearest one, in query order.
    virtual void FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                     double max_distance_m,
                                     std::vector<Correspondence>& out) const = 0;

    /// True when correspondences carry normals (needed for point-to-plane and the constraint
    /// analysis).
    virtual bool HasNormals() const = 0;

    /// Number of stored points.
    virtual std::size_t size() const = 0;
};

}  // namespace ariadne::registration
