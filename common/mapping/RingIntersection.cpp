#include "mapping/RingIntersection.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "mapping/GridRound.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;
using Int = cl::cInt;
__extension__ using Wide = __int128;  // a difference times a cross product, or a sum of those

constexpr Int kMinSpacingSquared = 4;            // crossings and vertices stay 2 units apart
constexpr std::size_t kMaxEdgePairs = 1u << 14;  // bounds the pair tests; more go to Clipper

using Box = IntersectionRing::Box;
using Ring = IntersectionRing;

/// Without short-circuits: one branch for the caller instead of four hard-to-predict ones.
bool Meet(const Box& a, const Box& b) {
    return (a.x0 <= b.x1) & (b.x0 <= a.x1) & (a.y0 <= b.y1) & (b.y0 <= a.y1);
}

Box EdgeBox(const cl::IntPoint& a, const cl::IntPoint& b) {
    return {std::min(a.X, b.X), std::min(a.Y, b.Y), std::max(a.X, b.X), std::max(a.Y, b.Y)};
}

Box Joined(const Box& a, const Box& b) {
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

/// Twice the signed area of the triangle o, a, b: > 0 when b lies left of o -> a.
Int Cross(const cl::IntPoint& o, const cl::IntPoint& a, const cl::IntPoint& b) {
    return (a.X - o.X) * (b.Y - o.Y) - (a.Y - o.Y) * (b.X - o.X);
}

int Sign(Int v) { return (v > 0) - (v < 0); }

Int DistanceSquared(const cl::IntPoint& a, const cl::IntPoint& b) {
    return (a.X - b.X) * (a.X - b.X) + (a.Y - b.Y) * (a.Y - b.Y);
}

/// num / den rounded half away from zero, as Clipper rounds its crossings.
Int RoundDiv(Wide num, Wide den) {
    if (den < 0) {
        num = -num;
        den = -den;
    }
    Wide q = num / den;
    const Wide r = num % den;
    if (2 * r >= den) ++q;
    if (2 * r <= -den) --q;
    return static_cast<Int>(q);
}

bool OnSegment(const cl::IntPoint& p, const cl::IntPoint& q, const cl::IntPoint& r) {
    return std::min(p.X, q.X) <= r.X && r.X <= std::max(p.X, q.X) && std::min(p.Y, q.Y) <= r.Y &&
           r.Y <= std::max(p.Y, q.Y);
}

/// Whether the closed segments a-b and c-d share a point.
bool SegmentsMeet(const cl::IntPoint& a, const cl::IntPoint& b, const cl::IntPoint& c,
                  const cl::IntPoint& d) {
    const int sa = Sign(Cross(c, d, a)), sb = Sign(Cross(c, d, b));
    const int sc = Sign(Cross(a, b, c)), sd = Sign(Cross(a, b, d));
    if (sa * sb < 0 && sc * sd < 0) return true;
    return (sa == 0 && OnSegment(c, d, a)) || (sb == 0 && OnSegment(c, d, b)) ||
           (sc == 0 && OnSegment(a, b, c)) || (sd == 0 && OnSegment(a, b, d));
}

/// The box of the listed edges (an empty box for none).
Box BoxOfEdges(const Ring& ring, const std::vector<std::size_t>& edges) {
    if (edges.empty()) return {1, 1, 0, 0};
    Box box = ring.edge_box(edges.front());
    for (std::size_t i : edges) box = Joined(box, ring.edge_box(i));
    return box;
}

/// Writes to the front of `out` (grown when needed, never shrunk) those of the listed edges from
/// position `from` on whose boxes meet `box`, and returns how many. Branch-free: whether a box
/// meets goes either way at random.
std::size_t Meeting(const Ring& ring, const std::vector<std::size_t>& edges, std::size_t from,
                    const Box& box, std::vector<std::size_t>& out) {
    if (out.size() < edges.size()) out.resize(2 * edges.size());
    std::size_t kept = 0;
    for (std::size_t y = from; y < edges.size(); ++y) {
        out[kept] = edges[y];
        kept += Meet(box, ring.edge_box(edges[y])) ? 1 : 0;
    }
    return kept;
}

/// Keeps the listed edges whose boxes meet `box`, in order (Meeting in place: each edge is
/// written no later than it is read).
void KeepMeeting(const Ring& ring, const Box& box, std::vector<std::size_t>& edges) {
    edges.resize(Meeting(ring, edges, 0, box, edges));
}

/// True when two listed edges of the ring that are not neighbours meet (a ring touching or
/// crossing itself there); neighbours share their vertex, and rings with spikes are not usable.
/// `meeting` is scratch.
bool TouchesItself(const Ring& ring, const std::vector<std::size_t>& edges,
                   std::vector<std::size_t>& meeting) {
    const std::size_t n = ring.size();
    for (std::size_t x = 0; x < edges.size(); ++x) {
        const std::size_t i = edges[x];
        const std::size_t count = Meeting(ring, edges, x + 1, ring.edge_box(i), meeting);
        for (std::size_t m = 0; m < count; ++m) {
            const std::size_t j = meeting[m];
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;
            if (SegmentsMeet(ring.vertex(i), ring.end(i), ring.vertex(j), ring.end(j))) return true;
        }
    }
    return false;
}

struct Crossing {
    std::size_t a_edge = 0, b_edge = 0;
    double a_t = 0.0, b_t = 0.0;  ///< where along each edge, 0 at its start, 1 at its end
    cl::IntPoint at;              ///< rounded to the grid
    bool a_enters = false;        ///< ring a passes into ring b here
};

/// Buffers one intersection needs, kept from call to call (per thread).
struct Scratch {
    std::vector<std::size_t> ea, eb;  ///< the edges taken of a and of b
    std::vector<Crossing> crossings;
    std::vector<std::size_t> order_a, order_b, pos_a, pos_b;
    std::vector<std::uint8_t> visited;
    std::vector<std::size_t> meeting;  ///< the edges one box meets
};

/// Every proper crossing of a's edges with b's into `out`; false where the rings touch without
/// crossing. `meeting` is scratch.
bool FindCrossings(const Ring& a, const std::vector<std::size_t>& ea, const Ring& b,
                   const std::vector<std::size_t>& eb, std::vector<Crossing>& out,
                   std::vector<std::size_t>& meeting) {
    out.clear();
    for (std::size_t i : ea) {
        // Copies: the pushes below could alias references, which would reload them every time.
        const cl::IntPoint p = a.vertex(i), q = a.end(i);
        const std::size_t count = Meeting(b, eb, 0, a.edge_box(i), meeting);
        for (std::size_t m = 0; m < count; ++m) {
            const std::size_t j = meeting[m];
            const cl::IntPoint &r = b.vertex(j), &s = b.end(j);
            const Int op = Cross(r, s, p), oq = Cross(r, s, q);
            const int sp = Sign(op), sq = Sign(oq);
            if (sp * sq > 0) continue;  // both ends of a's edge on one side of b's
            const Int orr = Cross(p, q, r), os = Cross(p, q, s);
            const int sr = Sign(orr), ss = Sign(os);
            if (sr * ss > 0) continue;
            if (sp == 0 || sq == 0 || sr == 0 || ss == 0) {
                if (SegmentsMeet(p, q, r, s)) return false;
                continue;
            }
            Crossing c;
            c.a_edge = i;
            c.b_edge = j;
            c.a_t = static_cast<double>(op) / (static_cast<double>(op) - static_cast<double>(oq));
            c.b_t = static_cast<double>(orr) / (static_cast<double>(orr) - static_cast<double>(os));
            c.at = cl::IntPoint(p.X + RoundDiv(Wide(q.X - p.X) * op, Wide(op) - oq),
                                p.Y + RoundDiv(Wide(q.Y - p.Y) * op, Wide(op) - oq));
            c.a_enters = op < 0;  // p lies right of b's edge, outside b's region
            for (const cl::IntPoint* v : {&p, &q, &r, &s}) {
                if (DistanceSquared(c.at, *v) < kMinSpacingSquared) return false;
            }
            out.push_back(c);
        }
    }
    return true;
}

/// The crossings in their order along one ring into `order`, and each one's place in it into
/// `pos`; false where two are too close to tell apart after rounding or where they do not
/// alternate between entering and leaving.
bool OrderAlong(const std::vector<Crossing>& crossings, bool along_a,
                std::vector<std::size_t>& order, std::vector<std::size_t>& pos) {
    order.resize(crossings.size());
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](std::size_t c) {
        const Crossing& x = crossings[c];
        return along_a ? std::make_pair(x.a_edge, x.a_t) : std::make_pair(x.b_edge, x.b_t);
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t l, std::size_t r) { return key(l) < key(r); });
    for (std::size_t k = 0; k < order.size(); ++k) {
        const Crossing& x = crossings[order[k]];
        const Crossing& y = crossings[order[(k + 1) % order.size()]];
        if (x.a_enters == y.a_enters) return false;
        if (DistanceSquared(x.at, y.at) < kMinSpacingSquared) return false;
    }
    pos.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) pos[order[k]] = k;
    return true;
}

