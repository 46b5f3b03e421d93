#include "planning/PlanImage.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "geometry/Angles.hpp"
#include "planning/Format.hpp"
#include "planning/RobotFootprint.hpp"

namespace ariadne::planning {
namespace {

const cv::Scalar kFree(235, 235, 235), kSeen(0, 0, 0), kUnseen(0, 0, 220), kBox(60, 110, 160),
    kRobot(200, 90, 20), kChosen(40, 160, 40), kRejected(170, 170, 170), kNoOverlap(0, 150, 255);

struct Canvas {
    cv::Mat image;
    Eigen::Vector2d lo = Eigen::Vector2d::Zero();
    double scale = 1.0;
    int margin = 0;

    cv::Point Px(const Eigen::Vector2d& p) const {
        return {margin + static_cast<int>(std::lround((p.x() - lo.x()) * scale)),
                image.rows - margin - static_cast<int>(std::lround((p.y() - lo.y()) * scale))};
    }
    std::vector<cv::Point> Px(const geometry::Ring2& ring) const {
        std::vector<cv::Point> out;
        for (const auto& v : ring) out.push_back(Px(v));
        return out;
    }
};

Canvas MakeCanvas(const MapSlice& slice, const geometry::Pose2& robot,
                  const PlanImageConfig& config) {
    Eigen::Vector2d lo = robot.Translation(), hi = robot.Translation();
    for (const auto& polygon : slice.polygons) {
        for (const auto& v : polygon.outer.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    const Eigen::Vector2d size = (hi - lo).cwiseMax(1.0);
    Canvas canvas;
    canvas.lo = lo;
    canvas.margin = config.margin_px;
    canvas.scale = std::min(config.pixels_per_m,
                            (config.max_side_px - 2.0 * config.margin_px) / size.maxCoeff());
    const int cols = static_cast<int>(std::ceil(size.x() * canvas.scale)) + 2 * config.margin_px;
    const int rows =
        static_cast<int>(std::ceil(size.y() * canvas.scale)) + 2 * config.margin_px + 40;
    canvas.image = cv::Mat(rows, cols, CV_8UC3, cv::Scalar(255, 255, 255));
    return canvas;
}

void DrawMap(Canvas& canvas, const MapSlice& slice) {
    for (const auto& polygon : slice.polygons) {
        cv::fillPoly(canvas.image,
                     std::vector<std::vector<cv::Point>>{canvas.Px(polygon.outer.vertices)}, kFree);
        for (const auto& hole : polygon.holes) {
            cv::fillPoly(canvas.image,
                         std::vector<std::vector<cv::Point>>{canvas.Px(hole.vertices)},
                         cv::Scalar(255, 255, 255));
        }
    }
    for (const auto& polygon : slice.polygons) {
        for (const auto& e : geometry::Edges(polygon)) {
            if (e.label == geometry::EdgeLabel::kSeen) {
                cv::line(canvas.image, canvas.Px(e.a), canvas.Px(e.b), kSeen, 2, cv::LINE_AA);
                continue;
            }
            const double length = (e.b - e.a).norm();
            const int dashes = std::max(1, static_cast<int>(length * canvas.scale / 8.0));
            for (int k = 0; k < dashes; k += 2) {  // dashed, as in the paper's figures
                const Eigen::Vector2d a = e.a + (e.b - e.a) * (static_cast<double>(k) / dashes);
                const Eigen::Vector2d b = e.a + (e.b - e.a) * (static_cast<double>(k + 1) / dashes);
                cv::line(canvas.image, canvas.Px(a), canvas.Px(b), kUnseen, 2, cv::LINE_AA);
            }
        }
    }
}

void DrawFootprint(Canvas& canvas, const geometry::Pose2& pose, const RobotShapeConfig& robot,
                   const cv::Scalar& color) {
    RobotShapeConfig bare = robot;
    bare.clearance_margin_m = 0.0;
    const auto corners = geometry::FootprintCorners(FootprintAt(pose, bare));
    std::vector<cv::Point> pts;
    for (const auto& c : corners) pts.push_back(canvas.Px(c));
    cv::polylines(canvas.image, pts, true, color, 2, cv::LINE_AA);
    const Eigen::Vector2d tip =
        pose.Translation() +
        0.6 * robot.length_m * Eigen::Vector2d(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
    cv::arrowedLine(canvas.image, canvas.Px(pose.Translation()), canvas.Px(tip), color, 2,
                    cv::LINE_AA, 0, 0.3);
}

void DrawFan(Canvas& canvas, const geometry::Pose2& pose, double radius_m) {
    const int r = std::max(2, static_cast<int>(radius_m * canvas.scale));
    const int from = static_cast<int>(std::lround(-geometry::RadToDeg(pose.yaw_rad) - 90.0));
    std::vector<cv::Point> wedge;
    cv::ellipse2Poly(canvas.Px(pose.Translation()), {r, r}, 0, from, from + 180, 3, wedge);
    wedge.push_back(canvas.Px(pose.Translation()));
    cv::Mat overlay = canvas.image.clone();
    cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{wedge}, kChosen);
    cv::addWeighted(overlay, 0.25, canvas.image, 0.75, 0.0, canvas.image);
}

bool Rated(CandidateStatus s) {
    return s == CandidateStatus::kChosen || s == CandidateStatus::kReachable ||
           s == CandidateStatus::kNotChecked || s == CandidateStatus::kUnreachable ||
           s == CandidateStatus::kCheckBudgetExhausted;
}

void DrawCandidates(Canvas& canvas, const SlicePlan& plan) {
    double best = 0.0;
    for (const Candidate& c : plan.candidates) best = std::max(best, c.bound_score);
    cv::Mat ramp(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(i) = static_cast<std::uint8_t>(i);
    cv::Mat colors;
    cv::applyColorMap(ramp, colors, cv::COLORMAP_VIRIDIS);
    for (const Candidate& c : plan.candidates) {
        const cv::Point p = canvas.Px(c.T_map_view.Translation());
        if (c.status == CandidateStatus::kFootprintHitsBox ||
            c.status == CandidateStatus::kFootprintHitsEdge) {
            cv::drawMarker(canvas.image, p, kRejected, cv::MARKER_CROSS, 6, 1);
        } else if (c.status == CandidateStatus::kOverlapTooSmall) {
            cv::circle(canvas.image, p, 2, kNoOverlap, cv::FILLED);
        } else if (!Rated(c.status)) {
            cv::circle(canvas.image, p, 2, kRejected, cv::FILLED);
        } else {
            const double share = best > 0.0 ? c.bound_score / best : 0.0;
            const cv::Vec3b v = colors.at<cv::Vec3b>(static_cast<int>(std::lround(255 * share)));
            cv::circle(canvas.image, p, 3 + static_cast<int>(3 * share),
                       cv::Scalar(v[0], v[1], v[2]), cv::FILLED, cv::LINE_AA);
            if (c.status == CandidateStatus::kUnreachable)
                cv::circle(canvas.image, p, 8, kUnseen, 1, cv::LINE_AA);
        }
    }
}

void DrawText(Canvas& canvas, const NextBestViewPlan& plan, const SlicePlan& slice) {
    std::string text =
        "slice " + FormatNumber(slice.height_m) + " m: " + std::string(ToString(slice.status));
    if (slice.chosen) {
        const Candidate& c = slice.candidates[*slice.chosen];
        text += "  V=" + std::to_string(c.gain_rays) + "  score=" + FormatNumber(c.score) +
                "  d=" + FormatNumber(c.path_length_m) + " m" + (c.routed ? " (routed)" : "");
    }
    text += "  " + FormatNumber(plan.planning_time_ms) + " ms";
    cv::putText(canvas.image, text, {10, canvas.image.rows - 14}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat RenderPlan(const PlanningInput& input, const NextBestViewPlan& plan, std::size_t slice,
                   const PlanImageConfig& config) {
    if (slice >= input.slices.size() || slice >= plan.slices.size()) {
        cv::Mat image(60, 480, CV_8UC3, cv::Scalar(255, 255, 255));
        cv::putText(image,
                    "no slice " + std::to_string(slice) +
                        " in this plan: " + std::string(ToString(plan.status)),
                    {10, 35}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        return image;
    }
    const SlicePlan& slice_plan = plan.slices[slice];
    Canvas canvas = MakeCanvas(input.slices[slice], input.T_map_robot, config);
    DrawMap(canvas, input.slices[slice]);
    geometry::OrientedBox robot_range;
    robot_range.z_max_m = config.robot.height_m;
    for (const auto& box : input.boxes) {  // obstacles filled, boxes above the robot outlined
        std::vector<cv::Point> pts;
        for (const auto& c : geometry::FootprintCorners(box)) pts.push_back(canvas.Px(c));
        if (geometry::VerticalOverlap(box, robot_range)) {
            cv::fillConvexPoly(canvas.image, pts, kBox, cv::LINE_AA);
        } else {
            cv::polylines(canvas.image, pts, true, kBox, 1, cv::LINE_AA);
        }
    }
    DrawCandidates(canvas, slice_plan);
    if (slice_plan.chosen) {
        const Candidate& view = slice_plan.candidates[*slice_plan.chosen];
        DrawFan(canvas, view.T_map_view, config.fan_radius_m);
        std::vector<cv::Point> route{canvas.Px(input.T_map_robot.Translation())};
        for (const auto& w : slice_plan.waypoints_m) route.push_back(canvas.Px(w));
        cv::polylines(canvas.image, route, false, kChosen, 2, cv::LINE_AA);
        DrawFootprint(canvas, view.T_map_view, config.robot, kChosen);
    }
    DrawFootprint(canvas, input.T_map_robot, config.robot, kRobot);
    DrawText(canvas, plan, slice_plan);
    return canvas.image;
}

std::string WritePng(const std::filesystem::path& path, const cv::Mat& image) {
    try {
        if (!cv::imwrite(path.string(), image)) return "cannot write PNG " + path.string();
    } catch (const cv::Exception& e) {
        return "cannot write PNG " + path.string() + ": " + e.what();
    }
    return {};
}

}  // namespace ariadne::planning
