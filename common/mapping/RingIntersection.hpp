#pragma once

#include <cstddef>
#include <optional>
#include <polyclipping/clipper.hpp>
#include <vector>

namespace ariadne::mapping {

/// A ring prepared for IntersectRings, once however many rings it meets: without repeated
/// consecutive vertices, with the boxes of its edges and of chunks of them. Its region is the
/// ring's interior, or, for a complement, everything outside it; either way the region lies left
/// of the ring's edges as stored (counter-clockwise, or clockwise for a complement).
class IntersectionRing {
  public:
    enum class Region : bool { kInterior, kComplement };

    struct Box {
        ClipperLib::cInt x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    };

    explicit IntersectionRing(ClipperLib::Path path, Region region = Region::kInterior);

    /// False for rings IntersectRings leaves to Clipper: fewer than three distinct vertices, no
    /// area, a spike (an edge turning straight back), or a coordinate beyond ±2^30 units (107 km at
    /// 10⁴ units per metre).
    bool usable() const { return usable_; }
    bool complement() const { return complement_; }
    std::size_t size() const { return v_.size(); }
    const ClipperLib::IntPoint& vertex(std::size_t i) const { return v_[i]; }
    /// The end of edge i (the next vertex).
    const ClipperLib::IntPoint& end(std::size_t i) const {
        return v_[i + 1 == v_.size() ? 0 : i + 1];
    }
    const Box& edge_box(std::size_t i) const { return boxes_[i]; }
    const Box& box() const { return box_; }
    const ClipperLib::Path& vertices() const { return v_; }

    /// The edges whose boxes meet `box`, in order.
    void EdgesMeeting(const Box& box, std::vector<std::size_t>& out) const;

    /// Whether `p` lies in the region (crossing number, exact); never asked for a point on the
    /// boundary.
    bool InRegion(const ClipperLib::IntPoint& p) const;

  private:
    static constexpr std::size_t kChunk = 16;
    bool usable_ = false;
    bool complement_ = false;
    ClipperLib::Path v_;
    std::size_t chunks() const { return usable_ ? boxes_.size() - v_.size() : 0; }
    /// The box of chunk c: edges [c kChunk, (c + 1) kChunk).
    const Box& chunk_box(std::size_t c) const { return boxes_[v_.size() + c]; }

    /// The box of each edge, then of each chunk (one allocation for both).
    std::vector<Box> boxes_;
    Box box_;
};

/// The intersection of two simple rings' regions on Clipper's integer grid (with b a complement:
/// the difference a minus b), computed directly (docs/algorithms.md, "Direct pieces"): every
/// crossing of the two boundaries is found with exact integer predicates and rounded to the grid as
/// Clipper rounds it, and the boundary of the intersection is traced from crossing to crossing
/// (Greiner and Hormann's walk). Returns the rings of the intersection, counter-clockwise and
/// disjoint, each simply connected (possibly none), whatever the input rings' orientation. `a` must
/// be an interior. A difference whose result would have a hole (b wholly inside a) gives nullopt
/// too.
///
/// Only rings in general position are taken: no vertex of either ring on the other's boundary, no
/// edges of the two rings that touch or overlap without crossing, no two crossings or a crossing
/// and a vertex within 2 grid units (where rounding could fold the output), and neither ring
/// touching or crossing itself near the other. Anything else gives nullopt, and the caller asks
/// Clipper. So do coordinates beyond ±2^30 units (107 km at 10⁴ units per metre).
std::optional<ClipperLib::Paths> IntersectRings(const IntersectionRing& a,
                                                const IntersectionRing& b);

/// The same for rings prepared on the spot.
std::optional<ClipperLib::Paths> IntersectRings(const ClipperLib::Path& a,
                                                const ClipperLib::Path& b);

}  // namespace ariadne::mapping
