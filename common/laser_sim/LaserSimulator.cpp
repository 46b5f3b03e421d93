#include "laser_sim/LaserSimulator.hpp"

#include <algorithm>
#include <cmath>

#include "laser_sim/CounterNoise.hpp"
#include "laser_sim/ParallelFor.hpp"

namespace ariadne::laser_sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The measurement model of one return (docs/algorithms.md): Gaussian range noise; reflectance
// = object reflectance * |cos(incidence)| * distance fall-off + Gaussian noise, clamped to [0, 1].
struct ReturnModel {
    float sigma_range;
    float sigma_reflectance;
    float inv_half_range_sq;
    float min_range;
    float max_range;

    float Reflectance(float rho, float cos_incidence, float range, float noise) const {
        const float falloff = 1.0F / (1.0F + range * range * inv_half_range_sq);
        return std::clamp(rho * cos_incidence * falloff + sigma_reflectance * noise, 0.0F, 1.0F);
    }
};

}  // namespace

LaserSimulator::CreateResult LaserSimulator::Create(const world::World& world,
                                                    const LaserSimConfig& config) {
    CreateResult result;
    result.errors = Validate(config);
    if (!result.errors.empty()) return result;
    std::string error;
    std::shared_ptr<const RayCaster> caster = RayCaster::Create(world, &error);
    if (!caster) {
        result.errors.push_back(error);
        return result;
    }
    return Create(std::move(caster), world, config);
}

LaserSimulator::CreateResult LaserSimulator::Create(std::shared_ptr<const RayCaster> caster,
                                                    const world::World& world,
                                                    const LaserSimConfig& config) {
    CreateResult result;
    result.errors = Validate(config);
    if (!caster) result.errors.emplace_back("no ray caster given");
    if (!result.errors.empty()) return result;
    result.simulator.reset(new LaserSimulator(std::move(caster), world, config));
    return result;
}

LaserSimulator::LaserSimulator(std::shared_ptr<const RayCaster> caster, const world::World& world,
                               const LaserSimConfig& config)
    : caster_(std::move(caster)), config_(config) {
    for (const auto& object : world.objects) object_reflectance_.push_back(object.reflectance);
    const geometry::ScannerGeometry& g = config_.geometry;
    // The ray table uses exactly the functions that turn the scan back into points.
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = geometry::NominalSlicePitchRad(g, s);
        origin_robot_.push_back(geometry::RayOriginInRobot(g, pitch));
        for (int p = 0; p < g.points_per_slice; ++p) {
            direction_robot_.push_back(geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p)));
        }
    }
}

SimulatedScan LaserSimulator::Simulate(const geometry::Pose2& T_world_robot,
                                       const geometry::Pose2& T_odom_robot, std::uint64_t sequence,
                                       double stamp_start_s) const {
    SimulatedScan out;
    out.scan = geometry::MakeEmptyScan(config_.geometry);
    out.scan.sequence = sequence;
    out.scan.stamp_start_s = stamp_start_s;
    out.scan.stamp_end_s = stamp_start_s + AcquisitionTimeS(config_);
    out.scan.T_odom_robot = T_odom_robot;
    out.T_world_robot = T_world_robot;
    out.object_index.assign(out.scan.CellCount(), -1);
    out.true_range_m.assign(out.scan.CellCount(), kInf);
    ParallelFor(config_.geometry.slices, config_.threads,
                [&](int slice) { SimulateSlice(slice, T_world_robot, sequence, out); });
    return out;
}

void LaserSimulator::SimulateSlice(int slice, const geometry::Pose2& T_world_robot,
                                   std::uint64_t sequence, SimulatedScan& out) const {
    const geometry::ScannerGeometry& g = config_.geometry;
    const int n = g.points_per_slice;
    const std::size_t first = static_cast<std::size_t>(slice) * static_cast<std::size_t>(n);
    const double c = std::cos(T_world_robot.yaw_rad);
    const double s = std::sin(T_world_robot.yaw_rad);
    const Eigen::Vector3d& o = origin_robot_[static_cast<std::size_t>(slice)];
    const Eigen::Vector3d origin(T_world_robot.x_m + c * o.x() - s * o.y(),
                                 T_world_robot.y_m + s * o.x() + c * o.y(), o.z());
    std::vector<float> noise_range(static_cast<std::size_t>(n)), noise_refl(static_cast<std::size_t>(n));
    GaussianPairs(config_.seed, sequence, first, n, noise_range.data(), noise_refl.data());
    const ReturnModel model{static_cast<float>(config_.range_noise_sigma_m),
                            static_cast<float>(config_.reflectance_noise_sigma),
                            static_cast<float>(1.0 / (config_.reflectance_half_range_m * config_.reflectance_half_range_m)),
                            static_cast<float>(g.min_range_m), static_cast<float>(g.max_range_m)};
    // A little beyond max range, so that noise can carry returns just past it out of range.
    const float search_range = model.max_range + 5.0F * model.sigma_range;
    RayPacket rays;
    HitPacket hits;
    for (int p0 = 0; p0 < n; p0 += RayPacket::kSize) {
        rays.count = std::min(RayPacket::kSize, n - p0);
        for (int i = 0; i < rays.count; ++i) {
            const Eigen::Vector3d& d = direction_robot_[first + static_cast<std::size_t>(p0 + i)];
            rays.org_x[i] = static_cast<float>(origin.x());
            rays.org_y[i] = static_cast<float>(origin.y());
            rays.org_z[i] = static_cast<float>(origin.z());
            rays.dir_x[i] = static_cast<float>(c * d.x() - s * d.y());
            rays.dir_y[i] = static_cast<float>(s * d.x() + c * d.y());
            rays.dir_z[i] = static_cast<float>(d.z());
            rays.max_range[i] = search_range;
        }
        caster_->CastPacket(rays, hits);
        for (int i = 0; i < rays.count; ++i) {
            const std::size_t cell = first + static_cast<std::size_t>(p0 + i);
            const auto k = static_cast<std::size_t>(p0 + i);
            if (hits.object[i] < 0) continue;
            const float range = hits.distance[i] + model.sigma_range * noise_range[k];
            const float cos_incidence = std::abs(hits.normal_x[i] * rays.dir_x[i] + hits.normal_y[i] * rays.dir_y[i] +
                                                 hits.normal_z[i] * rays.dir_z[i]);
            out.object_index[cell] = hits.object[i];
            out.true_range_m[cell] = hits.distance[i];
            if (range < model.min_range || range > model.max_range) continue;  // stays invalid
            out.scan.range_m[cell] = range;
            out.scan.reflectance[cell] = model.Reflectance(
                object_reflectance_[static_cast<std::size_t>(hits.object[i])], cos_incidence, range, noise_refl[k]);
            out.scan.valid[cell] = 1;
        }
    }
}

}  // namespace ariadne::laser_sim
