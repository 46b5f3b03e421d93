#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "world/World.hpp"

namespace ariadne::laser_sim {

/// The result of one ray, world frame.
struct RayHit {
    float distance_m = std::numeric_limits<float>::infinity();  ///< along the unit direction, m
    std::int32_t object_index = -1;  ///< World::objects index of what was hit, -1 for a miss
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();  ///< unit surface normal facing the origin

    bool Hit() const { return object_index >= 0; }
};

/// A ray in the world frame: unit direction, searched from the origin up to max_range_m.
struct Ray {
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
    Eigen::Vector3f direction = Eigen::Vector3f::UnitX();
    float max_range_m = 100.0F;
};

/// Up to 16 rays in structure-of-arrays form, world frame (directions unit length).
struct alignas(64) RayPacket {
    static constexpr int kSize = 16;
    int count = 0;  ///< rays 0..count-1 are cast
    alignas(64) float org_x[kSize];
    alignas(64) float org_y[kSize];
    alignas(64) float org_z[kSize];
    alignas(64) float dir_x[kSize];
    alignas(64) float dir_y[kSize];
    alignas(64) float dir_z[kSize];
    alignas(64) float max_range[kSize];
};

/// The results of a RayPacket; object -1 and distance +inf mark misses.
struct alignas(64) HitPacket {
    alignas(64) float distance[RayPacket::kSize];
    alignas(64) std::int32_t object[RayPacket::kSize];
    alignas(64) float normal_x[RayPacket::kSize];  ///< unit normal facing the origin
    alignas(64) float normal_y[RayPacket::kSize];
    alignas(64) float normal_z[RayPacket::kSize];
};

/// Ray casting against a world: its triangles in an Embree 3 scene (built once, high-quality
/// BVH, robust watertight mode), and the floor and ceiling as exact analytic planes (the floor
/// unbounded; the ceiling over the world's planar extent, PlanarExtent(), so that rays leaving
/// through a window see open sky). Owns the
/// Embree device and scene (released at destruction) and copies what it needs from the world.
/// Const queries are thread-safe.
class RayCaster {
  public:
    /// Builds the scene; returns nullptr with a message when Embree cannot start or build.
    static std::unique_ptr<RayCaster> Create(const world::World& world,
                                             std::string* error = nullptr);

    ~RayCaster();
    RayCaster(const RayCaster&) = delete;
    RayCaster& operator=(const RayCaster&) = delete;

    /// Nearest hit along origin + t * direction, 0 <= t <= max_range_m (direction made unit).
    RayHit Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                double max_range_m) const;

    /// Casts many rays, in packets of 16 in input order, on `threads` threads (0 = all hardware
    /// threads). The results do not depend on the thread count.
    void CastBatch(std::span<const Ray> rays, std::span<RayHit> hits, int threads = 1) const;

    /// Casts one packet (Embree rtcIntersect16).
    void CastPacket(const RayPacket& rays, HitPacket& hits) const;

    std::size_t TriangleCount() const { return triangle_object_.size(); }

  private:
    struct Embree;
    RayCaster() = default;

    std::unique_ptr<Embree> embree_;
    std::vector<std::int32_t> triangle_object_;
    std::int32_t floor_index_ = -1;
    std::int32_t ceiling_index_ = -1;
    float ceiling_m_ = 0.0F;
    Eigen::Vector2f ceiling_lo_ = Eigen::Vector2f::Zero();  ///< the ceiling covers [lo, hi] in x, y
    Eigen::Vector2f ceiling_hi_ = Eigen::Vector2f::Zero();
};

}  // namespace ariadne::laser_sim
