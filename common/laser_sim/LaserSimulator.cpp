#include "laser_sim/LaserSimulator.hpp"

#include <algorithm>
#include <array>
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
            direction_robot_.push_back(
                geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p)));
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
    const int bands = (config_.geometry.slices + kBandSlices - 1) / kBandSlices;
    ParallelFor(bands, config_.threads,
                [&](int band) { SimulateBand(band, T_world_robot, sequence, out); });
    return out;
}

void LaserSimulator::SimulateBand(int band, const geometry::Pose2& T_world_robot,
                                  std::uint64_t sequence, SimulatedScan& out) const {
    const geometry::ScannerGeometry& g = config_.geometry;
    const int n = g.points_per_slice;
    const int s0 = band * kBandSlices;
    const int band_slices = std::min(kBandSlices, g.slices - s0);
    const Eigen::Rotation2Dd R(T_world_robot.yaw_rad);
    // Per slice of the band: the rays' origin in the world and the noise of its cells.
    std::array<Eigen::Vector3f, kBandSlices> origin;
    std::vector<float> noise_range(static_cast<std::size_t>(band_slices * n)),
        noise_refl(noise_range.size());
    for (int k = 0; k < band_slices; ++k) {
        const Eigen::Vector3d& o = origin_robot_[static_cast<std::size_t>(s0 + k)];
        const Eigen::Vector2d xy = T_world_robot.Translation() + R * o.head<2>();
        origin[static_cast<std::size_t>(k)] = Eigen::Vector3d(xy.x(), xy.y(), o.z()).cast<float>();
        GaussianPairs(config_.seed, sequence, Cell(s0 + k, 0), n, noise_range.data() + k * n,
                      noise_refl.data() + k * n);
    }
    // Packets are tiles of kBandSlices slices x (16 / kBandSlices) neighbouring rays: narrower
    // bundles than 16 rays of one slice, so Embree's packet traversal visits fewer nodes.
    constexpr int kTileWidth = RayPacket::kSize / kBandSlices;
    const float search_range =
        static_cast<float>(g.max_range_m + 5.0 * config_.range_noise_sigma_m);
    RayPacket rays;
    HitPacket hits;
    std::array<std::size_t, RayPacket::kSize> lane_cell{}, lane_noise{};
    for (int p0 = 0; p0 < n; p0 += kTileWidth) {
        rays.count = 0;
        for (int k = 0; k < band_slices; ++k) {
            for (int p = p0; p < std::min(n, p0 + kTileWidth); ++p) {
                const int i = rays.count++;
                lane_cell[static_cast<std::size_t>(i)] = Cell(s0 + k, p);
                lane_noise[static_cast<std::size_t>(i)] = static_cast<std::size_t>(k * n + p);
                const Eigen::Vector3d& d = direction_robot_[Cell(s0 + k, p)];
                const Eigen::Vector2d d_xy = R * d.head<2>();
                const Eigen::Vector3f& o = origin[static_cast<std::size_t>(k)];
                rays.org_x[i] = o.x();
                rays.org_y[i] = o.y();
                rays.org_z[i] = o.z();
                rays.dir_x[i] = static_cast<float>(d_xy.x());
                rays.dir_y[i] = static_cast<float>(d_xy.y());
                rays.dir_z[i] = static_cast<float>(d.z());
                rays.max_range[i] = search_range;
            }
        }
        caster_->CastPacket(rays, hits);
        for (int i = 0; i < rays.count; ++i) {
            const std::size_t noise = lane_noise[static_cast<std::size_t>(i)];
            StoreReturn(rays, hits, i, lane_cell[static_cast<std::size_t>(i)], noise_range[noise],
                        noise_refl[noise], out);
        }
    }
}

void LaserSimulator::StoreReturn(const RayPacket& rays, const HitPacket& hits, int lane,
                                 std::size_t cell, float noise_range, float noise_refl,
                                 SimulatedScan& out) const {
    const std::int32_t object = hits.object[lane];
    if (object < 0) return;  // a miss stays invalid
    const ReturnModel model{static_cast<float>(config_.range_noise_sigma_m),
                            static_cast<float>(config_.reflectance_noise_sigma),
                            static_cast<float>(1.0 / (config_.reflectance_half_range_m *
                                                      config_.reflectance_half_range_m)),
                            static_cast<float>(config_.geometry.min_range_m),
                            static_cast<float>(config_.geometry.max_range_m)};
    const float range = hits.distance[lane] + model.sigma_range * noise_range;
    out.object_index[cell] = object;
    out.true_range_m[cell] = hits.distance[lane];
    if (range < model.min_range || range > model.max_range) return;  // stays invalid
    const float cos_incidence =
        std::abs(hits.normal_x[lane] * rays.dir_x[lane] + hits.normal_y[lane] * rays.dir_y[lane] +
                 hits.normal_z[lane] * rays.dir_z[lane]);
    out.scan.range_m[cell] = range;
    out.scan.reflectance[cell] = model.Reflectance(
        object_reflectance_[static_cast<std::size_t>(object)], cos_incidence, range, noise_refl);
    out.scan.valid[cell] = 1;
}

}  // namespace ariadne::laser_sim
