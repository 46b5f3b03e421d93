#pragma once

// Maps built in code for the planning benchmarks (bench only).
//
// CastleHallLike(): a stand-in for castle_hall until the world and mapping modules exist: a
// 20 m x 30 m hall whose walls come as 1 m lines (as Hough lines of a few scans would), a 2 m
// door gap in the west wall, the far third (y > 20 m) not yet seen, 8 octagonal pillars (0.8 m)
// whose far sides are unseen, 4 tables and 2 cupboards (one a shelf above the robot). 164 edges,
// 72 of them unseen. Robot at (3, 3) facing north.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "planning/PlanningInput.hpp"

namespace ariadne::planning::bench {

using geometry::EdgeLabel;

inline geometry::OrientedBox MakeBox(double cx, double cy, double sx, double sy, double yaw_deg,
                                     double z_min, double z_max) {
    geometry::OrientedBox b;
    b.center_xy = {cx, cy};
    b.half_extent = {0.5 * sx, 0.5 * sy};
    b.yaw_rad = yaw_deg * std::numbers::pi / 180.0;
    b.z_min_m = z_min;
    b.z_max_m = z_max;
    return b;
}

// Walks the outer wall counter-clockwise in 1 m lines; `unseen(p, q)` labels each line.
template <typename Label>
geometry::LabeledRing WallRing(double w, double h, Label unseen) {
    std::vector<Eigen::Vector2d> corners{{0, 0}, {w, 0}, {w, h}, {0, h}};
    geometry::LabeledRing ring;
    for (int side = 0; side < 4; ++side) {
        const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
        const int pieces = static_cast<int>(std::lround((b - a).norm()));
        for (int k = 0; k < pieces; ++k) {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / pieces);
            const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k + 1) / pieces);
            ring.vertices.push_back(p);
            ring.labels.push_back(unseen(p, q) ? EdgeLabel::kUnseen : EdgeLabel::kSeen);
        }
    }
    return ring;
}

// An octagonal pillar (hole: clockwise); edges facing away from `viewer` are unseen when asked.
inline geometry::LabeledRing Pillar(const Eigen::Vector2d& c, double radius, bool far_side_unseen,
                                    const Eigen::Vector2d& viewer) {
    geometry::LabeledRing ring;
    for (int k = 0; k < 8; ++k) {
        const double a = -(k + 0.5) * std::numbers::pi / 4;  // clockwise
        ring.vertices.push_back(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector2d mid = 0.5 * (ring.vertices[k] + ring.vertices[(k + 1) % 8]);
        const bool faces_viewer = (mid - c).dot(viewer - c) > 0.0;
        ring.labels.push_back(far_side_unseen && !faces_viewer ? EdgeLabel::kUnseen
                                                               : EdgeLabel::kSeen);
    }
    return ring;
}

inline PlanningInput CastleHallLike() {
    const Eigen::Vector2d robot(3.0, 3.0);
    geometry::LabeledPolygon hall;
    hall.outer = WallRing(20.0, 30.0, [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
        const Eigen::Vector2d m = 0.5 * (p + q);
        const bool far = m.y() > 20.0;
        const bool door = m.x() < 1e-9 && m.y() > 10.0 && m.y() < 12.0;  // west wall 10..12 m
        const bool east = std::abs(m.x() - 20.0) < 1e-9;  // pillar shadows at 8..11 and 14..17 m
        const bool shadow =
            east && ((m.y() > 8.0 && m.y() < 11.0) || (m.y() > 14.0 && m.y() < 17.0));
        return far || door || shadow;
    });
    for (const double x : {6.5, 13.5}) {
        for (const double y : {6.0, 12.0, 18.0, 24.0}) {
            hall.holes.push_back(Pillar({x, y}, 0.43, y > 10.0, robot));
        }
    }
    PlanningInput input;
    input.slices.push_back({0.5, {hall}});
    input.T_map_robot = {robot.x(), robot.y(), std::numbers::pi / 2};
    input.boxes = {
        MakeBox(10.0, 4.0, 1.6, 0.8, 0, 0, 0.75),  MakeBox(10.0, 9.0, 1.6, 0.8, 90, 0, 0.75),
        MakeBox(3.5, 15.0, 1.6, 0.8, 20, 0, 0.75), MakeBox(16.5, 21.0, 1.6, 0.8, 0, 0, 0.75),
        MakeBox(19.6, 5.0, 0.6, 2.0, 0, 0, 1.8),   MakeBox(0.3, 20.0, 0.4, 2.5, 0, 1.2, 2.0)};
    return input;
}

/// Splits every edge of the ring into pieces_of(edge length) equal parts, keeping the labels.
template <typename Pieces>
void SplitEdges(geometry::LabeledRing& ring, Pieces pieces_of) {
    geometry::LabeledRing out;
    const std::size_t n = ring.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = ring.vertices[i], b = ring.vertices[(i + 1) % n];
        const int pieces = std::max(1, pieces_of((b - a).norm()));
        for (int k = 0; k < pieces; ++k) {
            out.vertices.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
            out.labels.push_back(ring.labels[i]);
        }
    }
    ring = std::move(out);
}

/// Every edge of every ring of the input's first slice split into `pieces` equal parts.
inline PlanningInput Subdivided(PlanningInput input, int pieces) {
    for (auto& polygon : input.slices.front().polygons) {
        SplitEdges(polygon.outer, [&](double) { return pieces; });
        for (auto& hole : polygon.holes) SplitEdges(hole, [&](double) { return pieces; });
    }
    return input;
}

/// A square hall of side 5 n m with n x n square pillars (0.8 m) every 5 m and walls in 5 m lines:
/// 4 n^2 + 4 n edges. The map grows in area with its edge count, as a big building would.
inline PlanningInput PillarForest(int n) {
    const double side = 5.0 * n;
    geometry::LabeledPolygon hall;
    const std::vector<Eigen::Vector2d> corners{{0, 0}, {side, 0}, {side, side}, {0, side}};
    for (int s = 0; s < 4; ++s) {
        for (int k = 0; k < n; ++k) {
            hall.outer.vertices.push_back(corners[s] + (corners[(s + 1) % 4] - corners[s]) *
                                                           (static_cast<double>(k) / n));
            hall.outer.labels.push_back((k + s) % 3 == 0 ? EdgeLabel::kUnseen : EdgeLabel::kSeen);
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const double x = 5.0 * i + 2.5, y = 5.0 * j + 2.5;
            geometry::LabeledRing p;
            p.vertices = {
                {x - 0.4, y - 0.4}, {x - 0.4, y + 0.4}, {x + 0.4, y + 0.4}, {x + 0.4, y - 0.4}};
            p.labels = {EdgeLabel::kSeen, (i + j) % 2 ? EdgeLabel::kUnseen : EdgeLabel::kSeen,
                        EdgeLabel::kSeen, EdgeLabel::kUnseen};
            hall.holes.push_back(p);
        }
    }
    PlanningInput input;
    input.slices.push_back({0.5, {hall}});
    input.T_map_robot = {5.0, 5.0 - 1.25, 0.0};
    return input;
}

/// Number of edges of the first slice.
inline std::size_t EdgeCount(const PlanningInput& input) {
    std::size_t n = 0;
    for (const auto& p : input.slices.front().polygons) n += geometry::Edges(p).size();
    return n;
}

}  // namespace ariadne::planning::bench
