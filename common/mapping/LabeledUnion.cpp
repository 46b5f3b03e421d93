#include "mapping/LabeledUnion.hpp"

#include <algorithm>
#include <cmath>

#include <polyclipping/clipper.hpp>

#include "mapping/EdgeIndex.hpp"
#include "mapping/LabelRecovery.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;
using geometry::LabeledPolygon;
using geometry::LabeledRing;

cl::Path ToPath(const geometry::Ring2& ring, double scale) {
    cl::Path path;
    path.reserve(ring.size());
    for (const Eigen::Vector2d& v : ring) {
        path.emplace_back(static_cast<cl::cInt>(std::llround(v.x() * scale)),
                          static_cast<cl::cInt>(std::llround(v.y() * scale)));
    }
    return path;
}

geometry::Ring2 FromPath(const cl::Path& path, double scale) {
    geometry::Ring2 ring;
    ring.reserve(path.size());
    for (const cl::IntPoint& p : path) {
        ring.emplace_back(static_cast<double>(p.X) / scale, static_cast<double>(p.Y) / scale);
    }
    return ring;
}

/// Rings with the orientation the fill rule needs: outers CCW, holes CW.
LabeledRing Oriented(const LabeledRing& ring, bool ccw) {
    return (geometry::SignedArea(ring.vertices) > 0.0) == ccw ? ring : Reversed(ring);
}

void AddRing(const LabeledRing& ring, bool ccw, double scale, cl::Paths& paths,
             std::vector<geometry::LabeledSegment>& edges) {
    if (ring.vertices.size() < 3) return;
    const LabeledRing r = Oriented(ring, ccw);
    paths.push_back(ToPath(r.vertices, scale));
    const std::size_t n = r.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const geometry::EdgeLabel label = i < r.labels.size() ? r.labels[i] : geometry::EdgeLabel::kSeen;
        edges.push_back({r.vertices[i], r.vertices[(i + 1) % n], label});
    }
}

/// Weakly simple output (a ring touching itself at a vertex) shows as a repeated vertex.
bool HasRepeatedVertex(cl::PolyTree& tree) {
    for (cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
        cl::Path sorted = node->Contour;
        std::sort(sorted.begin(), sorted.end(), [](const cl::IntPoint& a, const cl::IntPoint& b) {
            return a.X != b.X ? a.X < b.X : a.Y < b.Y;
        });
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return true;
    }
    return false;
}

void Union(const cl::Paths& paths, bool strictly_simple, cl::PolyTree& tree) {
    cl::Clipper clipper;
    clipper.StrictlySimple(strictly_simple);
    clipper.AddPaths(paths, cl::ptSubject, true);
    clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
}

double Perimeter(const cl::Path& path) {
    double sum = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const cl::IntPoint& a = path[i];
        const cl::IntPoint& b = path[(i + 1) % path.size()];
        sum += std::hypot(static_cast<double>(b.X - a.X), static_cast<double>(b.Y - a.Y));
    }
    return sum;
}

/// Sliver rule: fewer than three vertices, or a mean width 2A/P below the tolerance; islands
/// (outer rings) also go when smaller than min_island_area_m2.
bool IsSliver(const cl::Path& path, bool outer, const UnionConfig& c) {
    if (path.size() < 3) return true;
    const double s = c.scale_per_m;
    const double area = std::abs(cl::Area(path)) / (s * s);
    const double perimeter = Perimeter(path) / s;
    if (perimeter <= 0.0 || 2.0 * area / perimeter < c.sliver_width_m) return true;
    return outer && area < c.min_island_area_m2;
}

/// Converts the outer `node` (with its holes, and the islands inside those holes) to polygons.
void Collect(const cl::PolyNode& node, const EdgeIndex& index, const UnionConfig& c,
             UnionResult& result) {
    if (IsSliver(node.Contour, true, c)) {
        ++result.slivers_removed;  // descendants lie inside it and are smaller still
        return;
    }
    const auto relabel = [&](const cl::Path& path, bool ccw) {
        geometry::Ring2 ring = FromPath(path, c.scale_per_m);
        if ((geometry::SignedArea(ring) > 0.0) != ccw) std::reverse(ring.begin(), ring.end());
        RelabeledRing r = RelabelRing(ring, index, c);
        result.seen_length_m += r.stats.seen_m;
        result.unseen_length_m += r.stats.unseen_m;
        result.uncovered_length_m += r.stats.uncovered_m;
        return std::move(r.ring);
    };
    LabeledPolygon polygon;
    polygon.outer = relabel(node.Contour, true);
    for (const cl::PolyNode* hole : node.Childs) {
        if (IsSliver(hole->Contour, false, c)) {
            ++result.slivers_removed;  // filled: islands inside it are now covered
            result.slivers_removed += static_cast<std::size_t>(hole->ChildCount());
            continue;
        }
        polygon.holes.push_back(relabel(hole->Contour, false));
        for (const cl::PolyNode* island : hole->Childs) Collect(*island, index, c, result);
    }
    result.area_m2 += geometry::Area(polygon);
    result.polygons.push_back(std::move(polygon));
}

}  // namespace

LabeledRing Reversed(const LabeledRing& ring) {
    // Edge j of the reversed ring runs v[n-1-j] -> v[n-2-j], the old edge n-2-j (mod n).
    LabeledRing out;
    const std::size_t n = ring.vertices.size();
    out.vertices.assign(ring.vertices.rbegin(), ring.vertices.rend());
    out.labels.resize(n, geometry::EdgeLabel::kSeen);
    for (std::size_t j = 0; j < n && !ring.labels.empty(); ++j) {
        out.labels[j] = ring.labels[(2 * n - 2 - j) % n];
    }
    return out;
}

UnionResult LabeledUnion(const std::vector<LabeledPolygon>& inputs, const UnionConfig& config) {
    UnionResult result;
    cl::Paths paths;
    std::vector<geometry::LabeledSegment> edges;
    for (const LabeledPolygon& polygon : inputs) {
        AddRing(polygon.outer, true, config.scale_per_m, paths, edges);
        for (const LabeledRing& hole : polygon.holes) {
            AddRing(hole, false, config.scale_per_m, paths, edges);
        }
    }
    if (paths.empty()) return result;

    cl::PolyTree tree;
    Union(paths, false, tree);
    if (HasRepeatedVertex(tree)) {
        result.strictly_simple_pass = true;
        tree.Clear();
        Union(paths, true, tree);
    }
    const double clean = config.clean_distance_m * config.scale_per_m;
    if (clean > 0.0) {
        for (cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
            cl::CleanPolygon(node->Contour, clean);
        }
    }
    const EdgeIndex index(std::move(edges), config.label_tolerance_m);
    for (const cl::PolyNode* outer : tree.Childs) Collect(*outer, index, config, result);
    return result;
}

}  // namespace ariadne::mapping
