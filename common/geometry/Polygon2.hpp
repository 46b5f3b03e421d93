#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ariadne::geometry {

/// A closed ring of vertices in the plane (the last vertex joins the first), metres.
using Ring2 = std::vector<Eigen::Vector2d>;

/// Label of a map edge (paper, section 2): seen = a detected line; unseen = a gap between lines,
/// behind which lies unexplored space.
enum class EdgeLabel : std::uint8_t { kSeen = 0, kUnseen = 1 };

/// A ring whose edge i runs from vertices[i] to vertices[(i + 1) % n] and carries labels[i].
struct LabeledRing {
    Ring2 vertices;
    std::vector<EdgeLabel> labels;  ///< one per edge, same size as vertices
};

/// A polygon with holes (pillars, objects), each boundary edge labelled.
/// Outer ring counter-clockwise, holes clockwise.
struct LabeledPolygon {
    LabeledRing outer;
    std::vector<LabeledRing> holes;
};

/// One labelled segment, e.g. an edge of the map, in the map frame.
struct LabeledSegment {
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    EdgeLabel label = EdgeLabel::kSeen;
};

/// Signed area (shoelace): positive for counter-clockwise rings, m^2.
double SignedArea(const Ring2& ring);

/// Area of the outer ring minus the holes, m^2.
double Area(const LabeledPolygon& polygon);

/// Point-in-ring test (even-odd rule); points on the boundary may go either way.
bool PointInRing(const Ring2& ring, const Eigen::Vector2d& p);

/// Inside the outer ring and outside every hole.
bool PointInPolygon(const LabeledPolygon& polygon, const Eigen::Vector2d& p);

/// True when the closed segments p0-p1 and q0-q1 share a point.
bool SegmentsIntersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                       const Eigen::Vector2d& q0, const Eigen::Vector2d& q1);

/// Distance from p to the segment a-b, m.
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b);

/// True when no two non-adjacent edges of the ring touch and no edge has zero length.
bool IsSimple(const Ring2& ring);

/// Every edge of the polygon (outer and holes) as labelled segments.
std::vector<LabeledSegment> Edges(const LabeledPolygon& polygon);

/// Total length of the polygon's edges with the given label, m.
double LabeledLength(const LabeledPolygon& polygon, EdgeLabel label);

}  // namespace ariadne::geometry