/// Appends the vertices of `ring` after edge `from`'s start up to edge `to`'s start, unless the
/// next crossing lies further along the same edge (`same_edge_ahead`).
void AppendBetween(const Ring& ring, std::size_t from, std::size_t to, bool same_edge_ahead,
                   cl::Path& out) {
    if (same_edge_ahead) return;
    std::size_t e = from;
    do {
        e = e + 1 == ring.size() ? 0 : e + 1;
        out.push_back(ring.vertex(e));
    } while (e != to);
}

/// Greiner and Hormann's walk for the intersection of two regions, each left of its ring: from a
/// crossing where a enters b's region, along a to the next crossing, along b to the next, until
/// back at the start.
std::optional<cl::Paths> Trace(const Ring& a, const Ring& b, Scratch& w) {
    const std::vector<Crossing>& cr = w.crossings;
    const std::vector<std::size_t>&order_a = w.order_a, &order_b = w.order_b;
    const std::vector<std::size_t>&pos_a = w.pos_a, &pos_b = w.pos_b;
    const std::size_t k = cr.size();
    std::vector<std::uint8_t>& visited = w.visited;
    visited.assign(k, 0);
    cl::Paths out;
    for (std::size_t start : order_a) {
        if (!cr[start].a_enters || visited[start]) continue;
        cl::Path ring;
        ring.reserve(std::min(a.size() + b.size(), std::size_t{64}));  // seldom regrown
        std::size_t c = start;
        std::size_t steps = 0;
        do {
            if (visited[c] || ++steps > k) return std::nullopt;
            visited[c] = 1;
            ring.push_back(cr[c].at);
            const std::size_t x = order_a[(pos_a[c] + 1) % k];  // where a leaves b
            AppendBetween(a, cr[c].a_edge, cr[x].a_edge,
                          cr[x].a_edge == cr[c].a_edge && pos_a[x] > pos_a[c], ring);
            visited[x] = 1;
            ring.push_back(cr[x].at);
            const std::size_t y = order_b[(pos_b[x] + 1) % k];  // where b leaves a
            AppendBetween(b, cr[x].b_edge, cr[y].b_edge,
                          cr[y].b_edge == cr[x].b_edge && pos_b[y] > pos_b[x], ring);
            c = y;
        } while (c != start);
        out.push_back(std::move(ring));
    }
    return out;
}

}  // namespace

