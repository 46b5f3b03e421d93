#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "SimTestUtil.hpp"
#include "geometry/Angles.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::laser_sim {
namespace {

using test::BoxRoom;
using test::LoadWorld;

std::unique_ptr<LaserSimulator> MakeSimulator(const world::World& world,
                                              const LaserSimConfig& config) {
    auto created = LaserSimulator::Create(world, config);
    EXPECT_TRUE(created.errors.empty()) << (created.errors.empty() ? "" : created.errors.front());
    return std::move(created.simulator);
}

// World-frame points of the valid cells, with their cell indices.
std::vector<std::pair<std::size_t, Eigen::Vector3d>> WorldPoints(const SimulatedScan& s) {
    std::vector<std::pair<std::size_t, Eigen::Vector3d>> points;
    const Eigen::Isometry3d T = geometry::ToIsometry3(s.T_world_robot);
    for (int slice = 0; slice < s.scan.geometry.slices; ++slice) {
        for (int p = 0; p < s.scan.geometry.points_per_slice; ++p) {
            const std::size_t i = s.scan.Index(slice, p);
            if (s.scan.valid[i])
                points.emplace_back(i, T * geometry::CellPointInRobot(s.scan, slice, p));
        }
    }
    return points;
}

TEST(LaserSimulator, BoxRoomPointsLieOnWallsFloorOrCeiling) {
    const double sx = 8.0, sy = 6.0, h = 3.0;
    const world::World world = LoadWorld(BoxRoom(sx, sy, h, "[2, 2, 0]"));
    LaserSimConfig config;
    const auto sim = MakeSimulator(world, config);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> ux(1.0, sx - 1.0), uy(1.0, sy - 1.0), yaw(-3.1, 3.1);
    const double sigma = config.range_noise_sigma_m;
    std::size_t points = 0, beyond_4_sigma = 0;
    for (int trial = 0; trial < 6; ++trial) {
        const geometry::Pose2 pose{ux(rng), uy(rng), yaw(rng)};
        const SimulatedScan s = sim->Simulate(pose, {}, static_cast<std::uint64_t>(trial), 0.0);
        // A closed room with a ceiling within range: every ray returns.
        ASSERT_EQ(std::count(s.scan.valid.begin(), s.scan.valid.end(), 1),
                  static_cast<long>(s.scan.CellCount()));
        for (const auto& [cell, q] : WorldPoints(s)) {
            const double d = std::min({std::abs(q.x() - 0.1), std::abs(q.x() - (sx - 0.1)),
                                       std::abs(q.y() - 0.1), std::abs(q.y() - (sy - 0.1)),
                                       std::abs(q.z()), std::abs(q.z() - h)});
            // Gaussian noise: 6 sigma bounds every point (P = 2e-9 each), while 4 sigma is
            // exceeded by at most 6.3e-5 of them (along the range; less across the surface).
            ASSERT_LE(d, 6.0 * sigma)
                << "cell " << cell << " at " << q.transpose() << " pose " << trial;
            beyond_4_sigma += d > 4.0 * sigma ? 1 : 0;
            ++points;
            const auto& kind = world.objects[static_cast<std::size_t>(s.object_index[cell])].kind;
            if (std::abs(q.z()) <= 4.0 * sigma) {
                EXPECT_TRUE(kind == world::ObjectKind::kFloor || kind == world::ObjectKind::kWalls);
            }
        }
    }
    EXPECT_LE(static_cast<double>(beyond_4_sigma),
              2.0 * 6.3e-5 * static_cast<double>(points) + 10.0)
        << beyond_4_sigma << " of " << points;
}

TEST(LaserSimulator, NoiselessPointsLieExactlyOnTheSurfaces) {
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]"));
    LaserSimConfig config;
    config.range_noise_sigma_m = 0.0;
    const auto sim = MakeSimulator(world, config);
    const SimulatedScan s = sim->Simulate({3.0, 2.5, 0.7}, {}, 0, 0.0);
    for (const auto& [cell, q] : WorldPoints(s)) {
        const double d =
            std::min({std::abs(q.x() - 0.1), std::abs(q.x() - 7.9), std::abs(q.y() - 0.1),
                      std::abs(q.y() - 5.9), std::abs(q.z()), std::abs(q.z() - 3.0)});
        ASSERT_LE(d, 2e-5) << q.transpose();
    }
}

