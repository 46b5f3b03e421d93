#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/VoxelKey.hpp"

namespace ariadne::registration {

/// The scan-to-map map: a multi-resolution voxel hash map (KISS-ICP style, plus coarser levels).
/// Level l has voxels of edge voxel_size_m * 2^l and keeps at most max_points_per_voxel * 2^l
/// points (with their normals) per voxel, each at least spacing_fraction * edge from the others
/// of its voxel; the first points to arrive stay (map points are never moved).
struct VoxelMapConfig {
    double voxel_size_m = 0.2;      ///< finest voxel edge, m: queries up to it use level 0
    int levels = 4;                 ///< resolution levels, each twice as coarse (1..6)
    int max_points_per_voxel = 4;   ///< at the finest level (1..32); doubled per coarser level
    double spacing_fraction = 0.5;  ///< minimum point spacing in a voxel, as a fraction of its edge
};

/// Checks a map configuration; one message per violated constraint.
std::vector<std::string> Validate(const VoxelMapConfig& config);

/// Complexity (n points added, m queries): AddPoints is O(n * levels) expected (one hash lookup
/// and at most a voxel's capacity of distance tests per level; the hash tables grow by
/// doubling, amortised O(1)); nothing is ever rebuilt. A query for max distance d uses the
/// finest level whose voxel edge e is at least d, so that the level's point spacing
/// (spacing_fraction * e) is below d and the nearest neighbour within d is exact; it visits the
/// (1 + 2d/e)^3 voxels the ball touches on average (8 to 27): O(m * 27 * capacity), independent
/// of the map's size. Memory: O(voxels * capacity) per level. Coordinates are stored as float
/// (map frame, m).
class VoxelHashMap final : public CorrespondenceFinder {
  public:
    explicit VoxelHashMap(const VoxelMapConfig& config = {});

    /// Adds points (map frame, m) with their unit normals (zero = none); returns how many were
    /// stored at the finest level.
    std::size_t AddPoints(const std::vector<Eigen::Vector3d>& points_map,
                          const std::vector<Eigen::Vector3d>& normals_map);

    /// Adds points (map frame, m) whose normals are computed only for the points some level
    /// keeps: normal_of(i) returns the unit normal of points_map[i] (map frame) on demand.
    /// Returns how many were stored at the finest level.
    std::size_t AddPoints(const std::vector<Eigen::Vector3d>& points_map,
                          const std::function<Eigen::Vector3d(std::size_t)>& normal_of);

    /// True when some level would store the point now.
    bool WouldAccept(const Eigen::Vector3d& p_map) const;

    /// Nearest stored point within max_distance_m at the level chosen for that distance.
    /// (`previous` is not used: the search visits the voxels of the ball either way.)
    void FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_map, double max_distance_m,
                             std::vector<Correspondence>& out,
                             const std::vector<Correspondence>* previous = nullptr) const override;
    /// The nearest stored point within max_distance_m that faces the query (see Faces()), at the
    /// level chosen for that distance: map points keep the normals they were added with,
    /// oriented towards the scanner of the scan that contributed them.
    void FindFacingCorrespondences(const std::vector<Eigen::Vector3d>& queries_map,
                                   const std::vector<Eigen::Vector3d>& query_normals_map,
                                   double max_distance_m, double min_cos_angle,
                                   std::vector<Correspondence>& out,
                                   const std::vector<Correspondence>* previous =
                                       nullptr) const override;
    bool HasNormals() const override { return true; }
    /// Points at the finest level.
    std::size_t size() const override { return levels_.empty() ? 0 : levels_.front().num_points; }

    /// Points (map frame, m) stored at a level, voxel by voxel in the order voxels were created.
    std::vector<Eigen::Vector3d> Points(int level = 0) const;
    /// Their normals (map frame, unit, zero = none), in the order of Points(level).
    std::vector<Eigen::Vector3d> Normals(int level = 0) const;
    /// Voxels in use at a level.
    std::size_t NumVoxels(int level = 0) const;
    /// Removes everything (the configuration stays).
    void Clear();
    /// The configuration the map was built with.
    const VoxelMapConfig& config() const { return config_; }

  private:
    struct MapPoint {
        Eigen::Vector3f p;
        Eigen::Vector3f n;
    };
    struct Level {
        double edge_m = 0.0;
        std::size_t capacity = 1;  // points per voxel at this level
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
    /// Nearest point of `level` within max_distance_m of q facing n_q (any point when n_q is
    /// null); nullptr when there is none. d2 receives its squared distance.
    const MapPoint* Nearest(const Level& level, const Eigen::Vector3d& q, double max_distance_m,
                            const Eigen::Vector3f* n_q, float min_cos_angle, float& d2) const;
    /// field(slot) of every stored point of `level`, in storage order (empty for a bad level).
    template <typename Field>
    std::vector<Eigen::Vector3d> Collect(int level, Field field) const;
    void Find(const std::vector<Eigen::Vector3d>& queries,
              const std::vector<Eigen::Vector3d>* normals, double max_distance_m,
              double min_cos_angle, std::vector<Correspondence>& out) const;

    VoxelMapConfig config_;
    std::size_t capacity_ = 0;
    std::vector<Level> levels_;
};

}  // namespace ariadne::registration
