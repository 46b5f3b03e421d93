#include "planning/Router.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {
namespace {

struct Extent {
    Eigen::Vector2d lo, hi;
};

Extent PolygonExtent(const std::vector<geometry::LabeledPolygon>& polygons) {
    Extent e{Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
             Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity())};
    for (const auto& polygon : polygons) {
        for (const auto& v : polygon.outer.vertices) {
            e.lo = e.lo.cwiseMin(v);
            e.hi = e.hi.cwiseMax(v);
        }
    }
    return e;
}

}  // namespace

RouteField::RouteField(const std::vector<geometry::LabeledPolygon>& polygons, const EdgeGrid& grid,
                       const std::vector<geometry::OrientedBox>& obstacles,
                       const Eigen::Vector2d& start_m, const RobotShapeConfig& robot,
                       const RouterConfig& config, const std::optional<Eigen::AlignedBox2d>& window,
                       const std::vector<std::vector<Eigen::Vector2d>>& outlines)
    : robot_(robot), config_(config), grid_(&grid), start_m_(start_m) {
    SetObstacles(obstacles, outlines);
    Extent extent = PolygonExtent(polygons);
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(config.max_route_radius_m);
    Eigen::AlignedBox2d bound(start_m - reach, start_m + reach);
    if (window) bound = bound.intersection(*window);
    extent.lo = extent.lo.cwiseMax(bound.min());
    extent.hi = extent.hi.cwiseMin(bound.max());
    window_ = Eigen::AlignedBox2d(extent.lo, extent.hi);
    if (!(extent.hi.x() > extent.lo.x() && extent.hi.y() > extent.lo.y())) {
        failure_ = "the map has no area to route through near the robot";
        return;
    }
    const Eigen::Vector2d size = extent.hi - extent.lo;
    res_m_ = std::max(config.resolution_m,
                      std::sqrt(size.x() * size.y() / static_cast<double>(config.max_cells)));
    const int pad = 2;
    origin_ = extent.lo - Eigen::Vector2d::Constant(pad * res_m_);
    cols_ = static_cast<int>(std::ceil(size.x() / res_m_)) + 2 * pad;
    rows_ = static_cast<int>(std::ceil(size.y() / res_m_)) + 2 * pad;
    BuildPassable(polygons);
    MarkStartRegion(start_m);
}

int RouteField::CellOf(const Eigen::Vector2d& p) const {
    const double c = std::floor((p.x() - origin_.x()) / res_m_);
    const double r = std::floor((p.y() - origin_.y()) / res_m_);
    if (!(c >= 0 && r >= 0 && c < cols_ && r < rows_)) return -1;
    return static_cast<int>(r) * cols_ + static_cast<int>(c);
}

Eigen::Vector2d RouteField::CenterOf(int cell) const {
    return origin_ + res_m_ * Eigen::Vector2d(cell % cols_ + 0.5, cell / cols_ + 0.5);
}

template <typename Visit>
void RouteField::ForEachMove(int cell, Visit&& visit) const {
    const int c = cell % cols_, r = cell / cols_;
    for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
            if ((dr == 0 && dc == 0) || c + dc < 0 || r + dr < 0 || c + dc >= cols_ ||
                r + dr >= rows_) {
                continue;
            }
            const int next = cell + dr * cols_ + dc;
            if (!passable_[next]) continue;
            const bool diagonal = dr != 0 && dc != 0;
            if (diagonal && (!passable_[cell + dc] || !passable_[cell + dr * cols_])) continue;
            visit(next, diagonal ? std::sqrt(2.0) * res_m_ : res_m_);
        }
    }
}