TEST(LaserSimulator, TableTopIsHitAboveItsLegsAndJutsOut) {
    // Robot 2 m west of a standing table facing it; top 1.6 x 0.8 at 1.05 m, legs 0.25 m inset.
    const world::World world = LoadWorld(BoxRoom(
        8.0, 6.0, 3.0, "[1.5, 3, 0]",
        "  - table: {center: [4.0, 3.0], size: [0.8, 1.6], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 0, name: table}\n"));
    LaserSimConfig config;
    config.range_noise_sigma_m = 0.0;
    const auto sim = MakeSimulator(world, config);
    const SimulatedScan s = sim->Simulate(world.robot_start, {}, 0, 0.0);
    const int table = world.FindObject("table");
    int top_hits = 0, leg_hits = 0, jutting_hits = 0;
    for (const auto& [cell, q] : WorldPoints(s)) {
        if (s.object_index[cell] != table) continue;
        const Eigen::Vector2d local = q.head<2>() - Eigen::Vector2d(4.0, 3.0);
        if (q.z() >= 1.01 - 1e-4) {
            ++top_hits;
            EXPECT_LE(std::abs(local.x()), 0.4 + 1e-4);
            EXPECT_LE(std::abs(local.y()), 0.8 + 1e-4);
            EXPECT_LE(q.z(), 1.05 + 1e-4);
            // Beyond the legs' rectangle (|x| <= 0.15 + r, |y| <= 0.55 + r): the top juts out.
            if (std::abs(local.x()) > 0.19 || std::abs(local.y()) > 0.59) ++jutting_hits;
        } else {
            ++leg_hits;
            const double to_leg = std::min({(local - Eigen::Vector2d(0.15, 0.55)).norm(),
                                            (local - Eigen::Vector2d(-0.15, 0.55)).norm(),
                                            (local - Eigen::Vector2d(0.15, -0.55)).norm(),
                                            (local - Eigen::Vector2d(-0.15, -0.55)).norm()});
            EXPECT_NEAR(to_leg, 0.03, 1e-3) << q.transpose();
        }
    }
    EXPECT_GT(top_hits, 20);
    EXPECT_GT(leg_hits, 20);
    EXPECT_GT(jutting_hits, 10);
}

TEST(LaserSimulator, GridCountsOrderAndStampsForEveryResolution) {
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]"));
    for (const int points : {181, 361, 721}) {
        for (const int slices : {128, 256}) {
            LaserSimConfig config;
            config.geometry.points_per_slice = points;
            config.geometry.slices = slices;
            const auto sim = MakeSimulator(world, config);
            const SimulatedScan s = sim->Simulate(world.robot_start, {1.0, 2.0, 0.3}, 7, 100.0);
            ASSERT_TRUE(geometry::Validate(s.scan).empty());
            EXPECT_EQ(s.scan.CellCount(), static_cast<std::size_t>(points * slices));
            EXPECT_EQ(s.object_index.size(), s.scan.CellCount());
            EXPECT_EQ(s.scan.sequence, 7u);
            EXPECT_DOUBLE_EQ(s.scan.T_odom_robot.x_m, 1.0);
            EXPECT_DOUBLE_EQ(s.scan.T_odom_robot.yaw_rad, 0.3);
            const double slice_time = 0.013 * (points - 1) / 180.0;
            EXPECT_NEAR(s.scan.stamp_end_s - s.scan.stamp_start_s, slices * slice_time + 0.072,
                        1e-9);
            EXPECT_DOUBLE_EQ(s.scan.stamp_start_s, 100.0);
            // Slice-major order: within a slice azimuth grows from the right (-90) to the left
            // (+90); slices go from looking down to looking up.
            const int mid = slices / 2;
            double last_azimuth = -10.0;
            for (int p = 0; p < points; p += points / 12) {
                const Eigen::Vector3d q =
                    geometry::CellPointInRobot(s.scan, mid, p) -
                    geometry::RayOriginInRobot(s.scan.geometry, s.scan.slice_pitch_rad[mid]);
                const double azimuth = std::atan2(q.y(), q.x());
                EXPECT_NEAR(azimuth, geometry::RayAzimuthRad(s.scan.geometry, p), 1e-4);
                EXPECT_GT(azimuth, last_azimuth);
                last_azimuth = azimuth;
            }
            EXPECT_LT(s.scan.slice_pitch_rad.front(), s.scan.slice_pitch_rad.back());
        }
    }
    LaserSimConfig paper;
    EXPECT_NEAR(AcquisitionTimeS(paper), 3.4, 1e-12);
}

