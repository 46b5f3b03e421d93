#include "scan_processing/BoxFitting.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace ariadne::scan_processing {

double MinAreaRectYaw(const std::vector<Eigen::Vector2d>& footprint_xy) {
    if (footprint_xy.size() < 2) return 0.0;
    // minAreaRect works in float: subtract the mean first so that far boxes keep mm precision.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : footprint_xy) mean += p;
    mean /= static_cast<double>(footprint_xy.size());
    std::vector<cv::Point2f> pts;
    pts.reserve(footprint_xy.size());
    for (const auto& p : footprint_xy) {
        pts.emplace_back(static_cast<float>(p.x() - mean.x()),
                         static_cast<float>(p.y() - mean.y()));
    }
    const cv::RotatedRect rect = cv::minAreaRect(pts);
    cv::Point2f corners[4];
    rect.points(corners);
    // Edges 0-1 and 1-2 are two perpendicular sides; take the longer as the box's x axis.
    Eigen::Vector2d e01(corners[1].x - corners[0].x, corners[1].y - corners[0].y);
    const Eigen::Vector2d e12(corners[2].x - corners[1].x, corners[2].y - corners[1].y);
    if (e12.norm() > e01.norm()) e01 = e12;
    if (e01.norm() < 1e-9) return 0.0;
    double yaw = std::atan2(e01.y(), e01.x());
    if (yaw > std::numbers::pi / 2) yaw -= std::numbers::pi;
    if (yaw <= -std::numbers::pi / 2) yaw += std::numbers::pi;
    return yaw;
}

geometry::OrientedBox FitBoxWithYaw(const std::vector<Eigen::Vector2d>& footprint_xy,
                                    double yaw_rad, double z_min_m, double z_max_m,
                                    double margin_m) {
    geometry::OrientedBox box;
    box.z_min_m = z_min_m;
    box.z_max_m = z_max_m;
    box.yaw_rad = yaw_rad;
    if (footprint_xy.empty()) return box;
    const Eigen::Vector2d ax(std::cos(yaw_rad), std::sin(yaw_rad)),
        ay(-std::sin(yaw_rad), std::cos(yaw_rad));
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                    hi = -lo;
    for (const auto& p : footprint_xy) {
        const Eigen::Vector2d q(p.dot(ax), p.dot(ay));
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    box.center_xy = mid.x() * ax + mid.y() * ay;
    box.half_extent = 0.5 * (hi - lo) + Eigen::Vector2d::Constant(margin_m);
    return box;
}

geometry::OrientedBox FitFootprintBox(const std::vector<Eigen::Vector2d>& footprint_xy,
                                      double z_min_m, double z_max_m, double margin_m) {
    return FitBoxWithYaw(footprint_xy, MinAreaRectYaw(footprint_xy), z_min_m, z_max_m, margin_m);
}

}  // namespace ariadne::scan_processing