void RouteField::MarkStartRegion(const Eigen::Vector2d& start_m) {
    start_cell_ = CellOf(start_m);
    if (start_cell_ < 0) {
        failure_ = "the robot is outside the routing raster";
        return;
    }
    // A robot parked closer to a wall than the inscribed clearance may still leave: free cells
    // within its turning radius of the start are passable.
    const double escape = CircumscribedClearance(robot_) + res_m_;
    const int reach = static_cast<int>(std::ceil(escape / res_m_));
    for (int dr = -reach; dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
            const int c = start_cell_ % cols_ + dc, r = start_cell_ / cols_ + dr;
            if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
            const int cell = r * cols_ + c;
            if ((CenterOf(cell) - start_m).norm() <= escape && clearance_m_[cell] > 0.0f) {
                passable_[cell] = 1;
            }
        }
    }
    passable_[start_cell_] = 1;
    // The start's region. A diagonal move needs both orthogonal neighbours passable, so the
    // moves connect exactly the 4-connected components: a 4-connected flood fill finds it.
    region_.assign(passable_.size(), 0);
    std::vector<int> todo{start_cell_};
    region_[start_cell_] = 1;
    const auto visit = [&](int next) {
        if (passable_[next] && !region_[next]) {
            region_[next] = 1;
            todo.push_back(next);
        }
    };
    while (!todo.empty()) {
        const int cell = todo.back();
        todo.pop_back();
        ++reached_;
        const int c = cell % cols_;
        if (c > 0) visit(cell - 1);
        if (c + 1 < cols_) visit(cell + 1);
        if (cell >= cols_) visit(cell - cols_);
        if (cell + cols_ < static_cast<int>(passable_.size())) visit(cell + cols_);
    }
    nodes_.assign(passable_.size(), Node{});
}

// The goal cell, or the nearest cell of the start's region next to it (the raster is coarser
// than the map, and the goal's own cell may fail the conservative test); -1 when none.
int RouteField::TargetCell(const Eigen::Vector2d& goal_m) const {
    const int goal = CellOf(goal_m);
    if (goal < 0 || region_[goal]) return goal;
    const double near = InscribedClearance(robot_) + 2.0 * res_m_;
    const int reach = static_cast<int>(std::ceil(near / res_m_));
    int best = -1;
    double best_gap = near;
    for (int dr = -reach; dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
            const int c = goal % cols_ + dc, r = goal / cols_ + dr;
            if (c < 0 || r < 0 || c >= cols_ || r >= rows_ || !region_[r * cols_ + c]) continue;
            const double gap = (CenterOf(r * cols_ + c) - goal_m).norm();
            if (gap <= best_gap) best_gap = gap, best = r * cols_ + c;
        }
    }
    return best;
}

// A* from the start to target; the step cost (length times a clearance penalty >= 1) keeps the
// octile distance an admissible and consistent heuristic.
bool RouteField::Search(int target) {
    if (++search_ == 0) {
        for (Node& node : nodes_) node.stamp = 0;
        search_ = 1;
    }
    const int goal_c = target % cols_, goal_r = target / cols_;
    const auto heuristic = [&](int cell) {  // octile distance, m
        const int dc = std::abs(cell % cols_ - goal_c), dr = std::abs(cell / cols_ - goal_r);
        return static_cast<float>(res_m_ *
                                  (std::max(dc, dr) + (std::sqrt(2.0) - 1.0) * std::min(dc, dr)));
    };
    // Steps into cells closer to obstacles than the turning radius cost more.
    const float preferred = static_cast<float>(CircumscribedClearance(robot_));
    const float weight = static_cast<float>(config_.clearance_weight) / preferred;
    using Item = std::pair<float, int>;  // f = g + h
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    nodes_[start_cell_] = {0.0f, -1, search_};
    open.push({heuristic(start_cell_), start_cell_});
    expanded_ = 0;
    while (!open.empty()) {
        const auto [f, cell] = open.top();
        open.pop();
        const float g = nodes_[cell].cost;
        if (f > g + heuristic(cell) + 1e-4f) continue;  // a stale entry
        ++expanded_;
        if (cell == target) return true;
        ForEachMove(cell, [&](int next, double step) {
            const float factor = 1.0f + weight * std::max(0.0f, preferred - clearance_m_[next]);
            const float total = g + static_cast<float>(step) * factor;
            Node& node = nodes_[next];
            if (node.stamp == search_ && total >= node.cost) return;
            node = {total, cell, search_};
            open.push({total + heuristic(next), next});
        });
    }
    return false;
}

