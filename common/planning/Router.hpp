#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {

/// A route through free space to one goal, map frame.
struct Route {
    bool found = false;
    std::string reason;                        ///< why not, when not found
    std::vector<Eigen::Vector2d> waypoints_m;  ///< points after the start; the goal is the last
    double length_m = 0.0;                     ///< polyline length from the start, m
};

/// Shortest routes from one start through a slice's free space for the inflated robot, so that
/// doors and corridors can be passed (beyond the paper). A raster of the free polygon at
/// RouterConfig::resolution_m over a window of the map around the start: a cell is passable when
/// the disc of InscribedClearance around its centre is free of edges and boxes (decided from the
/// distance transform where that is certain, exactly from the edge grid in the band where it is
/// not). The start's connected region is flood-filled once, so unreachable goals are refused at
/// once; each goal then gets an A* search (8-connected, no corner cutting, octile heuristic)
/// whose step cost grows where the clearance is below the turning radius, so routes keep to the
/// middle of doors. Routes are shortened by line-of-sight pulling that never passes closer to
/// obstacles than the raw route did, checked exactly against the edges where the raster is in
/// doubt. With RouterConfig::door_passes, each narrow run of the route (no room to turn on the
/// spot) is replaced by a straight pass along the passage's centre line between two points with
/// room to turn, where one can be placed (docs/algorithms.md, "Passes"). Keeps a pointer to the
/// grid, which must outlive the field; one thread.
class RouteField {
  public:
    /// The raster covers the map within `window` (map frame; default and upper bound: the square
    /// of half-side max_route_radius_m around the start). When `outlines` (convex obstacle
    /// footprints, PlanningInput::obstacle_outlines) are given, they are the obstacles and
    /// `obstacles` is not used.
    RouteField(const std::vector<geometry::LabeledPolygon>& polygons, const EdgeGrid& grid,
               const std::vector<geometry::OrientedBox>& obstacles, const Eigen::Vector2d& start_m,
               const RobotShapeConfig& robot, const RouterConfig& config,
               const std::optional<Eigen::AlignedBox2d>& window = std::nullopt,
               const std::vector<std::vector<Eigen::Vector2d>>& outlines = {});

    /// The route to goal_m, or the reason there is none.
    Route RouteTo(const Eigen::Vector2d& goal_m);

    double ResolutionM() const { return res_m_; }
    /// The part of the map frame the raster covers.
    const Eigen::AlignedBox2d& Window() const { return window_; }
    int Cols() const { return cols_; }
    int Rows() const { return rows_; }
    /// Cells in the start's connected region.
    std::size_t ReachedCells() const { return reached_; }
    /// Cells expanded by the last A* search.
    std::size_t ExpandedCells() const { return expanded_; }

  private:
    int CellOf(const Eigen::Vector2d& p) const;  // -1 outside the raster
    Eigen::Vector2d CenterOf(int cell) const;
    // Obstacles and raster (RouterRaster.cpp).
    void SetObstacles(const std::vector<geometry::OrientedBox>& boxes,
                      const std::vector<std::vector<Eigen::Vector2d>>& outlines);
    void BuildPassable(const std::vector<geometry::LabeledPolygon>& polygons);
    void MarkStartRegion(const Eigen::Vector2d& start_m);
    int TargetCell(const Eigen::Vector2d& goal_m) const;
    bool Search(int target);
    template <typename Visit>
    void ForEachMove(int cell, Visit&& visit) const;
    bool LineClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, float need_m) const;
    std::vector<Eigen::Vector2d> Pull(const std::vector<int>& cells, std::size_t begin,
                                      std::size_t end, const Eigen::Vector2d& from_m,
                                      const Eigen::Vector2d& to_m) const;

    // Passes (RouterPasses.cpp): a narrow run of the raw route driven along its centre line.
    struct Pass {
        Eigen::Vector2d entry_m, exit_m;  // on the centre line, with room to turn
        std::size_t before = 0;           // raw index the route is pulled to before the entry
        std::size_t after = 0;            // raw index the route is pulled from after the exit
    };
    std::vector<Eigen::Vector2d> PullWithPasses(const std::vector<int>& cells,
                                                const Eigen::Vector2d& goal_m) const;
    std::optional<Pass> PassThrough(const std::vector<int>& cells, std::size_t first,
                                    std::size_t last, std::size_t resume) const;
    std::optional<Pass> PassAt(const std::vector<int>& cells, std::size_t k,
                               std::size_t resume) const;
    std::optional<Eigen::Vector2d> PassEnd(const Eigen::Vector2d& centre_m,
                                           const Eigen::Vector2d& direction) const;
    double ClearanceAt(const Eigen::Vector2d& p, double max_m) const;
    // The obstacles: boxes, or outlines (with their edges in a grid of their own).
    bool DiscFree(const Eigen::Vector2d& p, double radius_m) const;
    std::optional<NearestObstacle> Nearest(const Eigen::Vector2d& p, double max_m,
                                           const std::optional<HalfPlane>& side = {}) const;

    // How far the true distance to an obstacle may differ from the raster's: a drawn line's
    // pixels lie within about 1.12 px of every point of the line.
    static constexpr double kSlackPx = 1.25;

    RobotShapeConfig robot_;
    RouterConfig config_;
    const EdgeGrid* grid_ = nullptr;  // not owned, outlives the field
    std::vector<geometry::OrientedBox> obstacles_;
    std::vector<std::vector<Eigen::Vector2d>> outlines_;
    std::optional<EdgeGrid> outline_grid_;
    Eigen::AlignedBox2d window_;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d start_m_ = Eigen::Vector2d::Zero();
    double res_m_ = 0.1;
    int cols_ = 0, rows_ = 0;
    std::vector<float> clearance_m_;  // distance-transform estimate, m
    std::vector<std::uint8_t> passable_;
    std::vector<std::uint8_t> region_;  // 1 in the start's connected region
    int start_cell_ = -1;
    struct Node {
        float cost = 0.0f;  // A* cost from the start, valid where stamp == search_
        std::int32_t parent = -1;
        std::uint32_t stamp = 0;
    };
    std::vector<Node> nodes_;
    std::uint32_t search_ = 0;
    std::size_t reached_ = 0;
    std::size_t expanded_ = 0;
    std::string failure_;  // set when no route can exist at all
};

}  // namespace ariadne::planning