TEST(LaserSimulator, OpenSkyIsInvalid) {
    std::string yaml = BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]");
    yaml.erase(yaml.find("ceiling: 3.000000\n"), 18);
    const world::World world = LoadWorld(yaml);
    ASSERT_FALSE(world.ceiling_m.has_value());
    const auto sim = MakeSimulator(world, LaserSimConfig{});
    const SimulatedScan s = sim->Simulate(world.robot_start, {}, 0, 0.0);
    int upward_invalid = 0;
    for (int slice = 0; slice < s.scan.geometry.slices; ++slice) {
        for (int p = 0; p < s.scan.geometry.points_per_slice; ++p) {
            const std::size_t i = s.scan.Index(slice, p);
            const Eigen::Vector3d d = geometry::RayDirectionInRobot(
                s.scan.slice_pitch_rad[slice], geometry::RayAzimuthRad(s.scan.geometry, p));
            // Steeper than 44 deg, a ray from 0.85 m clears the 3 m walls >= 2.9 m away.
            if (d.z() > 0.7) {
                EXPECT_FALSE(s.scan.valid[i]);
                EXPECT_EQ(s.object_index[i], -1);
                ++upward_invalid;
            }
            if (!s.scan.valid[i]) {
                EXPECT_EQ(s.object_index[i], -1);
            }
        }
    }
    EXPECT_GT(upward_invalid, 100);
}

TEST(LaserSimulator, ReturnsBeyondMaxRangeAreInvalid) {
    const world::World world = LoadWorld(BoxRoom(60.0, 6.0, 3.0, "[3, 3, 0]"));
    LaserSimConfig config;
    config.geometry.max_range_m = 20.0;
    const auto sim = MakeSimulator(world, config);
    const SimulatedScan s = sim->Simulate(world.robot_start, {}, 0, 0.0);
    int far = 0;
    for (std::size_t i = 0; i < s.scan.CellCount(); ++i) {
        const float r = s.true_range_m[i];
        if (r > 20.0F + 0.05F) {
            EXPECT_FALSE(s.scan.valid[i]) << r;
            ++far;
        } else if (r < 20.0F - 0.05F) {
            EXPECT_TRUE(s.scan.valid[i]) << r;
        }
        if (s.scan.valid[i]) {
            EXPECT_LE(s.scan.range_m[i], 20.0F);
        }
    }
    EXPECT_GT(far, 100);
}

TEST(LaserSimulator, ReturnsCloserThanMinRangeAreInvalid) {
    const world::World world =
        LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]",
                          "  - box: {center: [4.5, 3.0, 0.85], size: [0.1, 0.6, 0.3]}\n"));
    LaserSimConfig config;
    config.geometry.min_range_m = 0.5;
    const auto sim = MakeSimulator(world, config);
    const SimulatedScan s = sim->Simulate(world.robot_start, {}, 0, 0.0);
    int near = 0;
    for (std::size_t i = 0; i < s.scan.CellCount(); ++i) {
        const float r = s.true_range_m[i];
        if (r < 0.5F - 0.05F) {
            EXPECT_FALSE(s.scan.valid[i]) << r;
            EXPECT_EQ(s.object_index[i], 1);  // the box blocks the ray: no return from behind it
            ++near;
        } else if (r > 0.5F + 0.05F) {
            EXPECT_TRUE(s.scan.valid[i]) << r;
        }
    }
    EXPECT_GT(near, 20);
}

TEST(LaserSimulator, SameSeedSameScanForAnyThreadCount) {
    const world::World world =
        LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]",
                          "  - cylinder: {center: [6, 4], radius: 0.3, bottom: 0, top: 3}\n"));
    LaserSimConfig config;
    config.seed = 1234;
    config.threads = 1;
    const SimulatedScan reference =
        MakeSimulator(world, config)->Simulate({2.5, 2.2, 0.4}, {}, 3, 0.0);
    const auto same = [&](const SimulatedScan& s) {
        return std::memcmp(s.scan.range_m.data(), reference.scan.range_m.data(),
                           s.scan.range_m.size() * 4) == 0 &&
               std::memcmp(s.scan.reflectance.data(), reference.scan.reflectance.data(),
                           s.scan.reflectance.size() * 4) == 0 &&
               s.scan.valid == reference.scan.valid && s.object_index == reference.object_index;
    };
    for (const int threads : {1, 2, 3, 0}) {
        config.threads = threads;
        EXPECT_TRUE(same(MakeSimulator(world, config)->Simulate({2.5, 2.2, 0.4}, {}, 3, 0.0)))
            << threads;
    }
    config.seed = 1235;
    EXPECT_FALSE(same(MakeSimulator(world, config)->Simulate({2.5, 2.2, 0.4}, {}, 3, 0.0)));
    config.seed = 1234;
    EXPECT_FALSE(same(MakeSimulator(world, config)->Simulate({2.5, 2.2, 0.4}, {}, 4, 0.0)));
}

