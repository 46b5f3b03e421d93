#include "mapping/PolygonCleaning.hpp"

#include <algorithm>
#include <cstdint>

#include "mapping/GridRound.hpp"

namespace ariadne::mapping {
namespace {

namespace cl = ClipperLib;
using Int = cl::cInt;

// Clipper compares in doubles; a relative margin far above their rounding keeps every test here
// on the safe side of Clipper's.
constexpr double kMargin = 1e-6;

double SquaredDistance(const cl::IntPoint& a, const cl::IntPoint& b) {
    const Int dx = a.X - b.X, dy = a.Y - b.Y;
    return static_cast<double>(dx * dx + dy * dy);
}

}  // namespace

bool CleaningKeepsEveryVertex(const cl::Path& path, double distance) {
    const std::size_t n = path.size();
    if (n < 3 || !std::all_of(path.begin(), path.end(), InExactRange)) return false;
    const double limit = distance * distance * (1.0 + kMargin) + kMargin;
    double before = SquaredDistance(path[n - 1], path[0]);  // the edge into vertex i
    for (std::size_t i = 0; i < n; ++i) {
        const cl::IntPoint& p = path[i == 0 ? n - 1 : i - 1];
        const cl::IntPoint& v = path[i];
        const cl::IntPoint& q = path[i + 1 == n ? 0 : i + 1];
        const double after = SquaredDistance(v, q);
        // The triangle's least height, squared, is its doubled area squared over its longest
        // side squared. A vertex's height is never longer than either side at that vertex, so
        // every side is longer than the least height too.
        const double longest = std::max({before, after, SquaredDistance(p, q)});
        const auto area2 =
            static_cast<double>((v.X - p.X) * (q.Y - p.Y) - (v.Y - p.Y) * (q.X - p.X));
        if (area2 * area2 <= limit * longest) return false;
        before = after;
    }
    return true;
}

void CleanPolygonWhereNeeded(cl::Path& path, double distance) {
    if (!CleaningKeepsEveryVertex(path, distance)) cl::CleanPolygon(path, distance);
}

}  // namespace ariadne::mapping