// True when the robot's centre can follow a -> b: every sample lies in a passable cell whose
// clearance estimate is at least need_m, and the inscribed disc around it is free, tested
// exactly where the estimate leaves doubt (a sample may lie half a cell from its cell's centre).
bool RouteField::LineClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, float need_m) const {
    const double inscribed = InscribedClearance(robot_);
    const double certain = inscribed + (kSlackPx + 0.75) * res_m_;
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * res_m_))));
    for (int i = 0; i <= steps; ++i) {
        const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
        const int cell = CellOf(p);
        if (cell < 0 || !passable_[cell] || clearance_m_[cell] < need_m) return false;
        if (clearance_m_[cell] < certain && !DiscFree(p, inscribed)) {
            return false;
        }
    }
    return true;
}

// Greedy line-of-sight pulling along the raw cells [begin, end] from the exact point from_m to
// the exact point to_m. A line may pass no closer to obstacles than the raw route did between
// its ends; a point where the robot turns must leave room to turn on the spot (the turning
// radius) wherever the raw route offers such a point, so narrow doors are driven straight
// through and turns happen before and after them. The result starts with from_m.
std::vector<Eigen::Vector2d> RouteField::Pull(const std::vector<int>& cells, std::size_t begin,
                                              std::size_t end, const Eigen::Vector2d& from_m,
                                              const Eigen::Vector2d& to_m) const {
    const float turning = static_cast<float>(CircumscribedClearance(robot_));
    const auto at = [&](std::size_t j) {
        return j == begin ? from_m : (j == end ? to_m : CenterOf(cells[j]));
    };
    std::vector<Eigen::Vector2d> points{from_m};
    std::size_t i = begin;
    while (i < end) {
        std::size_t farthest = i + 1, farthest_turnable = begin;
        float lowest = std::min(clearance_m_[cells[i]], clearance_m_[cells[i + 1]]);
        for (std::size_t j = i + 1; j <= end; ++j) {
            lowest = std::min(lowest, clearance_m_[cells[j]]);
            if (j > i + 1 && !LineClear(at(i), at(j), std::min(turning, lowest))) break;
            farthest = j;
            if (clearance_m_[cells[j]] >= turning || j == end) farthest_turnable = j;
        }
        const std::size_t next = farthest_turnable > i ? farthest_turnable : farthest;
        points.push_back(at(next));
        i = next;
    }
    if (points.size() == 1) points.push_back(to_m);
    return points;
}

Route RouteField::RouteTo(const Eigen::Vector2d& goal_m) {
    Route route;
    if (!failure_.empty()) {
        route.reason = failure_;
        return route;
    }
    if (CellOf(goal_m) < 0) {
        route.reason = "the goal lies outside the routing window (at most " +
                       std::to_string(static_cast<int>(config_.max_route_radius_m)) +
                       " m from the robot along x and y)";
        return route;
    }
    const int target = TargetCell(goal_m);
    if (target < 0 || !Search(target)) {
        route.reason = "no route for the inflated footprint (" + std::to_string(reached_) +
                       " raster cells reachable from the robot)";
        return route;
    }
    std::vector<int> cells;
    for (int cell = target; cell >= 0; cell = nodes_[cell].parent) cells.push_back(cell);
    std::reverse(cells.begin(), cells.end());
    const std::vector<Eigen::Vector2d> points =
        config_.door_passes ? PullWithPasses(cells, goal_m)
                            : Pull(cells, 0, cells.size() - 1, start_m_, goal_m);
    route.found = true;
    route.waypoints_m.assign(points.begin() + 1, points.end());
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        route.length_m += (points[i + 1] - points[i]).norm();
    return route;
}

}  // namespace ariadne::planning
