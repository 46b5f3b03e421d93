#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"
#include "laser_sim/LaserSimConfig.hpp"
#include "laser_sim/RayCaster.hpp"
#include "world/World.hpp"

namespace ariadne::laser_sim {

/// One simulated 3D scan with its ground truth.
struct SimulatedScan {
    /// What the scanner delivers: organised grid (slice-major), nominal slice pitches, noisy
    /// ranges and reflectances, invalid cells where the ray missed or the noisy range fell
    /// outside [min_range_m, max_range_m]; T_odom_robot, sequence and stamps as passed in,
    /// stamp_end_s = stamp_start_s + AcquisitionTimeS(config).
    geometry::Scan3D scan;
    geometry::Pose2 T_world_robot;  ///< the true pose the rays were cast from
    /// Per cell: World::objects index the ray hit (also where the return is invalid for being too
    /// close or too far), -1 when nothing lies within max_range_m + 5 sigma.
    std::vector<std::int32_t> object_index;
    std::vector<float>
        true_range_m;  ///< per cell: noise-free range, m; +inf where object_index is -1
};

/// The pitched 2D laser scanner in a world. Rays follow geometry::RayOriginInRobot and
/// RayDirectionInRobot exactly (the same functions turn ranges back into points), cast from the
/// robot's true pose. The robot stands still during a scan; its own body is not modelled.
/// Owns (shares) a RayCaster; const methods are thread-safe.
class LaserSimulator {
  public:
    /// A simulator, or the configuration's problems (nullptr then).
    struct CreateResult {
        std::unique_ptr<LaserSimulator> simulator;
        std::vector<std::string> errors;
    };

    /// Validates the config and builds the ray caster for the world.
    static CreateResult Create(const world::World& world, const LaserSimConfig& config);
    /// As above with an existing caster of the same world (shared, e.g. with a visibility check).
    static CreateResult Create(std::shared_ptr<const RayCaster> caster, const world::World& world,
                               const LaserSimConfig& config);

    /// Simulates one scan from the true pose T_world_robot (world frame), labelled with the
    /// odometry pose T_odom_robot, a sequence number and the start stamp (s). Noise depends on
    /// (seed, sequence, cell) only: the same inputs give the same scan bit for bit, whatever
    /// the thread count.
    SimulatedScan Simulate(const geometry::Pose2& T_world_robot,
                           const geometry::Pose2& T_odom_robot, std::uint64_t sequence,
                           double stamp_start_s) const;

    const LaserSimConfig& config() const { return config_; }
    const RayCaster& caster() const { return *caster_; }
    std::shared_ptr<const RayCaster> shared_caster() const { return caster_; }

  private:
    LaserSimulator(std::shared_ptr<const RayCaster> caster, const world::World& world,
                   const LaserSimConfig& config);
    static constexpr int kBandSlices = 4;  ///< slices per task and per ray packet
    void SimulateBand(int band, const geometry::Pose2& T_world_robot, std::uint64_t sequence,
                      SimulatedScan& out) const;
    void StoreReturn(const RayPacket& rays, const HitPacket& hits, int lane, std::size_t cell,
                     float noise_range, float noise_refl, SimulatedScan& out) const;
    std::size_t Cell(int slice, int point) const {
        return static_cast<std::size_t>(slice) *
                   static_cast<std::size_t>(config_.geometry.points_per_slice) +
               static_cast<std::size_t>(point);
    }

    std::shared_ptr<const RayCaster> caster_;
    LaserSimConfig config_;
    std::vector<float> object_reflectance_;         ///< per World::objects index
    std::vector<Eigen::Vector3d> origin_robot_;     ///< per slice, robot frame
    std::vector<Eigen::Vector3d> direction_robot_;  ///< per cell, robot frame, unit
};

}  // namespace ariadne::laser_sim
