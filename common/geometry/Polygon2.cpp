#include "geometry/Polygon2.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::geometry {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool OnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return std::min(p.x(), r.x()) <= q.x() && q.x() <= std::max(p.x(), r.x()) &&
           std::min(p.y(), r.y()) <= q.y() && q.y() <= std::max(p.y(), r.y());
}

int Sign(double v) { return (v > 0.0) - (v < 0.0); }

void AppendRingEdges(const LabeledRing& ring, std::vector<LabeledSegment>& out) {
    const std::size_t n = ring.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const EdgeLabel label = i < ring.labels.size() ? ring.labels[i] : EdgeLabel::kSeen;
        out.push_back({ring.vertices[i], ring.vertices[(i + 1) % n], label});
    }
}

}  // namespace

double SignedArea(const Ring2& ring) {
    double twice_area = 0.0;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = ring[i];
        const Eigen::Vector2d& b = ring[(i + 1) % n];
        twice_area += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * twice_area;
}

double Area(const LabeledPolygon& polygon) {
    double area = std::abs(SignedArea(polygon.outer.vertices));
    for (const auto& hole : polygon.holes) area -= std::abs(SignedArea(hole.vertices));
    return area;
}

bool PointInRing(const Ring2& ring, const Eigen::Vector2d& p) {
    bool inside = false;
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Eigen::Vector2d& a = ring[i];
        const Eigen::Vector2d& b = ring[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
            inside = !inside;
        }
    }
    return inside;
}

bool PointInPolygon(const LabeledPolygon& polygon, const Eigen::Vector2d& p) {
    if (!PointInRing(polygon.outer.vertices, p)) return false;
    return std::none_of(polygon.holes.begin(), polygon.holes.end(),
                        [&](const LabeledRing& hole) { return PointInRing(hole.vertices, p); });
}

bool SegmentsIntersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                       const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
    const int d1 = Sign(Cross(q0, q1, p0));
    const int d2 = Sign(Cross(q0, q1, p1));
    const int d3 = Sign(Cross(p0, p1, q0));
    const int d4 = Sign(Cross(p0, p1, q1));
    if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    return (d1 == 0 && OnSegment(q0, p0, q1)) || (d2 == 0 && OnSegment(q0, p1, q1)) ||
           (d3 == 0 && OnSegment(p0, q0, p1)) || (d4 == 0 && OnSegment(p0, q1, p1));
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double length_sq = ab.squaredNorm();
    if (length_sq == 0.0) return (p - a).norm();
    const double t = std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

bool IsSimple(const Ring2& ring) {
    const std::size_t n = ring.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
        if ((ring[i] - ring[(i + 1) % n]).squaredNorm() == 0.0) return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) continue;
            if (SegmentsIntersect(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) {
                return false;
            }
        }
    }
    return true;
}

std::vector<LabeledSegment> Edges(const LabeledPolygon& polygon) {
    std::vector<LabeledSegment> edges;
    AppendRingEdges(polygon.outer, edges);
    for (const auto& hole : polygon.holes) AppendRingEdges(hole, edges);
    return edges;
}

double LabeledLength(const LabeledPolygon& polygon, EdgeLabel label) {
    double length = 0.0;
    for (const auto& e : Edges(polygon)) {
        if (e.label == label) length += (e.b - e.a).norm();
    }
    return length;
}

}  // namespace ariadne::geometry
