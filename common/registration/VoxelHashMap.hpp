#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/VoxelKey.hpp"

namespace ariadne::registration {

/// The scan-to-map map: a multi-resolution voxel hash map (KISS-ICP style, plus coarser levels).
/// Level l has voxels of edge voxel_size_m * 3^l and keeps at most max_points_per_voxel points
/// (with their normals) per voxel, each at least spacing_fraction * edge from the others of its
/// voxel; the first points to arrive stay (map points are never moved).
struct VoxelMapConfig {
    double voxel_size_m = 0.2;     ///< finest voxel edge, m: queries up to half of it use level 0
    int levels = 3;                ///< resolution levels, each 3 times coarser (1..4)
    int max_points_per_voxel = 4;  ///< per voxel and level (1..32)
    double spacing_fraction =
        1.0 / 3.0;  ///< minimum point spacing in a voxel, as a fraction of its edge
};

/// Checks a map configuration; one message per violated constraint.
std::vector<std::string> Validate(const VoxelMapConfig& config);

/// Complexity (n points added, m queries): AddPoints is O(n * levels) expected (one hash lookup
/// and at most max_points_per_voxel distance tests per level; the hash tables grow by doubling,
/// amortised O(1)); nothing is ever rebuilt. A query for max distance d uses the finest level
/// whose voxel edge is at least 2d, visiting at most 2^3 = 8 voxels of at most
/// max_points_per_voxel points: O(m * 8 * max_points_per_voxel), independent of the map's size.
/// Queries beyond the coarsest level's half edge visit (1 + 2d/edge)^3 voxels on average.
/// Memory: O(voxels * max_points_per_voxel) per level. Coordinates are stored as float (map
/// frame, m).
class VoxelHashMap final : public CorrespondenceFinder {
  public:
    explicit VoxelHashMap(const VoxelMapConfig& config = {});

    /// Adds points (map frame, m) with their unit normals (zero = none); returns how many were
    /// stored at the finest level.
    std::size_t AddPoints(const std::vector<Eigen::Vector3d>& points_map,
                          const std::vector<Eigen::Vector3d>& normals_map);

    /// True when some level would store the point now (used to compute normals only for points
    /// that will be kept).
    bool WouldAccept(const Eigen::Vector3d& p_map) const;

    /// Nearest stored point within max_distance_m at the level chosen for that distance.
    void FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_map, double max_distance_m,
                             std::vector<Correspondence>& out) const override;
    bool HasNormals() const override { return true; }
    /// Points at the finest level.
    std::size_t size() const override { return levels_.empty() ? 0 : levels_.front().num_points; }

    /// Points (map frame, m) stored at a level, voxel by voxel in the order voxels were created.
    std::vector<Eigen::Vector3d> Points(int level = 0) const;
    /// Voxels in use at a level.
    std::size_t NumVoxels(int level = 0) const;
    /// Removes everything (the configuration stays).
    void Clear();
    const VoxelMapConfig& config() const { return config_; }

  private:
    struct MapPoint {
        Eigen::Vector3f p;
        Eigen::Vector3f n;
    };
    struct Level {
        double edge_m = 0.0;
        double inv_edge = 0.0;
        float min_spacing2 = 0.0f;
        VoxelHashTable table;              // voxel key -> voxel index
        std::vector<std::uint8_t> counts;  // per voxel
        std::vector<MapPoint> slots;       // voxel i owns [i * capacity, i * capacity + count)
        std::size_t num_points = 0;
    };

    bool LevelAccepts(const Level& level, const Eigen::Vector3d& p) const;
    void Insert(Level& level, const Eigen::Vector3d& p, const Eigen::Vector3d& n);
    const Level& LevelFor(double max_distance_m) const;

    VoxelMapConfig config_;
    std::size_t capacity_ = 0;
    std::vector<Level> levels_;
};

}  // namespace ariadne::registration
