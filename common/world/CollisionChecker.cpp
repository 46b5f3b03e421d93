#include "world/CollisionChecker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/Solids.hpp"

namespace ariadne::world {
namespace {

constexpr int kMaxCellsPerAxis = 1024;

struct Aabb2 {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
    void Add(const Eigen::Vector2d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
};

Aabb2 BoxAabb(const geometry::OrientedBox& box) {
    Aabb2 a;
    for (const auto& c : geometry::FootprintCorners(box)) a.Add(c);
    return a;
}

}  // namespace

CollisionChecker::CollisionChecker(const World& world, double cell_size_m)
    : world_(&world), cell_size_m_(cell_size_m) {
    const auto [lo, hi] = PlanarExtent(world);
    const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    cell_size_m_ = std::max(cell_size_m_, extent / kMaxCellsPerAxis);
    grid_origin_ = lo;
    cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_size_m_)) + 1);
    rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_size_m_)) + 1);
    cells_.resize(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_));
    for (std::size_t o = 0; o < world.objects.size(); ++o) {
        const WorldObject& object = world.objects[o];
        const auto oi = static_cast<std::int32_t>(o);
        for (std::uint32_t i = 0; i < object.prisms.size(); ++i) {
            Aabb2 a;
            for (const auto& p : object.prisms[i].outline) a.Add(p);
            Insert({oi, ItemType::kPrism, i}, a.lo, a.hi);
        }
        for (std::uint32_t i = 0; i < object.cylinders.size(); ++i) {
            const auto& c = object.cylinders[i];
            const Eigen::Vector2d r = Eigen::Vector2d::Constant(c.radius_m);
            Insert({oi, ItemType::kCylinder, i}, c.center_xy - r, c.center_xy + r);
        }
        if (!object.surface_only) continue;
        for (std::uint32_t t = object.first_triangle;
             t < object.first_triangle + object.triangle_count; ++t) {
            Aabb2 a;
            for (const auto v : world.mesh.triangles[t]) a.Add(world.mesh.vertices[v].head<2>());
            Insert({oi, ItemType::kTriangle, t}, a.lo, a.hi);
        }
    }
}

void CollisionChecker::Insert(const Item& item, const Eigen::Vector2d& lo,
                              const Eigen::Vector2d& hi) {
    const auto id = static_cast<std::uint32_t>(items_.size());
    items_.push_back(item);
    const int c0 = std::clamp(
        static_cast<int>(std::floor((lo.x() - grid_origin_.x()) / cell_size_m_)), 0, cols_ - 1);
    const int c1 = std::clamp(
        static_cast<int>(std::floor((hi.x() - grid_origin_.x()) / cell_size_m_)), 0, cols_ - 1);
    const int r0 = std::clamp(
        static_cast<int>(std::floor((lo.y() - grid_origin_.y()) / cell_size_m_)), 0, rows_ - 1);
    const int r1 = std::clamp(
        static_cast<int>(std::floor((hi.y() - grid_origin_.y()) / cell_size_m_)), 0, rows_ - 1);
    for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c)
            cells_[static_cast<std::size_t>(r * cols_ + c)].push_back(id);
    }
}

std::vector<std::uint32_t> CollisionChecker::ItemsNear(const Eigen::Vector2d& lo,
                                                       const Eigen::Vector2d& hi) const {
    std::vector<std::uint32_t> ids;
    const double fc0 = std::floor((lo.x() - grid_origin_.x()) / cell_size_m_);
    const double fc1 = std::floor((hi.x() - grid_origin_.x()) / cell_size_m_);
    const double fr0 = std::floor((lo.y() - grid_origin_.y()) / cell_size_m_);
    const double fr1 = std::floor((hi.y() - grid_origin_.y()) / cell_size_m_);
    if (!(fc1 >= 0 && fr1 >= 0 && fc0 < cols_ && fr0 < rows_)) return ids;  // also rejects NaN
    const int c0 = std::max(0, static_cast<int>(fc0)),
              c1 = std::min(cols_ - 1, static_cast<int>(fc1));
    const int r0 = std::max(0, static_cast<int>(fr0)),
              r1 = std::min(rows_ - 1, static_cast<int>(fr1));
    for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
            const auto& cell = cells_[static_cast<std::size_t>(r * cols_ + c)];
            ids.insert(ids.end(), cell.begin(), cell.end());
        }
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

bool CollisionChecker::ItemIntersects(const Item& item, const geometry::OrientedBox& box) const {
    const WorldObject& object = world_->objects[static_cast<std::size_t>(item.object)];
    switch (item.type) {
        case ItemType::kPrism:
            return Intersects(object.prisms[item.index], box);
        case ItemType::kCylinder:
            return Intersects(object.cylinders[item.index], box);
        case ItemType::kTriangle: {
            const auto& t = world_->mesh.triangles[item.index];
            const auto& v = world_->mesh.vertices;
            return TriangleIntersectsBox(v[t[0]], v[t[1]], v[t[2]], box);
        }
    }
    return false;
}

std::vector<int> CollisionChecker::CollidingObjects(const geometry::OrientedBox& box) const {
    std::vector<int> hits;
    const Aabb2 a = BoxAabb(box);
    for (const auto id : ItemsNear(a.lo, a.hi)) {
        const Item& item = items_[id];
        if (std::find(hits.begin(), hits.end(), item.object) != hits.end()) continue;
        if (ItemIntersects(item, box)) hits.push_back(item.object);
    }
    if (world_->ceiling_m && box.z_max_m >= *world_->ceiling_m)
        hits.push_back(world_->ceiling_index);
    std::sort(hits.begin(), hits.end());
    return hits;
}

CollisionResult CollisionChecker::Check(const geometry::OrientedBox& box) const {
    CollisionResult result;
    const auto hits = CollidingObjects(box);
    if (hits.empty()) return result;
    result.collides = true;
    result.object_index = hits.front();
    result.object_name = world_->objects[static_cast<std::size_t>(hits.front())].name;
    return result;
}

int CollisionChecker::SolidAt(const Eigen::Vector3d& p) const {
    int found = -1;
    for (const auto id : ItemsNear(p.head<2>(), p.head<2>())) {
        const Item& item = items_[id];
        if (found >= 0 && item.object >= found) continue;
        const WorldObject& object = world_->objects[static_cast<std::size_t>(item.object)];
        const bool inside =
            (item.type == ItemType::kPrism && Contains(object.prisms[item.index], p)) ||
            (item.type == ItemType::kCylinder && Contains(object.cylinders[item.index], p));
        if (inside) found = item.object;
    }
    return found;
}

}  // namespace ariadne::world
