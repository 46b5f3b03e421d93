#include "mapping/LabeledUnion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <polyclipping/clipper.hpp>

#include "mapping/BoxClip.hpp"
#include "mapping/EdgeIndex.hpp"
#include "mapping/GridRound.hpp"
#include "mapping/HolePieces.hpp"
#include "mapping/PolygonCleaning.hpp"
#include "mapping/RingIntersection.hpp"
#include "mapping/UnionAssembler.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;
using geometry::LabeledPolygon;
using geometry::LabeledRing;

cl::Path ToPath(const geometry::Ring2& ring, double scale) {
    cl::Path path;
    path.reserve(ring.size());
    for (const Eigen::Vector2d& v : ring) {
        path.emplace_back(RoundHalfAway(v.x() * scale), RoundHalfAway(v.y() * scale));
    }
    return path;
}

/// The polygon with the orientation the non-zero fill rule needs: outer CCW, holes CW.
LabeledPolygon Normalized(const LabeledPolygon& polygon) {
    const auto oriented = [](const LabeledRing& ring, bool ccw) {
        LabeledRing r = (geometry::SignedArea(ring.vertices) > 0.0) == ccw ? ring : Reversed(ring);
        r.labels.resize(r.vertices.size(), geometry::EdgeLabel::kSeen);
        return r;
    };
    LabeledPolygon out;
    out.outer = oriented(polygon.outer, true);
    for (const auto& hole : polygon.holes) {
        if (hole.vertices.size() >= 3) out.holes.push_back(oriented(hole, false));
    }
    return out;
}

/// True when Normalized(polygon) would be the polygon itself: at least three vertices in every
/// ring, a label for every edge, outer CCW, holes CW (a map's polygons usually are).
bool IsNormalized(const LabeledPolygon& polygon) {
    const auto ok = [](const LabeledRing& ring, bool ccw) {
        return ring.vertices.size() >= 3 && ring.labels.size() == ring.vertices.size() &&
               (geometry::SignedArea(ring.vertices) > 0.0) == ccw;
    };
    return ok(polygon.outer, true) &&
           std::all_of(polygon.holes.begin(), polygon.holes.end(),
                       [&](const LabeledRing& hole) { return ok(hole, false); });
}

void AppendEdges(const LabeledRing& ring, std::vector<geometry::LabeledSegment>& edges) {
    const std::size_t n = ring.vertices.size();
    for (std::size_t i = 0; i < n; ++i)
        edges.push_back({ring.vertices[i], ring.vertices[i + 1 == n ? 0 : i + 1], ring.labels[i]});
}

/// Weakly simple output (a ring touching itself or another at a vertex) shows as a repeated vertex.
/// True when some vertex occurs twice among `all` (reordered).
bool HasRepeated(cl::Path& all) {
    std::sort(all.begin(), all.end(), [](const cl::IntPoint& a, const cl::IntPoint& b) {
        return a.X != b.X ? a.X < b.X : a.Y < b.Y;
    });
    return std::adjacent_find(all.begin(), all.end()) != all.end();
}

bool HasRepeatedVertex(const cl::PolyTree& tree) {
    cl::Path all;
    for (const cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext())
        all.insert(all.end(), node->Contour.begin(), node->Contour.end());
    return HasRepeated(all);
}

/// Runs a Clipper operation into a tree; reruns StrictlySimple when the output touches itself.
bool Execute(cl::ClipType op, const cl::Paths& subject, const cl::Paths& clip, cl::PolyTree& tree) {
    for (const bool strict : {false, true}) {
        cl::Clipper clipper;
        clipper.StrictlySimple(strict);
        clipper.AddPaths(subject, cl::ptSubject, true);
        if (!clip.empty()) clipper.AddPaths(clip, cl::ptClip, true);
        tree.Clear();
        clipper.Execute(op, tree, cl::pftNonZero, cl::pftNonZero);
        if (strict || !HasRepeatedVertex(tree)) return strict;
    }
    return true;
}

/// True when the paths' bounding box is wider (x) than tall (y).
bool WiderThanTall(const cl::Paths& paths) {
    cl::cInt x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    bool first = true;
    for (const cl::Path& path : paths) {
        for (const cl::IntPoint& p : path) {
            if (first) {
                x0 = x1 = p.X;
                y0 = y1 = p.Y;
                first = false;
            }
            x0 = std::min(x0, p.X);
            x1 = std::max(x1, p.X);
            y0 = std::min(y0, p.Y);
            y1 = std::max(y1, p.Y);
        }
    }
    return x1 - x0 > y1 - y0;
}

