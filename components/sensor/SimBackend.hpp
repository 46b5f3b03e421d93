#pragma once

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "ScannerBackend.hpp"
#include "laser_sim/LaserSimConfig.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "world/World.hpp"

namespace ariadne::components::sensor {

/// The simulated scanner: laser_sim::LaserSimulator in a world, casting from the robot's TRUE
/// pose (simulation ground truth) and labelling the scan with the odometry pose. Each requested
/// resolution gets its own simulator, all sharing one ray caster (one Embree scene).
class SimBackend final : public ScannerBackend {
  public:
    /// A backend, or the configuration's problems (nullptr then).
    struct CreateResult {
        std::unique_ptr<SimBackend> backend;
        std::vector<std::string> errors;
    };
    /// Builds the ray caster for the world; config's geometry gives everything but the
    /// resolution, which each request chooses.
    static CreateResult Create(world::World world, const laser_sim::LaserSimConfig& config);

    std::string Name() const override { return "sim"; }
    std::string Describe() const override;
    BackendInputs Inputs() const override { return {true, true}; }
    /// Refuses requests without both poses and resolutions the simulator cannot build.
    Admission Admit(const AcquireRequest& request) override;
    AcquireResult Acquire(const AcquireRequest& request) override;

  private:
    SimBackend(world::World world, const laser_sim::LaserSimConfig& config,
               std::unique_ptr<laser_sim::LaserSimulator> first);
    /// The simulator for a resolution (created on first use), or nullptr with `error` set.
    const laser_sim::LaserSimulator* SimulatorFor(int points_per_slice, int slices,
                                                  std::string& error);

    world::World world_;
    laser_sim::LaserSimConfig config_;
    std::map<std::pair<int, int>, std::unique_ptr<laser_sim::LaserSimulator>> simulators_;
};

}  // namespace ariadne::components::sensor