IntersectionRing::IntersectionRing(cl::Path path, Region region)
    : complement_(region == Region::kComplement), v_(std::move(path)) {
    if (!std::all_of(v_.begin(), v_.end(), InExactRange)) return;  // see kMaxExactCoordinate
    v_.erase(std::unique(v_.begin(), v_.end()), v_.end());
    while (v_.size() > 1 && v_.front() == v_.back()) v_.pop_back();
    const std::size_t n = v_.size();
    if (n < 3) return;
    Wide area2 = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) area2 += Wide{Cross(v_[0], v_[i], v_[i + 1])};
    if (area2 == 0) return;
    if ((area2 < 0) != complement_) std::reverse(v_.begin(), v_.end());
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    boxes_.reserve(n + chunks);  // the edges' boxes, then the chunks'
    for (std::size_t i = 0; i < n; ++i) {
        const cl::IntPoint &a = v_[i == 0 ? n - 1 : i - 1], &b = v_[i], &c = end(i);
        if (Cross(a, b, c) == 0 && (b.X - a.X) * (c.X - b.X) + (b.Y - a.Y) * (c.Y - b.Y) < 0)
            return;  // a spike: weakly simple at best
        boxes_.push_back(EdgeBox(b, c));
    }
    for (std::size_t c = 0; c < chunks; ++c) {
        Box chunk = boxes_[c * kChunk];
        for (std::size_t i = c * kChunk + 1; i < std::min(n, (c + 1) * kChunk); ++i)
            chunk = Joined(chunk, boxes_[i]);
        boxes_.push_back(chunk);
    }
    box_ = chunk_box(0);
    for (std::size_t c = 1; c < chunks; ++c) box_ = Joined(box_, chunk_box(c));
    usable_ = true;
}