/// Turns the paths by +90° about the origin, (x, y) -> (-y, x): exact on the grid, orientation
/// kept.
void TurnLeft(cl::Paths& paths) {
    for (cl::Path& path : paths) {
        for (cl::IntPoint& p : path) p = cl::IntPoint(-p.Y, p.X);
    }
}

/// Turns every contour of the tree back by -90°, (x, y) -> (y, -x).
void TurnRight(cl::PolyTree& tree) {
    for (cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
        for (cl::IntPoint& p : node->Contour) p = cl::IntPoint(p.Y, -p.X);
    }
}

/// The union of the outer rings. Vatti's sweep costs scanbeams x active edges; a sweep line along
/// the shorter side of the rings' box meets fewer edges, so wide inputs are turned by 90° and back.
void GlobalUnion(cl::Paths& paths, bool turn_wide, cl::PolyTree& tree, UnionResult& result) {
    result.sweep_turned = turn_wide && WiderThanTall(paths);
    if (result.sweep_turned) TurnLeft(paths);
    result.strictly_simple_pass |= Execute(cl::ctUnion, paths, {}, tree);
    if (result.sweep_turned) TurnRight(tree);
}

void CleanTree(cl::PolyTree& tree, const UnionConfig& config) {
    if (config.clean_distance_m <= 0.0) return;
    for (cl::PolyNode* node = tree.GetFirst(); node != nullptr; node = node->GetNext()) {
        CleanPolygonWhereNeeded(node->Contour, config.clean_distance_m * config.scale_per_m);
    }
}

/// The box (map frame, m) on the grid, rounded outwards.
GridBox ToGridBox(const Eigen::AlignedBox2d& box, double scale) {
    const auto lo = [scale](double v) { return static_cast<cl::cInt>(std::floor(v * scale)); };
    const auto hi = [scale](double v) { return static_cast<cl::cInt>(std::ceil(v * scale)); };
    return {lo(box.min().x()), lo(box.min().y()), hi(box.max().x()), hi(box.max().y())};
}

