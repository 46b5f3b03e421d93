#include "planning/Router.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <opencv2/imgproc.hpp>

#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kShift = 4;  // OpenCV sub-pixel bits for drawing
// How far the true distance to an obstacle may differ from the raster's: a drawn line's pixels
// lie within about 1.12 px of every point of the line.
constexpr double kSlackPx = 1.25;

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
                       const RouterConfig& config)
    : robot_(robot), config_(config), start_m_(start_m) {
    const Extent extent = PolygonExtent(polygons);
    if (!(extent.hi.x() > extent.lo.x() && extent.hi.y() > extent.lo.y())) {
        failure_ = "the map has no area to route through";
        return;
    }
    const Eigen::Vector2d size = extent.hi - extent.lo;
    res_m_ = std::max(config.resolution_m,
                      std::sqrt(size.x() * size.y() / static_cast<double>(config.max_cells)));
    const int pad = 2;
    origin_ = extent.lo - Eigen::Vector2d::Constant(pad * res_m_);
    cols_ = static_cast<int>(std::ceil(size.x() / res_m_)) + 2 * pad;
    rows_ = static_cast<int>(std::ceil(size.y() / res_m_)) + 2 * pad;
    BuildPassable(polygons, grid, obstacles);
    RunDijkstra(start_m);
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

void RouteField::BuildPassable(const std::vector<geometry::LabeledPolygon>& polygons,
                               const EdgeGrid& grid,
                               const std::vector<geometry::OrientedBox>& obstacles) {
    const double scale = (1 << kShift) / res_m_;
    const auto to_px = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d q = (p - origin_) * scale - Eigen::Vector2d::Constant(0.5 * (1 << kShift));
        return cv::Point(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    };
    const auto ring_px = [&](const geometry::LabeledRing& ring) {
        std::vector<cv::Point> pts;
        for (const auto& v : ring.vertices) pts.push_back(to_px(v));
        return pts;
    };
    cv::Mat free(rows_, cols_, CV_8U, cv::Scalar(0));
    for (const auto& polygon : polygons) {
        cv::fillPoly(free, std::vector<std::vector<cv::Point>>{ring_px(polygon.outer)}, 255,
                     cv::LINE_8, kShift);
        std::vector<std::vector<cv::Point>> holes;
        for (const auto& hole : polygon.holes) holes.push_back(ring_px(hole));
        if (!holes.empty()) cv::fillPoly(free, holes, 0, cv::LINE_8, kShift);
    }
    for (const auto& e : grid.Edges()) cv::line(free, to_px(e.a), to_px(e.b), 0, 1, cv::LINE_8, kShift);
    for (const auto& box : obstacles) {
        std::vector<cv::Point> pts;
        for (const auto& c : geometry::FootprintCorners(box)) pts.push_back(to_px(c));
        cv::fillConvexPoly(free, pts, 0, cv::LINE_8, kShift);
        cv::polylines(free, pts, true, 0, 1, cv::LINE_8, kShift);
    }
    cv::Mat dist;
    cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const double need = InscribedClearance(robot_);
    const double slack = kSlackPx * res_m_;
    const std::size_t n = static_cast<std::size_t>(cols_) * rows_;
    clearance_m_.resize(n);
    passable_.assign(n, 0);
    for (int r = 0; r < rows_; ++r) {
        for (int c = 0; c < cols_; ++c) {
            const int cell = r * cols_ + c;
            const double clearance = dist.at<float>(r, c) * res_m_;
            clearance_m_[cell] = static_cast<float>(clearance);
            if (free.at<std::uint8_t>(r, c) == 0 || clearance + slack < need) continue;
            passable_[cell] = clearance - slack >= need ||
                              DiscIsFree(CenterOf(cell), need, grid, obstacles);
        }
    }
}

void RouteField::RunDijkstra(const Eigen::Vector2d& start_m) {
    const int start = CellOf(start_m);
    if (start < 0) {
        failure_ = "the robot is outside the routing raster";
        return;
    }
    // A robot parked closer to a wall than the inscribed clearance may still leave: free cells
    // within its turning radius of the start are passable.
    const double escape = CircumscribedClearance(robot_) + res_m_;
    const int reach = static_cast<int>(std::ceil(escape / res_m_));
    for (int dr = -reach; dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
            const int c = start % cols_ + dc, r = start / cols_ + dr;
            if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
            const int cell = r * cols_ + c;
            if ((CenterOf(cell) - start_m).norm() <= escape && clearance_m_[cell] > 0.0f) {
                passable_[cell] = 1;
            }
        }
    }
    passable_[start] = 1;
    const std::size_t n = passable_.size();
    cost_.assign(n, kInf);
    parent_.assign(n, -1);
    const double preferred = CircumscribedClearance(robot_);
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    cost_[start] = 0.0f;
    open.push({0.0f, start});
    while (!open.empty()) {
        const auto [cost, cell] = open.top();
        open.pop();
        if (cost > cost_[cell]) continue;
        ++reached_;
        const int c = cell % cols_, r = cell / cols_;
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                if ((dr == 0 && dc == 0) || c + dc < 0 || r + dr < 0 || c + dc >= cols_ ||
                    r + dr >= rows_) {
                    continue;
                }
                const int next = cell + dr * cols_ + dc;
                if (!passable_[next]) continue;
                if (dr != 0 && dc != 0 && (!passable_[cell + dc] || !passable_[cell + dr * cols_])) {
                    continue;  // no cutting corners
                }
                const double shortfall = std::max(0.0, preferred - clearance_m_[next]) / preferred;
                const double step = res_m_ * ((dr != 0 && dc != 0) ? std::sqrt(2.0) : 1.0);
                const float total =
                    cost + static_cast<float>(step * (1.0 + config_.clearance_weight * shortfall));
                if (total < cost_[next]) {
                    cost_[next] = total;
                    parent_[next] = cell;
                    open.push({total, next});
                }
            }
        }
    }
}

