#include "ReferenceUnion.hpp"

#include <algorithm>
#include <cmath>
#include <polyclipping/clipper.hpp>

#include "mapping/EdgeIndex.hpp"
#include "mapping/UnionAssembler.hpp"

namespace ariadne::mapping::test {
namespace {

namespace cl = ClipperLib;
using geometry::LabeledRing;

cl::Path ToPath(const geometry::Ring2& ring, double scale) {
    cl::Path path;
    for (const Eigen::Vector2d& v : ring)
        path.emplace_back(std::llround(v.x() * scale), std::llround(v.y() * scale));
    return path;
}

LabeledRing Oriented(const LabeledRing& ring, bool ccw) {
    LabeledRing r = (geometry::SignedArea(ring.vertices) > 0.0) == ccw ? ring : Reversed(ring);
    r.labels.resize(r.vertices.size(), geometry::EdgeLabel::kSeen);
    return r;
}

bool RepeatsAVertex(const cl::PolyTree& tree) {
    cl::Path all;
    for (const cl::PolyNode* n = tree.GetFirst(); n != nullptr; n = n->GetNext())
        all.insert(all.end(), n->Contour.begin(), n->Contour.end());
    std::sort(all.begin(), all.end(), [](const cl::IntPoint& a, const cl::IntPoint& b) {
        return a.X != b.X ? a.X < b.X : a.Y < b.Y;
    });
    return std::adjacent_find(all.begin(), all.end()) != all.end();
}

void AppendEdges(const LabeledRing& r, std::vector<geometry::LabeledSegment>& edges) {
    for (std::size_t i = 0; i < r.vertices.size(); ++i)
        edges.push_back({r.vertices[i], r.vertices[(i + 1) % r.vertices.size()], r.labels[i]});
}

std::vector<geometry::LabeledSegment> InputEdges(
    const std::vector<geometry::LabeledPolygon>& inputs) {
    std::vector<geometry::LabeledSegment> edges;
    for (const auto& p : inputs) {
        if (p.outer.vertices.size() < 3) continue;
        AppendEdges(Oriented(p.outer, true), edges);
        for (const LabeledRing& hole : p.holes) {
            if (hole.vertices.size() >= 3) AppendEdges(Oriented(hole, false), edges);
        }
    }
    return edges;
}

}  // namespace

UnionResult ReferenceUnion(const std::vector<geometry::LabeledPolygon>& inputs,
                           const UnionConfig& config) {
    UnionResult result;
    const double s = config.scale_per_m;
    cl::Paths paths;
    for (const auto& p : inputs) {
        if (p.outer.vertices.size() < 3) continue;
        paths.push_back(ToPath(Oriented(p.outer, true).vertices, s));
        for (const LabeledRing& hole : p.holes) {
            if (hole.vertices.size() >= 3)
                paths.push_back(ToPath(Oriented(hole, false).vertices, s));
        }
    }
    if (paths.empty()) return result;
    // The same frame as LabeledUnion's sweep of the outer rings (config.sweep_along_longer_side):
    // turned by +90° when wider than tall, exactly on the grid, and back.
    cl::cInt x0 = paths[0][0].X, x1 = x0, y0 = paths[0][0].Y, y1 = y0;
    for (const cl::Path& path : paths) {
        for (const cl::IntPoint& p : path) {
            x0 = std::min(x0, p.X);
            x1 = std::max(x1, p.X);
            y0 = std::min(y0, p.Y);
            y1 = std::max(y1, p.Y);
        }
    }
    const bool turn = config.sweep_along_longer_side && x1 - x0 > y1 - y0;
    if (turn) {
        for (cl::Path& path : paths) {
            for (cl::IntPoint& p : path) p = cl::IntPoint(-p.Y, p.X);
        }
    }
    cl::PolyTree tree;
    for (const bool strict : {false, true}) {
        cl::Clipper clipper;
        clipper.StrictlySimple(strict);
        clipper.AddPaths(paths, cl::ptSubject, true);
        tree.Clear();
        clipper.Execute(cl::ctUnion, tree, cl::pftNonZero, cl::pftNonZero);
        result.strictly_simple_pass = strict;
        if (!RepeatsAVertex(tree)) break;
    }
    for (cl::PolyNode* n = tree.GetFirst(); n != nullptr; n = n->GetNext()) {
        if (turn) {
            for (cl::IntPoint& p : n->Contour) p = cl::IntPoint(p.Y, -p.X);
        }
        cl::CleanPolygon(n->Contour, config.clean_distance_m * s);
    }
    result.sweep_turned = turn;
    const EdgeIndex index(InputEdges(inputs), config.label_tolerance_m);
    UnionAssembler assembler(index, config, result);
    for (const cl::PolyNode* outer : tree.Childs) assembler.AddTree(*outer);
    for (const auto& p : result.polygons) {
        const LabelLengths lengths = MeasureLabels(p);
        result.area_m2 += geometry::Area(p);
        result.seen_length_m += lengths.seen_m;
        result.unseen_length_m += lengths.unseen_m;
    }
    return result;
}

double MislabelledLength(const UnionResult& result,
                         const std::vector<geometry::LabeledPolygon>& inputs,
                         const UnionConfig& config) {
    const EdgeIndex index(InputEdges(inputs), config.label_tolerance_m);
    const double max_sin = std::sin(config.label_max_angle_rad);
    std::vector<std::size_t> near;
    double wrong = 0.0;
    for (const auto& p : result.polygons) {
        for (const geometry::LabeledSegment& e : geometry::Edges(p)) {
            const Eigen::Vector2d mid = 0.5 * (e.a + e.b);
            const double length = (e.b - e.a).norm();
            const Eigen::Vector2d u = (e.b - e.a) / length;
            // Very short edges (rounding at crossings) have no direction and their label comes
            // from their neighbours' runs (LabelRecovery.hpp): not checked.
            if (length <= 4.0 * config.label_tolerance_m) continue;
            index.Near(mid, mid, near);
            bool seen = false;
            for (std::size_t k : near) {
                const geometry::LabeledSegment& in = index.edges()[k];
                if (in.label != geometry::EdgeLabel::kSeen) continue;
                const Eigen::Vector2d d = (in.b - in.a).normalized();
                const bool parallel = std::abs(u.x() * d.y() - u.y() * d.x()) <= max_sin;
                seen = seen || (parallel && geometry::DistanceToSegment(mid, in.a, in.b) <=
                                                config.label_tolerance_m);
            }
            if (seen != (e.label == geometry::EdgeLabel::kSeen)) wrong += length;
        }
    }
    return wrong;
}

}  // namespace ariadne::mapping::test