/// The box as a CCW path.
cl::Path BoxPath(const GridBox& b) {
    return {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
}

/// The input rings on the grid, prepared for clipping to boxes; holes are converted on first use.
class GridRings {
  public:
    GridRings(const std::vector<LabeledPolygon>& polygons, double scale)
        : polygons_(polygons), scale_(scale), first_hole_{0} {
        for (const LabeledPolygon& p : polygons) {
            outers_.emplace_back(ToPath(p.outer.vertices, scale));
            first_hole_.push_back(first_hole_.back() + p.holes.size());
        }
        holes_.resize(first_hole_.back());
        direct_.resize(first_hole_.back());
        complements_.resize(polygons.size());
    }

    const BoxClipPath& Outer(std::size_t p) const { return outers_[p]; }

    const BoxClipPath& Hole(const HoleRef& r) {
        std::optional<BoxClipPath>& c = holes_[first_hole_[r.polygon] + r.hole];
        if (!c) c.emplace(ToPath(polygons_[r.polygon].holes[r.hole].vertices, scale_));
        return *c;
    }

    /// The hole prepared for direct intersections.
    const IntersectionRing& Direct(const HoleRef& r) {
        std::optional<IntersectionRing>& c = direct_[first_hole_[r.polygon] + r.hole];
        if (!c) c.emplace(ToPath(polygons_[r.polygon].holes[r.hole].vertices, scale_));
        return *c;
    }

    /// Everything outside the outer ring of polygon p, prepared for direct differences.
    const IntersectionRing& OuterComplement(std::size_t p) {
        std::optional<IntersectionRing>& c = complements_[p];
        if (!c) c.emplace(outers_[p].path(), IntersectionRing::Region::kComplement);
        return *c;
    }

  private:
    const std::vector<LabeledPolygon>& polygons_;
    double scale_;
    std::vector<std::size_t> first_hole_;  ///< flat index of each polygon's first hole
    std::vector<BoxClipPath> outers_;
    std::vector<std::optional<BoxClipPath>> holes_;
    std::vector<std::optional<IntersectionRing>> direct_;
    std::vector<std::optional<IntersectionRing>> complements_;
};

/// One clipped piece: the hole minus its clip rings, or its overlap with the holes of the one later
/// polygon in play; every ring cut to the piece's box. Returns true when Clipper had to run
/// StrictlySimple.
bool ClipPiece(const HolePiece& piece, GridRings& rings, double scale, cl::PolyTree& tree) {
    const GridBox box = ToGridBox(piece.box, scale);
    cl::Paths clip;
    const auto add = [&clip](cl::Path part) {
        if (part.size() >= 3) clip.push_back(std::move(part));
    };
    for (std::size_t m : piece.outers) add(rings.Outer(m).Clip(box));
    for (const HoleRef& r : piece.holes) add(rings.Hole(r).Clip(box));
    // One later outer ring holds the box and none reaches it: the piece is the hole's overlap
    // with that polygon's holes (the box minus them is its free space here).
    const cl::Path& own = rings.Hole(piece.hole).path();
    if (piece.outers.empty() && piece.box_stand_ins == 1)
        return Execute(cl::ctIntersection, {own}, clip, tree);
    for (std::size_t i = 0; i < piece.box_stand_ins; ++i) clip.push_back(BoxPath(box));
    return Execute(cl::ctDifference, {own}, clip, tree);
}

/// Repeated vertices across the rings: pieces that touch, which the direct way leaves to Clipper.
bool HasRepeatedVertex(const cl::Paths& paths) {
    cl::Path all;
    for (const cl::Path& path : paths) all.insert(all.end(), path.begin(), path.end());
    return HasRepeated(all);
}

/// The overlap of the hole with one hole of a later polygon by Clipper, both cut to the piece's
/// box: the fallback for a pair the direct way refuses. nullopt when the overlap has a hole,
/// which two simple rings cannot give. `strict` records a StrictlySimple rerun.
std::optional<cl::Paths> ClipperOverlap(const HolePiece& piece, const HoleRef& with,
                                        GridRings& rings, double scale, bool& strict) {
    const GridBox box = ToGridBox(piece.box, scale);
    cl::Path clip = rings.Hole(with).Clip(box);
    if (clip.size() < 3) return cl::Paths{};
    cl::PolyTree tree;
    strict |= Execute(cl::ctIntersection, {rings.Hole(piece.hole).path()}, {std::move(clip)}, tree);
    cl::Paths out;
    for (const cl::PolyNode* node : tree.Childs) {
        if (node->ChildCount() > 0) return std::nullopt;
        out.push_back(node->Contour);
    }
    return out;
}

/// A piece computed apart from Clipper's piece call, where it is one of two kinds (docs/
/// algorithms.md, "Direct pieces"): the hole's overlap with the holes of the one later polygon
/// whose outer ring holds its box, or the hole minus the outer region of the one polygon whose
/// outer ring reaches the box, given back its overlap with that polygon's holes there (when it is
/// a later one). The parts are disjoint. Each part is a direct intersection; an overlap the direct
/// way refuses is Clipper's overlap of the two rings alone (counted in `clipper_parts`). nullopt
/// for other kinds, when the difference is refused, or when parts touch.
std::optional<cl::Paths> DirectPiece(const HolePiece& piece, GridRings& rings, double scale,
                                     bool& strict, std::size_t& clipper_parts) {
    const IntersectionRing& own = rings.Direct(piece.hole);
    cl::Paths out;
    const auto add = [&out](std::optional<cl::Paths> part) {
        if (!part) return false;
        for (cl::Path& ring : *part) out.push_back(std::move(ring));
        return true;
    };
    if (piece.outers.size() == 1 && piece.box_stand_ins == 0) {
        const std::size_t m = piece.outers.front();
        for (const HoleRef& r : piece.holes) {
            if (r.polygon != m) return std::nullopt;
        }
        if (!add(IntersectRings(own, rings.OuterComplement(m)))) return std::nullopt;
    } else if (!piece.outers.empty() || piece.box_stand_ins != 1) {
        return std::nullopt;
    }
    for (const HoleRef& r : piece.holes) {
        std::optional<cl::Paths> part = IntersectRings(own, rings.Direct(r));
        if (!part) {
            part = ClipperOverlap(piece, r, rings, scale, strict);
            ++clipper_parts;
        }
        if (!add(std::move(part))) return std::nullopt;
    }
    if (out.size() > 1 && HasRepeatedVertex(out)) return std::nullopt;
    return out;
}

/// The union by hole pieces (docs/algorithms.md, "Hole pieces"): Clipper unites the outer rings
/// alone, and every input hole adds its own piece of the union's non-free space.
void UnionByPieces(const std::vector<LabeledPolygon>& polygons, double margin,
                   const UnionConfig& config, UnionResult& result) {
    const double s = config.scale_per_m;
    const HolePiecePlan plan = PlanHolePieces(polygons, margin);
    const auto hole = [&](const HoleRef& r) -> const LabeledRing& {
        return polygons[r.polygon].holes[r.hole];
    };
    cl::Paths outers;
    std::vector<geometry::LabeledSegment> edges;
    std::size_t edge_count = 0;
    for (const LabeledPolygon& p : polygons) edge_count += p.outer.vertices.size();
    for (std::size_t h = 0; h < plan.pieces.size(); ++h) {
        if (plan.indexed[h]) edge_count += hole(plan.pieces[h].hole).vertices.size();
    }
    edges.reserve(edge_count);
    for (const LabeledPolygon& p : polygons) {
        outers.push_back(ToPath(p.outer.vertices, s));
        AppendEdges(p.outer, edges);
    }
    for (std::size_t h = 0; h < plan.pieces.size(); ++h) {
        if (plan.indexed[h]) AppendEdges(hole(plan.pieces[h].hole), edges);
    }
    GridRings rings(polygons, s);
    cl::PolyTree tree;
    GlobalUnion(outers, config.sweep_along_longer_side, tree, result);
    CleanTree(tree, config);
    const EdgeIndex index(std::move(edges), config.label_tolerance_m);
    UnionAssembler assembler(index, config, result);
    for (const cl::PolyNode* outer : tree.Childs) assembler.AddTree(*outer);
    for (const HolePiece& piece : plan.pieces) {
        const LabeledRing& own = hole(piece.hole);
        if (piece.fate == PieceFate::kWhole) assembler.AddHole(ToPath(own.vertices, s), &own);
        if (piece.fate != PieceFate::kClipped) continue;
        ++result.pieces_clipped;
        if (config.direct_pieces) {
            if (std::optional<cl::Paths> direct = DirectPiece(
                    piece, rings, s, result.strictly_simple_pass, result.direct_parts_by_clipper)) {
                for (cl::Path& ring : *direct) assembler.AddHole(std::move(ring), nullptr);
                ++result.pieces_direct;
                continue;
            }
        }
        cl::PolyTree piece_tree;
        result.strictly_simple_pass |= ClipPiece(piece, rings, s, piece_tree);
        CleanTree(piece_tree, config);
        assembler.AddPiece(piece_tree);
    }
    assembler.PlaceHoles();
}

}  // namespace