TEST(LaserSimulator, RangeNoiseIsGaussianWithTheConfiguredSigma) {
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]"));
    LaserSimConfig config;
    config.range_noise_sigma_m = 0.02;
    const SimulatedScan s = MakeSimulator(world, config)->Simulate(world.robot_start, {}, 0, 0.0);
    double sum = 0.0, sum_sq = 0.0, within_1sigma = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.scan.CellCount(); ++i) {
        if (!s.scan.valid[i]) continue;
        const double e = s.scan.range_m[i] - s.true_range_m[i];
        sum += e;
        sum_sq += e * e;
        within_1sigma += std::abs(e) <= 0.02 ? 1.0 : 0.0;
        ++n;
    }
    const double mean = sum / static_cast<double>(n);
    const double sigma = std::sqrt(sum_sq / static_cast<double>(n) - mean * mean);
    EXPECT_NEAR(mean, 0.0, 5.0 * 0.02 / std::sqrt(static_cast<double>(n)));
    EXPECT_NEAR(sigma, 0.02, 0.02 * 0.02);
    EXPECT_NEAR(within_1sigma / static_cast<double>(n), 0.6827, 0.01);
}

TEST(LaserSimulator, ReflectanceFollowsObjectIncidenceAndDistance) {
    std::string yaml = BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]");
    yaml.replace(yaml.find("name: walls}"), 12, "name: walls, reflectance: 0.8}");
    const world::World world = LoadWorld(yaml);
    LaserSimConfig config;
    config.reflectance_noise_sigma = 0.0;
    config.range_noise_sigma_m = 0.0;
    const SimulatedScan s = MakeSimulator(world, config)->Simulate(world.robot_start, {}, 0, 0.0);
    // The middle ray of the horizontal slice meets the east wall (x = 7.9) head on.
    const int slices = s.scan.geometry.slices;
    int best_slice = 0;
    for (int k = 0; k < slices; ++k) {
        if (std::abs(s.scan.slice_pitch_rad[k]) < std::abs(s.scan.slice_pitch_rad[best_slice]))
            best_slice = k;
    }
    const std::size_t head_on = s.scan.Index(best_slice, 90);
    const float r = s.scan.range_m[head_on];
    const double cos_inc = std::cos(s.scan.slice_pitch_rad[best_slice]);
    EXPECT_NEAR(s.scan.reflectance[head_on], 0.8 * cos_inc / (1.0 + r * r / (15.0 * 15.0)), 1e-4);
    // Grazier rays on the same wall return less.
    const std::size_t oblique = s.scan.Index(best_slice, 90 + 25);
    EXPECT_EQ(s.object_index[oblique], s.object_index[head_on]);
    EXPECT_LT(s.scan.reflectance[oblique], s.scan.reflectance[head_on]);
    for (std::size_t i = 0; i < s.scan.CellCount(); ++i) {
        EXPECT_GE(s.scan.reflectance[i], 0.0F);
        EXPECT_LE(s.scan.reflectance[i], 1.0F);
    }
}

TEST(LaserSimulator, ScansEveryShippedWorldFromItsStart) {
    for (const char* name : {"castle_hall", "small_room", "office_floor", "cluttered_hall"}) {
        const auto loaded = world::LoadWorldFile(ariadne::test::SourceDir() / "deploy/worlds" /
                                                 (std::string(name) + ".yaml"));
        ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
        const world::World& world = *loaded.world;
        const SimulatedScan s =
            MakeSimulator(world, LaserSimConfig{})->Simulate(world.robot_start, {}, 0, 0.0);
        const auto [lo, hi] = world::PlanarExtent(world);
        const auto points = WorldPoints(s);
        EXPECT_GT(static_cast<double>(points.size()),
                  0.95 * static_cast<double>(s.scan.CellCount()))
            << name;
        for (const auto& [cell, q] : points) {
            ASSERT_GE(s.object_index[cell], 0);
            EXPECT_TRUE(q.x() > lo.x() - 0.06 && q.x() < hi.x() + 0.06 && q.y() > lo.y() - 0.06 &&
                        q.y() < hi.y() + 0.06 && q.z() > -0.06 && q.z() < *world.ceiling_m + 0.06)
                << name << ": " << q.transpose();
        }
    }
}

TEST(LaserSimulator, RefusesAnInvalidConfig) {
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[4, 3, 0]"));
    LaserSimConfig config;
    config.range_noise_sigma_m = -1.0;
    config.geometry.pitch_min_deg = 70.0;
    const auto created = LaserSimulator::Create(world, config);
    EXPECT_EQ(created.simulator, nullptr);
    ASSERT_EQ(created.errors.size(), 2u);
}

}  // namespace
}  // namespace ariadne::laser_sim
