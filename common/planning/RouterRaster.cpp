// How RouteField sees its obstacles: the raster of free space and the exact tests against the
// map's edges and the obstacles (boxes, or convex outlines).
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "planning/RobotFootprint.hpp"
#include "planning/Router.hpp"

namespace ariadne::planning {
namespace {

constexpr int kShift = 4;  // OpenCV sub-pixel bits for drawing

// The free polygon minus edges, boxes and outlines, 255 = free, as a raster whose cell (c, r)
// covers [origin + res (c, r), origin + res (c + 1, r + 1)].
cv::Mat RasterizeFree(const std::vector<geometry::LabeledPolygon>& polygons, const EdgeGrid& grid,
                      const std::vector<geometry::OrientedBox>& obstacles,
                      const std::vector<std::vector<Eigen::Vector2d>>& outlines,
                      const Eigen::Vector2d& origin, double res_m, int cols, int rows) {
    const double scale = (1 << kShift) / res_m;
    const auto to_px = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d q =
            (p - origin) * scale - Eigen::Vector2d::Constant(0.5 * (1 << kShift));
        return cv::Point(static_cast<int>(std::lround(q.x())),
                         static_cast<int>(std::lround(q.y())));
    };
    const auto ring_px = [&](const geometry::LabeledRing& ring) {
        std::vector<cv::Point> pts;
        for (const auto& v : ring.vertices) pts.push_back(to_px(v));
        return pts;
    };
    cv::Mat free(rows, cols, CV_8U, cv::Scalar(0));
    for (const auto& polygon : polygons) {
        cv::fillPoly(free, std::vector<std::vector<cv::Point>>{ring_px(polygon.outer)}, 255,
                     cv::LINE_8, kShift);
        std::vector<std::vector<cv::Point>> holes;
        for (const auto& hole : polygon.holes) holes.push_back(ring_px(hole));
        if (!holes.empty()) cv::fillPoly(free, holes, 0, cv::LINE_8, kShift);
    }
    for (const auto& e : grid.Edges()) {
        cv::line(free, to_px(e.a), to_px(e.b), 0, 1, cv::LINE_8, kShift);
    }
    const auto fill = [&](const std::vector<cv::Point>& pts) {
        cv::fillConvexPoly(free, pts, 0, cv::LINE_8, kShift);
        cv::polylines(free, pts, true, 0, 1, cv::LINE_8, kShift);
    };
    for (const auto& box : obstacles) {
        std::vector<cv::Point> pts;
        for (const auto& c : geometry::FootprintCorners(box)) pts.push_back(to_px(c));
        fill(pts);
    }
    for (const auto& outline : outlines) {
        std::vector<cv::Point> pts;
        for (const auto& v : outline) pts.push_back(to_px(v));
        if (!pts.empty()) fill(pts);
    }
    return free;
}

std::vector<geometry::LabeledSegment> OutlineEdges(
    const std::vector<std::vector<Eigen::Vector2d>>& outlines) {
    std::vector<geometry::LabeledSegment> edges;
    for (const auto& outline : outlines) {
        for (std::size_t i = 0; i < outline.size(); ++i) {
            edges.push_back(
                {outline[i], outline[(i + 1) % outline.size()], geometry::EdgeLabel::kSeen});
        }
    }
    return edges;
}

// Inside (or on) a convex counter-clockwise polygon of three or more vertices.
bool InConvex(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p) {
    if (outline.size() < 3) return false;
    for (std::size_t i = 0; i < outline.size(); ++i) {
        const Eigen::Vector2d a = outline[i], b = outline[(i + 1) % outline.size()];
        const Eigen::Vector2d ab = b - a, ap = p - a;
        if (ab.x() * ap.y() - ab.y() * ap.x() < 0.0) return false;
    }
    return true;
}

}  // namespace

void RouteField::SetObstacles(const std::vector<geometry::OrientedBox>& boxes,
                              const std::vector<std::vector<Eigen::Vector2d>>& outlines) {
    if (outlines.empty()) {
        obstacles_ = boxes;
    } else {
        outlines_ = outlines;
        outline_grid_.emplace(OutlineEdges(outlines));
    }
}

bool RouteField::DiscFree(const Eigen::Vector2d& p, double radius_m) const {
    if (!outline_grid_) return DiscIsFree(p, radius_m, *grid_, obstacles_);
    if (!DiscIsFree(p, radius_m, *grid_, {}) || outline_grid_->AnyEdgeWithin(p, radius_m)) {
        return false;
    }
    return std::none_of(outlines_.begin(), outlines_.end(),
                        [&](const auto& outline) { return InConvex(outline, p); });
}

std::optional<NearestObstacle> RouteField::Nearest(const Eigen::Vector2d& p, double max_m,
                                                   const std::optional<HalfPlane>& side) const {
    if (!outline_grid_) return NearestObstacleWithin(p, max_m, *grid_, obstacles_, side);
    auto best = NearestObstacleWithin(p, max_m, *grid_, {}, side);
    const auto other = NearestObstacleWithin(p, max_m, *outline_grid_, {}, side);
    if (other && (!best || other->distance_m < best->distance_m)) best = other;
    return best;
}

void RouteField::BuildPassable(const std::vector<geometry::LabeledPolygon>& polygons) {
    const cv::Mat free =
        RasterizeFree(polygons, *grid_, obstacles_, outlines_, origin_, res_m_, cols_, rows_);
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
            passable_[cell] = clearance - slack >= need || DiscFree(CenterOf(cell), need);
        }
    }
}

}  // namespace ariadne::planning
