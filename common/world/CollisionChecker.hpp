#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "world/World.hpp"

namespace ariadne::world {

/// Outcome of a collision query.
struct CollisionResult {
    bool collides = false;
    int object_index = -1;    ///< lowest index of a colliding object (World::objects), -1 if none
    std::string object_name;  ///< its name, empty if none
};

/// Exact collision and inside tests against the world's ground truth, world frame, m:
/// prisms (walls pieces, boxes, table tops, occupancy-map rectangles) and cylinders (pillars,
/// table legs) as closed solids, meshes by their triangles (a box wholly inside a closed mesh
/// does not count), the ceiling as the half space above it. The floor is never a collision.
/// Holds a reference to the world, which must outlive the checker. Thread-safe const queries.
class CollisionChecker {
  public:
    /// Indexes the world's solids and mesh triangles in a planar grid of cell_size_m cells.
    explicit CollisionChecker(const World& world, double cell_size_m = 1.0);

    /// First (lowest-index) object the box intersects, touching included. For the robot, pass
    /// RobotFootprint(T_world_robot) (z 0..0.9 m): table tops above 0.9 m do not collide.
    CollisionResult Check(const geometry::OrientedBox& box) const;

    /// Every object the box intersects, ascending.
    std::vector<int> CollidingObjects(const geometry::OrientedBox& box) const;

    /// Index of an object whose solid contains p (boundary included), -1 if none. Meshes have
    /// no inside; floor and ceiling are not solids here.
    int SolidAt(const Eigen::Vector3d& p) const;

    const World& world() const { return *world_; }

  private:
    enum class ItemType : std::uint8_t { kPrism, kCylinder, kTriangle };
    struct Item {
        std::int32_t object;
        ItemType type;
        std::uint32_t index;  ///< into the object's prisms / cylinders, or the mesh's triangles
    };

    void Insert(const Item& item, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
    std::vector<std::uint32_t> ItemsNear(const Eigen::Vector2d& lo,
                                         const Eigen::Vector2d& hi) const;
    bool ItemIntersects(const Item& item, const geometry::OrientedBox& box) const;

    const World* world_;
    double cell_size_m_;
    Eigen::Vector2d grid_origin_ = Eigen::Vector2d::Zero();
    int cols_ = 1;
    int rows_ = 1;
    std::vector<Item> items_;
    std::vector<std::vector<std::uint32_t>> cells_;  ///< item ids per cell, row-major
};

}  // namespace ariadne::world