LabelLengths MeasureLabels(const LabeledPolygon& polygon) {
    LabelLengths out;
    const auto ring = [&](const LabeledRing& r) {
        const std::size_t n = r.vertices.size();
        for (std::size_t i = 0; i < n; ++i) {
            const double length = (r.vertices[i + 1 == n ? 0 : i + 1] - r.vertices[i]).norm();
            const bool seen = i >= r.labels.size() || r.labels[i] == geometry::EdgeLabel::kSeen;
            (seen ? out.seen_m : out.unseen_m) += length;
        }
    };
    ring(polygon.outer);
    for (const LabeledRing& hole : polygon.holes) ring(hole);
    return out;
}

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
    std::vector<LabeledPolygon> normalized;
    if (!std::all_of(inputs.begin(), inputs.end(), IsNormalized)) {
        for (const LabeledPolygon& input : inputs) {
            if (input.outer.vertices.size() >= 3) normalized.push_back(Normalized(input));
        }
    }
    const std::vector<LabeledPolygon>& polygons = normalized.empty() ? inputs : normalized;
    if (polygons.empty()) return result;
    const double s = config.scale_per_m;
    // A ring within this of a hole's box takes part in its piece (and in its labels).
    const double margin =
        2.0 * std::max({config.sliver_width_m, config.label_tolerance_m, config.clean_distance_m}) +
        2.0 / s;
    UnionByPieces(polygons, margin, config, result);
    for (const LabeledPolygon& p : result.polygons) {
        const LabelLengths lengths = MeasureLabels(p);
        result.area_m2 += geometry::Area(p);
        result.seen_length_m += lengths.seen_m;
        result.unseen_length_m += lengths.unseen_m;
    }
    return result;
}

}  // namespace ariadne::mapping
