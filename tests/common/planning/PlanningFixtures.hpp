#pragma once

// Test-side helpers for the planning tests (and the planning benchmarks): maps built in code and
// a simple reachability check of our own. Header-only; not part of the library.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Angles.hpp"
#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "planning/EdgeGrid.hpp"
#include "planning/PlanningConfig.hpp"
#include "planning/PlanningInput.hpp"
#include "planning/Reachability.hpp"

namespace ariadne::planning::test {

using geometry::EdgeLabel;
using geometry::LabeledPolygon;
using geometry::LabeledRing;

/// A ring through the vertices, every edge with the same label.
inline LabeledRing MakeRing(std::vector<Eigen::Vector2d> vertices,
                            EdgeLabel label = EdgeLabel::kSeen) {
    LabeledRing ring;
    ring.labels.assign(vertices.size(), label);
    ring.vertices = std::move(vertices);
    return ring;
}

/// An axis-aligned rectangle, counter-clockwise (outer) or clockwise (hole).
inline LabeledRing Rectangle(double x0, double y0, double x1, double y1, bool clockwise = false,
                             EdgeLabel label = EdgeLabel::kSeen) {
    std::vector<Eigen::Vector2d> v{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    if (clockwise) v = {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
    return MakeRing(std::move(v), label);
}

/// A 10 m x 10 m room whose top wall has one unseen edge from (x_right, 10) to (x_left, 10).
inline LabeledPolygon RoomWithUnseenGap(double x_left = 3.0, double x_right = 7.0) {
    LabeledPolygon room;
    room.outer.vertices = {{0, 0}, {10, 0}, {10, 10}, {x_right, 10}, {x_left, 10}, {0, 10}};
    room.outer.labels = {EdgeLabel::kSeen,   EdgeLabel::kSeen, EdgeLabel::kSeen,
                         EdgeLabel::kUnseen, EdgeLabel::kSeen, EdgeLabel::kSeen};
    return room;
}

/// An input with one slice at 0.5 m.
inline PlanningInput OneSlice(std::vector<LabeledPolygon> polygons, geometry::Pose2 robot,
                              std::vector<geometry::OrientedBox> boxes = {}) {
    PlanningInput input;
    input.slices.push_back({0.5, std::move(polygons)});
    input.boxes = std::move(boxes);
    input.T_map_robot = robot;
    return input;
}

/// An upright box standing on the floor.
inline geometry::OrientedBox Box(double cx, double cy, double sx, double sy, double yaw_rad = 0.0,
                                 double height_m = 0.8) {
    geometry::OrientedBox box;
    box.center_xy = {cx, cy};
    box.half_extent = {0.5 * sx, 0.5 * sy};
    box.yaw_rad = yaw_rad;
    box.z_min_m = 0.0;
    box.z_max_m = height_m;
    return box;
}

/// The rectangle swept by the robot's inflated footprint driving straight from a to b.
inline geometry::OrientedBox SweptFootprint(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                            double heading_rad, const RobotShapeConfig& robot) {
    geometry::OrientedBox swept;
    const Eigen::Vector2d forward(std::cos(heading_rad), std::sin(heading_rad));
    swept.center_xy = 0.5 * (a + b) + robot.center_offset_x_m * forward;
    swept.half_extent = {0.5 * (b - a).norm() + 0.5 * robot.length_m + robot.clearance_margin_m,
                         0.5 * robot.width_m + robot.clearance_margin_m};
    swept.yaw_rad = heading_rad;
    swept.z_max_m = robot.height_m;
    return swept;
}

/// A straight-segment check of our own, by brute force: turn on the spot, drive straight, turn
/// on the spot. Collision-free when neither the swept footprint nor the footprint at the goal
/// heading touches a map edge or a box overlapping the robot's height. Rotations at the start
/// are not checked (the robot may stand near a wall). Reports length and turn-drive-turn
/// rotation.
struct StraightSegmentCheck {
    std::vector<geometry::LabeledSegment> edges;
    std::vector<geometry::OrientedBox> boxes;
    RobotShapeConfig robot;
    int* calls = nullptr;  ///< counts calls when set
    /// When set, edges are looked up in this index instead of by brute force (benchmarks).
    std::shared_ptr<const EdgeGrid> grid;

    static StraightSegmentCheck For(const PlanningInput& input,
                                    const RobotShapeConfig& robot = {}) {
        StraightSegmentCheck check;
        for (const auto& polygon : input.slices.front().polygons) {
            const auto e = geometry::Edges(polygon);
            check.edges.insert(check.edges.end(), e.begin(), e.end());
        }
        check.boxes = ObstacleBoxes(input.boxes, robot.height_m);
        check.robot = robot;
        return check;
    }

    bool Collides(const geometry::OrientedBox& shape, std::string& what) const {
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            if (geometry::FootprintsOverlap(shape, boxes[i])) {
                what = "box " + std::to_string(i);
                return true;
            }
        }
        if (grid) {
            if (!grid->AnyEdgeIntersects(shape)) return false;
            what = "map edge";
            return true;
        }
        for (const auto& e : edges) {
            if (geometry::FootprintIntersectsSegment(shape, e.a, e.b)) {
                what = "map edge";
                return true;
            }
        }
        return false;
    }

    Reachability operator()(const geometry::Pose2& from, const geometry::Pose2& to) const {
        if (calls) ++*calls;
        Reachability r;
        const Eigen::Vector2d a = from.Translation(), b = to.Translation();
        const double length = (b - a).norm();
        const double heading =
            length > 1e-3 ? std::atan2(b.y() - a.y(), b.x() - a.x()) : to.yaw_rad;
        std::string what;
        if (length > 1e-3 && Collides(SweptFootprint(a, b, heading, robot), what)) {
            r.reason = "straight drive hits " + what;
            return r;
        }
        if (Collides(SweptFootprint(b, b, to.yaw_rad, robot), what)) {
            r.reason = "footprint at the goal hits " + what;
            return r;
        }
        r.collision_free = true;
        r.path_length_m = length;
        r.rotation_rad = std::abs(geometry::AngleDiff(heading, from.yaw_rad)) +
                         std::abs(geometry::AngleDiff(to.yaw_rad, heading));
        return r;
    }
};

}  // namespace ariadne::planning::test
