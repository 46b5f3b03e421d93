#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace ariadne::registration {

/// A static 3D k-d tree (nanoflann, single precision, leaf size 10) over a copy of the points,
/// which it owns. Built once in O(n log n); queries return indices into the original vector.
/// Coordinates are stored as float: fine to ~10 um within +-100 m of the origin.
class KdTree {
  public:
    explicit KdTree(const std::vector<Eigen::Vector3d>& points);
    ~KdTree();
    KdTree(const KdTree&) = delete;
    KdTree& operator=(const KdTree&) = delete;
    KdTree(KdTree&&) noexcept;
    KdTree& operator=(KdTree&&) noexcept;

    /// Nearest point to q: its index and squared distance (m^2); index -1 when the tree is empty.
    struct Nearest {
        std::int32_t index = -1;
        double distance2 = 0.0;
    };
    Nearest FindNearest(const Eigen::Vector3d& q) const;

    /// Nearest point to q within sqrt(max_distance2) (m); index -1 when there is none. Faster than
    /// FindNearest because the bound prunes the search from the start. `hint` (an index, or -1)
    /// is a point believed near q, e.g. its nearest point at an earlier, nearby pose in ICP: the
    /// search is then bounded by the distance to it as well (the tree's own float distance,
    /// slightly enlarged), which prunes more; the result is the same with or without it.
    Nearest FindNearestWithin(const Eigen::Vector3d& q, double max_distance2,
                              std::int32_t hint = -1) const;

    /// The k nearest points to q within sqrt(max_distance2) (m), closest first (fewer when the
    /// tree is smaller or fewer are that close; the bound also prunes the search).
    void FindKnn(const Eigen::Vector3d& q, std::size_t k, std::vector<std::uint32_t>& indices,
                 std::vector<float>& distances2,
                 double max_distance2 = std::numeric_limits<double>::infinity()) const;

    /// Number of points in the tree.
    std::size_t size() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ariadne::registration