bool RouteField::LineClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, float need_m) const {
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * res_m_))));
    for (int i = 0; i <= steps; ++i) {
        const int cell = CellOf(a + (b - a) * (static_cast<double>(i) / steps));
        if (cell < 0 || !passable_[cell] || clearance_m_[cell] < need_m) return false;
    }
    return true;
}

std::vector<Eigen::Vector2d> RouteField::Pull(const std::vector<int>& cells) const {
    const float preferred = static_cast<float>(CircumscribedClearance(robot_));
    std::vector<Eigen::Vector2d> points{CenterOf(cells.front())};
    std::size_t i = 0;
    while (i + 1 < cells.size()) {
        std::size_t next = i + 1;
        float lowest = std::min(clearance_m_[cells[i]], clearance_m_[cells[i + 1]]);
        for (std::size_t j = i + 2; j < cells.size(); ++j) {
            lowest = std::min(lowest, clearance_m_[cells[j]]);
            if (!LineClear(CenterOf(cells[i]), CenterOf(cells[j]), std::min(preferred, lowest))) break;
            next = j;
        }
        points.push_back(CenterOf(cells[next]));
        i = next;
    }
    return points;
}

Route RouteField::RouteTo(const Eigen::Vector2d& goal_m) const {
    Route route;
    if (!failure_.empty()) {
        route.reason = failure_;
        return route;
    }
    const int goal = CellOf(goal_m);
    if (goal < 0) {
        route.reason = "the goal is outside the routing raster";
        return route;
    }
    // The goal cell, or the best reached cell next to it (the raster is coarser than the map).
    int best = std::isfinite(cost_[goal]) ? goal : -1;
    const double near = InscribedClearance(robot_) + 2.0 * res_m_;
    const int reach = static_cast<int>(std::ceil(near / res_m_));
    double best_cost = best >= 0 ? cost_[goal] : std::numeric_limits<double>::infinity();
    for (int dr = -reach; goal != best && dr <= reach; ++dr) {
        for (int dc = -reach; dc <= reach; ++dc) {
            const int c = goal % cols_ + dc, r = goal / cols_ + dr;
            if (c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
            const int cell = r * cols_ + c;
            const double gap = (CenterOf(cell) - goal_m).norm();
            if (!std::isfinite(cost_[cell]) || gap > near) continue;
            if (cost_[cell] + gap < best_cost) best_cost = cost_[cell] + gap, best = cell;
        }
    }
    if (best < 0) {
        route.reason = "no route for the inflated footprint (" + std::to_string(reached_) +
                       " raster cells reachable from the robot)";
        return route;
    }
    std::vector<int> cells;
    for (int cell = best; cell >= 0; cell = parent_[cell]) cells.push_back(cell);
    std::reverse(cells.begin(), cells.end());
    std::vector<Eigen::Vector2d> points = Pull(cells);
    points.front() = start_m_;
    if (points.size() == 1) points.push_back(goal_m);
    points.back() = goal_m;
    route.found = true;
    route.waypoints_m.assign(points.begin() + 1, points.end());
    for (std::size_t i = 0; i + 1 < points.size(); ++i) route.length_m += (points[i + 1] - points[i]).norm();
    return route;
}

}  // namespace ariadne::planning
