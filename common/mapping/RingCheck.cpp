#include "mapping/RingCheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ariadne::mapping {
namespace {

struct P {
    std::int64_t x = 0;
    std::int64_t y = 0;
    bool operator==(const P&) const = default;
};

int Orientation(const P& o, const P& a, const P& b) {
    // Exact: coordinates stay within +-1e9, so each product is below 4e18 < 2^63.
    const std::int64_t u = (a.x - o.x) * (b.y - o.y);
    const std::int64_t w = (a.y - o.y) * (b.x - o.x);
    return (u > w) - (u < w);
}

bool Within(const P& p, const P& q, const P& r) {  // q in the box of p-r
    return std::min(p.x, r.x) <= q.x && q.x <= std::max(p.x, r.x) && std::min(p.y, r.y) <= q.y &&
           q.y <= std::max(p.y, r.y);
}

bool Intersect(const P& p0, const P& p1, const P& q0, const P& q1) {
    const int d1 = Orientation(q0, q1, p0), d2 = Orientation(q0, q1, p1);
    const int d3 = Orientation(p0, p1, q0), d4 = Orientation(p0, p1, q1);
    if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    return (d1 == 0 && Within(q0, p0, q1)) || (d2 == 0 && Within(q0, p1, q1)) ||
           (d3 == 0 && Within(p0, q0, p1)) || (d4 == 0 && Within(p0, q1, p1));
}

}  // namespace

bool IsSimpleExact(const geometry::Ring2& ring, double resolution_m) {
    const std::size_t n = ring.size();
    if (n < 3) return false;
    Eigen::Vector2d lo = ring.front(), hi = ring.front();
    for (const auto& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    const double resolution = std::max(resolution_m, 0.5 * (hi - lo).maxCoeff() / 1e9);
    std::vector<P> v(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d q = (ring[i] - centre) / resolution;
        v[i] = {std::llround(q.x()), std::llround(q.y())};
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (v[i] == v[(i + 1) % n]) return false;
    }
    for (std::size_t i = 0; i < n; ++i) {
        // Bounding boxes first: most pairs are far apart.
        const P& a0 = v[i];
        const P& a1 = v[(i + 1) % n];
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
            const P& b0 = v[j];
            const P& b1 = v[(j + 1) % n];
            if (std::max(a0.x, a1.x) < std::min(b0.x, b1.x) ||
                std::max(b0.x, b1.x) < std::min(a0.x, a1.x) ||
                std::max(a0.y, a1.y) < std::min(b0.y, b1.y) ||
                std::max(b0.y, b1.y) < std::min(a0.y, a1.y)) {
                continue;
            }
            if (Intersect(a0, a1, b0, b1)) return false;
        }
    }
    return true;
}

}  // namespace ariadne::mapping