void IntersectionRing::EdgesMeeting(const Box& box, std::vector<std::size_t>& out) const {
    out.clear();
    // Copies: the pushes could alias the reference and the members, which would reload them.
    const Box near = box;
    const std::size_t n = v_.size(), chunk_count = chunks();
    const Box* const boxes = boxes_.data();
    std::size_t kept = 0;
    for (std::size_t c = 0; c < chunk_count; ++c) {
        if (!Meet(boxes[n + c], near)) continue;
        const std::size_t last = std::min(n, (c + 1) * kChunk);
        if (out.size() < kept + kChunk) out.resize(kept + kChunk);
        // Branch-free: whether an edge's box meets goes either way at random.
        std::size_t* const to = out.data();
        for (std::size_t i = c * kChunk; i < last; ++i) {
            to[kept] = i;
            kept += Meet(boxes[i], near) ? 1 : 0;
        }
    }
    out.resize(kept);
}

bool IntersectionRing::InRegion(const cl::IntPoint& p) const {
    bool inside = false;
    for (std::size_t c = 0; c < chunks(); ++c) {
        const Box& box = chunk_box(c);
        if (box.y1 < p.Y || box.y0 > p.Y || box.x1 < p.X) continue;  // no edge crosses the ray
        const std::size_t last = std::min(v_.size(), (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < last; ++i) {
            const cl::IntPoint &a = v_[i], &e = end(i);
            if ((a.Y > p.Y) == (e.Y > p.Y)) continue;
            const Int side = Cross(a, e, p);
            if (e.Y > a.Y ? side > 0 : side < 0) inside = !inside;
        }
    }
    return inside != complement_;
}

std::optional<cl::Paths> IntersectRings(const cl::Path& a, const cl::Path& b) {
    return IntersectRings(IntersectionRing(a), IntersectionRing(b));
}

std::optional<cl::Paths> IntersectRings(const IntersectionRing& a, const IntersectionRing& b) {
    if (!a.usable() || !b.usable() || a.complement()) return std::nullopt;
    if (!Meet(a.box(), b.box())) return b.complement() ? cl::Paths{a.vertices()} : cl::Paths{};
    // Only edges whose boxes meet can cross: b's edges near a's box, a's edges near those, and b's
    // edges near a's again (a complement's box is the whole ring's, which says little).
    thread_local Scratch w;
    std::vector<std::size_t>&ea = w.ea, &eb = w.eb;
    b.EdgesMeeting(a.box(), eb);
    ea.clear();
    if (!eb.empty()) a.EdgesMeeting(BoxOfEdges(b, eb), ea);
    KeepMeeting(b, BoxOfEdges(a, ea), eb);
    const std::size_t na = ea.size(), nb = eb.size();
    if (na * nb > kMaxEdgePairs || na * na > kMaxEdgePairs || nb * nb > kMaxEdgePairs)
        return std::nullopt;
    if (TouchesItself(a, ea, w.meeting) || TouchesItself(b, eb, w.meeting)) return std::nullopt;
    if (!FindCrossings(a, ea, b, eb, w.crossings, w.meeting)) return std::nullopt;
    if (w.crossings.empty()) {
        if (b.complement() && a.InRegion(b.vertex(0))) return std::nullopt;  // a with b as a hole
        if (b.InRegion(a.vertex(0))) return cl::Paths{a.vertices()};
        if (a.InRegion(b.vertex(0))) return cl::Paths{b.vertices()};
        return cl::Paths{};
    }
    if (!OrderAlong(w.crossings, true, w.order_a, w.pos_a) ||
        !OrderAlong(w.crossings, false, w.order_b, w.pos_b))
        return std::nullopt;
    return Trace(a, b, w);
}

}  // namespace ariadne::mapping
