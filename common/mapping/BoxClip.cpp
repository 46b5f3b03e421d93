#include "mapping/BoxClip.hpp"

#include <algorithm>
#include <cmath>

#include "mapping/GridRound.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;

GridBox BoundsOf(const cl::Path& path, std::size_t begin, std::size_t end) {
    GridBox b{path[begin].X, path[begin].Y, path[begin].X, path[begin].Y};
    for (std::size_t i = begin + 1; i < end; ++i) {
        b.x0 = std::min(b.x0, path[i].X);
        b.x1 = std::max(b.x1, path[i].X);
        b.y0 = std::min(b.y0, path[i].Y);
        b.y1 = std::max(b.y1, path[i].Y);
    }
    return b;
}

/// True when the box `b` lies wholly beyond one side of `box`.
bool Beyond(const GridBox& b, const GridBox& box) {
    return b.x1 < box.x0 || b.x0 > box.x1 || b.y1 < box.y0 || b.y0 > box.y1;
}

/// Bit per side of the box that p lies beyond.
int Code(const cl::IntPoint& p, const GridBox& box) {
    return (p.X < box.x0 ? 1 : 0) | (p.X > box.x1 ? 2 : 0) | (p.Y < box.y0 ? 4 : 0) |
           (p.Y > box.y1 ? 8 : 0);
}

cl::cInt Round(double v) { return RoundHalfAway(v); }

/// One Sutherland-Hodgman step: the part of `in` on the inner side of one line of the box.
template <typename Inside, typename Cross>
cl::Path Side(const cl::Path& in, Inside&& inside, Cross&& cross) {
    cl::Path out;
    out.reserve(in.size() + 4);
    for (std::size_t i = 0; i < in.size(); ++i) {
        const cl::IntPoint& a = in[i];
        const cl::IntPoint& b = in[(i + 1) % in.size()];
        const bool ia = inside(a), ib = inside(b);
        if (ia) out.push_back(a);
        if (ia != ib) out.push_back(cross(a, b));
    }
    return out;
}

cl::Path SutherlandHodgman(const cl::Path& path, const GridBox& box) {
    const auto at_x = [](cl::cInt x) {
        return [x](const cl::IntPoint& a, const cl::IntPoint& b) {
            const double t = static_cast<double>(x - a.X) / static_cast<double>(b.X - a.X);
            return cl::IntPoint(
                x, Round(static_cast<double>(a.Y) + t * static_cast<double>(b.Y - a.Y)));
        };
    };
    const auto at_y = [](cl::cInt y) {
        return [y](const cl::IntPoint& a, const cl::IntPoint& b) {
            const double t = static_cast<double>(y - a.Y) / static_cast<double>(b.Y - a.Y);
            return cl::IntPoint(
                Round(static_cast<double>(a.X) + t * static_cast<double>(b.X - a.X)), y);
        };
    };
    cl::Path p = Side(
        path, [&](const cl::IntPoint& q) { return q.X >= box.x0; }, at_x(box.x0));
    p = Side(
        p, [&](const cl::IntPoint& q) { return q.X <= box.x1; }, at_x(box.x1));
    p = Side(
        p, [&](const cl::IntPoint& q) { return q.Y >= box.y0; }, at_y(box.y0));
    return Side(
        p, [&](const cl::IntPoint& q) { return q.Y <= box.y1; }, at_y(box.y1));
}

}  // namespace

BoxClipPath::BoxClipPath(cl::Path path) : path_(std::move(path)) {
    if (path_.empty()) return;
    bounds_ = BoundsOf(path_, 0, path_.size());
    for (std::size_t begin = 0; begin < path_.size(); begin += kChunk) {
        chunks_.push_back(BoundsOf(path_, begin, std::min(begin + kChunk, path_.size())));
    }
}

cl::Path BoxClipPath::Clip(const GridBox& box) const {
    if (path_.size() < 3 || Beyond(bounds_, box)) return {};
    if (bounds_.x0 >= box.x0 && bounds_.x1 <= box.x1 && bounds_.y0 >= box.y0 &&
        bounds_.y1 <= box.y1) {
        return path_;
    }
    // A chunk beyond one side keeps only its first and last vertex: the segment between them
    // stays beyond that side too. The same for runs of single vertices next.
    cl::Path chunked;
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
        const std::size_t begin = c * kChunk, end = std::min(begin + kChunk, path_.size());
        if (Beyond(chunks_[c], box)) {
            chunked.push_back(path_[begin]);
            if (end - 1 > begin) chunked.push_back(path_[end - 1]);
        } else {
            chunked.insert(chunked.end(), path_.begin() + static_cast<std::ptrdiff_t>(begin),
                           path_.begin() + static_cast<std::ptrdiff_t>(end));
        }
    }
    cl::Path reduced;
    reduced.reserve(chunked.size());
    int run = Code(chunked[0], box);
    reduced.push_back(chunked[0]);
    for (std::size_t i = 1; i < chunked.size(); ++i) {
        const int here = Code(chunked[i], box);
        if (i + 1 < chunked.size() && (run & here & Code(chunked[i + 1], box)) != 0) {
            run &= here;  // dropped: the last kept vertex, this one and the next share a side
            continue;
        }
        reduced.push_back(chunked[i]);
        run = here;
    }
    if (reduced.size() < 3) return {};
    cl::Path out = SutherlandHodgman(reduced, box);
    if (out.size() < 3) return {};
    return out;
}

}  // namespace ariadne::mapping
