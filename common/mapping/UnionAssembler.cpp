#include "mapping/UnionAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "mapping/LabelRecovery.hpp"
#include "mapping/PolygonCleaning.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;

void FromPath(const cl::Path& path, double scale, geometry::Ring2& ring) {
    ring.clear();
    for (const cl::IntPoint& p : path) {
        ring.emplace_back(static_cast<double>(p.X) / scale, static_cast<double>(p.Y) / scale);
    }
}

double Perimeter(const cl::Path& path) {
    double sum = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const cl::IntPoint& a = path[i];
        const cl::IntPoint& b = path[i + 1 == path.size() ? 0 : i + 1];
        const auto dx = static_cast<double>(b.X - a.X), dy = static_cast<double>(b.Y - a.Y);
        sum += std::sqrt(dx * dx + dy * dy);  // a double holds the squares of any cInt
    }
    return sum;
}

/// Sliver rule: fewer than three vertices, or a mean width 2A/P below the tolerance; islands
/// (outer rings) also go when smaller than min_island_area_m2. Returns the ring's signed area
/// (integer units squared, > 0 counter-clockwise) when it stays, nullopt for a sliver.
std::optional<double> AreaUnlessSliver(const cl::Path& path, bool outer, const UnionConfig& c) {
    if (path.size() < 3) return std::nullopt;
    const double s = c.scale_per_m;
    const double signed_area = cl::Area(path);
    const double area = std::abs(signed_area) / (s * s);
    const double perimeter = Perimeter(path) / s;
    if (perimeter <= 0.0 || 2.0 * area / perimeter < c.sliver_width_m) return std::nullopt;
    if (outer && area < c.min_island_area_m2) return std::nullopt;
    return signed_area;
}

}  // namespace

void UnionAssembler::AddTree(const cl::PolyNode& node) {
    const std::optional<double> area = AreaUnlessSliver(node.Contour, true, c_);
    if (!area) {
        ++result_.slivers_removed;  // its holes and islands lie inside it, smaller still
        return;
    }
    geometry::LabeledPolygon polygon;
    polygon.outer = Relabel(node.Contour, *area, true);
    for (const cl::PolyNode* hole : node.Childs) {
        const std::optional<double> hole_area = AreaUnlessSliver(hole->Contour, false, c_);
        if (!hole_area) {
            result_.slivers_removed += 1 + static_cast<std::size_t>(hole->ChildCount());
            continue;  // filled: islands inside it are now covered
        }
        polygon.holes.push_back(Relabel(hole->Contour, *hole_area, false));
        for (const cl::PolyNode* island : hole->Childs) AddTree(*island);
    }
    result_.polygons.push_back(std::move(polygon));
}

void UnionAssembler::AddHole(cl::Path path, const geometry::LabeledRing* unchanged) {
    if (c_.clean_distance_m > 0.0 && !unchanged)
        CleanPolygonWhereNeeded(path, c_.clean_distance_m * c_.scale_per_m);
    const std::optional<double> area = AreaUnlessSliver(path, false, c_);
    if (!area) {
        ++result_.slivers_removed;
        return;
    }
    holes_.push_back(unchanged ? *unchanged : Relabel(path, *area, false));
}

void UnionAssembler::AddPiece(const cl::PolyTree& piece) {
    for (const cl::PolyNode* node : piece.Childs) {
        const std::optional<double> area = AreaUnlessSliver(node->Contour, false, c_);
        if (!area) {
            result_.slivers_removed += 1 + static_cast<std::size_t>(node->ChildCount());
            continue;  // filled: islands inside it are now covered
        }
        holes_.push_back(Relabel(node->Contour, *area, false));
        for (const cl::PolyNode* island : node->Childs) AddTree(*island);
    }
}

void UnionAssembler::PlaceHoles() {
    if (holes_.empty()) return;
    std::vector<double> area(result_.polygons.size());
    std::vector<geometry::LabeledSegment> edges;
    std::vector<std::size_t> owner;
    for (std::size_t p = 0; p < result_.polygons.size(); ++p) {
        const auto& ring = result_.polygons[p].outer.vertices;
        area[p] = geometry::SignedArea(ring);
        for (std::size_t i = 0; i < ring.size(); ++i) {
            edges.push_back(
                {ring[i], ring[i + 1 == ring.size() ? 0 : i + 1], geometry::EdgeLabel::kSeen});
            owner.push_back(p);
        }
    }
    const EdgeIndex outers(std::move(edges), 0.0);
    std::vector<std::size_t> crossings;
    std::vector<std::uint8_t> inside(result_.polygons.size());
    for (geometry::LabeledRing& hole : holes_) {
        outers.RayCrossings(hole.vertices.front(), crossings);
        std::fill(inside.begin(), inside.end(), 0);
        for (std::size_t e : crossings) inside[owner[e]] ^= 1;
        std::optional<std::size_t> best;
        for (std::size_t p = 0; p < result_.polygons.size(); ++p) {
            if (inside[p] && (!best || area[p] < area[*best])) best = p;
        }
        if (best) {
            result_.polygons[*best].holes.push_back(std::move(hole));
        } else {
            ++result_.holes_unplaced;
        }
    }
}

geometry::LabeledRing UnionAssembler::Relabel(const cl::Path& path, double signed_area, bool ccw) {
    thread_local geometry::Ring2 ring;  // kept from call to call
    FromPath(path, c_.scale_per_m, ring);
    if ((signed_area > 0.0) != ccw) std::reverse(ring.begin(), ring.end());
    RelabeledRing r = RelabelRing(ring, index_, c_);
    result_.uncovered_length_m += r.stats.uncovered_m;
    return std::move(r.ring);
}

}  // namespace ariadne::mapping
