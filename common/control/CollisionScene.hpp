#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::control {

/// Spatial index settings of a collision scene.
struct SceneConfig {
    double cell_size_m = 0.5;         ///< edge of a grid cell, m (grown if the grid gets too big)
    double robot_height_m = 0.9;      ///< boxes overlapping z in (0, this) are obstacles, m
    std::size_t max_cells = 1 << 22;  ///< upper bound on the number of grid cells
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const SceneConfig& config);

/// What a footprint touched.
enum class HitKind : std::uint8_t { kNone, kBox, kEdge, kOutside };

/// kBox: index into the boxes given to the scene; kEdge: index into Edges().
struct SceneHit {
    HitKind kind = HitKind::kNone;
    std::size_t index = 0;
};

/// The planner's view of the world for collision checks, map frame: the object boxes that reach
/// into the robot's height band (a table top at 0.7-0.75 m is one, a shelf at 1.2 m is not), and
/// the edges of the known free-space polygon, which the robot must neither cross nor touch (it
/// stays inside known free space). Boxes and edges sit in a uniform grid, so a check costs the
/// cells under the footprint, not the size of the map. Immutable after construction; Check is
/// const and thread-safe.
class CollisionScene {
  public:
    /// free_space: the map polygon (all its edges, seen and unseen, are walls for the robot);
    /// without it nothing constrains containment. extra_edges: further segments not to touch.
    CollisionScene(const std::vector<geometry::OrientedBox>& boxes,
                   std::optional<geometry::LabeledPolygon> free_space,
                   std::vector<geometry::LabeledSegment> extra_edges = {},
                   const SceneConfig& config = {});

    /// The first obstacle box or edge the footprint touches (boundary contact counts), exact.
    SceneHit Check(const geometry::OrientedBox& footprint) const;

    /// Every obstacle box and edge the footprint touches, each once (boxes first, by index).
    std::vector<SceneHit> CheckAll(const geometry::OrientedBox& footprint) const;

    /// How deep the footprint reaches into the obstacle `hit` names: the least distance the
    /// footprint must be moved (translated) to touch it no more, m; 0 when they do not overlap.
    /// Exact (separating axes of the two convex shapes; an edge is a segment).
    double Penetration(const geometry::OrientedBox& footprint, const SceneHit& hit) const;

    /// Inside the free-space polygon (true when the scene has none).
    bool InsideFreeSpace(const Eigen::Vector2d& p_map) const;

    /// Number of boxes kept as obstacles and all edges (polygon edges first, then extra ones).
    std::size_t NumObstacleBoxes() const { return boxes_.size(); }
    const std::vector<geometry::LabeledSegment>& Edges() const { return edges_; }
    double CellSizeM() const { return cell_m_; }

  private:
    struct Box {  // an obstacle box prepared for separating-axis tests
        Eigen::Vector2d center, axis_x, axis_y, half;
        std::size_t source;  // index in the boxes given to the constructor
    };
    // Calls visit(hit) for each contact (possibly more than once) until it returns false.
    template <typename Visit>
    void ForEachHit(const geometry::OrientedBox& footprint, Visit&& visit) const;
    void BuildGrid(const SceneConfig& config);
    void SizeGrid(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const SceneConfig& config);
    bool CellRange(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int* x0, int* y0, int* x1,
                   int* y1) const;

    std::vector<Box> boxes_;
    std::vector<geometry::LabeledSegment> edges_;
    std::optional<geometry::LabeledPolygon> free_space_;
    // Grid: cell (ix, iy) holds box ids box_ids_[box_start_[c] .. box_start_[c + 1]) and edge
    // ids likewise, c = iy * nx_ + ix.
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    double cell_m_ = 0.5;
    int nx_ = 0, ny_ = 0;
    std::vector<std::uint32_t> box_start_, box_ids_, edge_start_, edge_ids_;
};

}  // namespace ariadne::control
