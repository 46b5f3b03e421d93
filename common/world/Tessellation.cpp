#include "world/Tessellation.hpp"

#include "world/Solids.hpp"

namespace ariadne::world {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool InTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                const Eigen::Vector2d& c) {
    return Cross(a, b, p) >= 0.0 && Cross(b, c, p) >= 0.0 && Cross(c, a, p) >= 0.0;
}

// True when corner `cur` of the remaining polygon is convex and no other vertex lies in it.
bool IsEar(const geometry::Ring2& ring, const std::vector<std::uint32_t>& idx, std::size_t k) {
    const std::size_t n = idx.size();
    const auto& a = ring[idx[(k + n - 1) % n]];
    const auto& b = ring[idx[k]];
    const auto& c = ring[idx[(k + 1) % n]];
    if (Cross(a, b, c) <= 0.0) return false;
    for (std::size_t j = 0; j < n; ++j) {
        if (j == k || j == (k + 1) % n || j == (k + n - 1) % n) continue;
        const auto& p = ring[idx[j]];
        if (p == a || p == b || p == c) continue;
        if (InTriangle(p, a, b, c)) return false;
    }
    return true;
}

std::uint32_t AddVertex(TriangleMesh& mesh, const Eigen::Vector2d& xy, double z) {
    mesh.vertices.emplace_back(xy.x(), xy.y(), z);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

void AddTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                 std::int32_t object) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangle_object.push_back(object);
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> TriangulatePolygon(const geometry::Ring2& ring) {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::uint32_t> idx(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
    while (idx.size() > 3) {
        std::size_t ear = idx.size();
        for (std::size_t k = 0; k < idx.size() && ear == idx.size(); ++k) {
            if (IsEar(ring, idx, k)) ear = k;
        }
        if (ear == idx.size()) {
            // Only rounding can leave no ear in a simple polygon: clip the most convex corner.
            double best = -1e300;
            for (std::size_t k = 0; k < idx.size(); ++k) {
                const std::size_t n = idx.size();
                const double c =
                    Cross(ring[idx[(k + n - 1) % n]], ring[idx[k]], ring[idx[(k + 1) % n]]);
                if (c > best) {
                    best = c;
                    ear = k;
                }
            }
        }
        const std::size_t n = idx.size();
        triangles.push_back({idx[(ear + n - 1) % n], idx[ear], idx[(ear + 1) % n]});
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(ear));
    }
    if (idx.size() == 3) triangles.push_back({idx[0], idx[1], idx[2]});
    return triangles;
}

void AppendPrism(const PrismSolid& prism, std::int32_t object, TriangleMesh& mesh) {
    const std::size_t n = prism.outline.size();
    std::vector<std::uint32_t> bottom(n), top(n);
    for (std::size_t i = 0; i < n; ++i) {
        bottom[i] = AddVertex(mesh, prism.outline[i], prism.z_min_m);
        top[i] = AddVertex(mesh, prism.outline[i], prism.z_max_m);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        // Edge i -> j of a counter-clockwise outline has the solid on its left: outward is right.
        AddTriangle(mesh, bottom[i], bottom[j], top[j], object);
        AddTriangle(mesh, bottom[i], top[j], top[i], object);
    }
    for (const auto& t : TriangulatePolygon(prism.outline)) {
        AddTriangle(mesh, top[t[0]], top[t[1]], top[t[2]], object);
        AddTriangle(mesh, bottom[t[0]], bottom[t[2]], bottom[t[1]], object);
    }
}

void AppendCylinder(const CylinderSolid& cylinder, int segments, std::int32_t object,
                    TriangleMesh& mesh) {
    PrismSolid prism;
    prism.outline = CirclePolygon(cylinder.center_xy, cylinder.radius_m, segments);
    prism.z_min_m = cylinder.z_min_m;
    prism.z_max_m = cylinder.z_max_m;
    AppendPrism(prism, object, mesh);
}

}  // namespace ariadne::world
