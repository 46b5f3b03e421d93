#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "SimTestUtil.hpp"
#include "laser_sim/RayCaster.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::laser_sim {
namespace {

using test::BoxRoom;
using test::LoadWorld;

TEST(RayCaster, HitsABoxWithDistanceObjectAndNormal) {
    const world::World world =
        LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]",
                          "  - box: {center: [5, 3, 0.5], size: [1, 1, 1], name: crate}\n"));
    const auto caster = RayCaster::Create(world);
    ASSERT_NE(caster, nullptr);
    const RayHit hit = caster->Cast({2.0, 3.0, 0.5}, {1.0, 0.0, 0.0}, 20.0);
    ASSERT_TRUE(hit.Hit());
    EXPECT_EQ(hit.object_index, world.FindObject("crate"));
    EXPECT_NEAR(hit.distance_m, 2.5, 1e-5);
    EXPECT_NEAR(hit.normal.x(), -1.0, 1e-6);
    // Not normalised on input; max range shorter than the box: a miss.
    EXPECT_FALSE(caster->Cast({2.0, 3.0, 0.5}, {3.0, 0.0, 0.0}, 2.0).Hit());
    // Straight down: the analytic floor; straight up: the ceiling.
    const RayHit floor = caster->Cast({2.0, 2.0, 0.8}, {0.0, 0.0, -1.0}, 20.0);
    EXPECT_EQ(floor.object_index, world.floor_index);
    EXPECT_FLOAT_EQ(floor.distance_m, 0.8F);
    EXPECT_FLOAT_EQ(floor.normal.z(), 1.0F);
    const RayHit ceiling = caster->Cast({2.0, 2.0, 0.8}, {0.0, 0.0, 1.0}, 20.0);
    EXPECT_EQ(ceiling.object_index, world.ceiling_index);
    EXPECT_NEAR(ceiling.distance_m, 2.2F, 1e-6);
    EXPECT_FLOAT_EQ(ceiling.normal.z(), -1.0F);
}

TEST(RayCaster, WindowsOpenOntoTheSkyNotOntoTheCeilingPlane) {
    std::string yaml = BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]");
    yaml.replace(
        yaml.find("name: walls}"), 12,
        "name: walls, openings: [{segment: 0, offset: 3.0, width: 2.0, bottom: 1.0, top: 2.5}]}");
    const world::World world = LoadWorld(yaml);
    const auto caster = RayCaster::Create(world);
    // From (4, 1.5, 0.85) up and south through the window (x 3..5, z 1..2.5 at y = 0).
    const RayHit out = caster->Cast({4.0, 1.5, 0.85}, {0.0, -1.5, 1.0}, 50.0);
    EXPECT_FALSE(out.Hit()) << out.object_index << " at " << out.distance_m;
    // Up and north: the ceiling.
    EXPECT_EQ(caster->Cast({4.0, 1.5, 0.85}, {0.0, 1.5, 1.0}, 50.0).object_index,
              world.ceiling_index);
}

TEST(RayCaster, NormalFacesTheRayFromEitherSide) {
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]"));
    const auto caster = RayCaster::Create(world);
    // From inside the wall slab (between its faces) the inner face's normal points to the origin.
    const RayHit hit = caster->Cast({0.05, 3.0, 1.0}, {1.0, 0.0, 0.0}, 20.0);
    ASSERT_TRUE(hit.Hit());
    EXPECT_NEAR(hit.distance_m, 0.05, 1e-6);
    EXPECT_LT(hit.normal.x(), 0.0F);
}

TEST(RayCaster, NearlyAxisParallelRaysInPacketsDoNotSlipThrough) {
    // Regression: Embree's packet traversal drops the sign of direction components below 1e-18,
    // which made packets of near-horizontal rays miss the walls of a closed room.
    const world::World world = LoadWorld(BoxRoom(8.0, 6.0, 3.0, "[2, 2, 0]"));
    const auto caster = RayCaster::Create(world);
    std::vector<Ray> rays;
    for (int i = 0; i < 64; ++i) {
        const double az = 2.0 * 3.14159265358979 * i / 64.0;
        const float tiny = (i % 2 == 0 ? -1.0F : 1.0F) * 1e-19F * static_cast<float>(i + 1);
        rays.push_back({{2.0F, 2.0F, 0.85F},
                        {static_cast<float>(std::cos(az)), static_cast<float>(std::sin(az)), tiny},
                        30.0F});
    }
    std::vector<RayHit> hits(rays.size());
    caster->CastBatch(rays, hits);
    for (std::size_t i = 0; i < hits.size(); ++i) {
        ASSERT_TRUE(hits[i].Hit()) << i;
        EXPECT_EQ(hits[i].object_index, 0) << i;
    }
}

TEST(RayCaster, BatchAgreesWithSingleRaysForAnyThreadCount) {
    const world::World world = LoadWorld(BoxRoom(
        8.0, 6.0, 3.0, "[2, 2, 0]",
        "  - cylinder: {center: [5, 3], radius: 0.5, bottom: 0, top: 2}\n"
        "  - table: {center: [3, 4.5], size: [1.2, 0.8], height: 0.75, top_thickness: 0.03,\n"
        "            leg_radius: 0.03, leg_inset: 0.1, yaw: 20}\n"));
    const auto caster = RayCaster::Create(world);
    std::mt19937_64 rng(7);
    std::normal_distribution<float> n;
    std::vector<Ray> rays(1000);
    for (auto& r : rays) {
        r.origin = {2.0F, 2.0F, 0.85F};
        r.direction = Eigen::Vector3f(n(rng), n(rng), n(rng)).normalized();
        r.max_range_m = 30.0F;
    }
    std::vector<RayHit> one(rays.size()), many(rays.size());
    caster->CastBatch(rays, one, 1);
    caster->CastBatch(rays, many, 3);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        ASSERT_TRUE(one[i].Hit());  // closed room with ceiling
        EXPECT_EQ(one[i].object_index, many[i].object_index);
        EXPECT_EQ(one[i].distance_m, many[i].distance_m);
        const RayHit single =
            caster->Cast(rays[i].origin.cast<double>(), rays[i].direction.cast<double>(), 30.0);
        EXPECT_EQ(single.object_index, one[i].object_index);
        EXPECT_NEAR(single.distance_m, one[i].distance_m, 1e-4);
        // The hit point lies on the normal's plane side facing the origin.
        EXPECT_LE(one[i].normal.dot(rays[i].direction), 0.0F);
    }
}

TEST(RayCaster, HitsMeshObjects) {
    const auto loaded =
        world::LoadWorldFile(ariadne::test::SourceDir() / "deploy/worlds/cluttered_hall.yaml");
    ASSERT_TRUE(loaded.ok()) << loaded.ErrorText();
    const world::World& world = *loaded.world;
    const auto caster = RayCaster::Create(world);
    // The sculpture: a bumpy sphere of radius 0.45 m (+- 10 %) centred at (10, 7.5, 1.25).
    const RayHit hit = caster->Cast({10.0, 5.0, 1.25}, {0.0, 1.0, 0.0}, 20.0);
    ASSERT_TRUE(hit.Hit());
    EXPECT_EQ(hit.object_index, world.FindObject("sculpture"));
    EXPECT_GT(hit.distance_m, 2.5 - 0.45 * 1.1);
    EXPECT_LT(hit.distance_m, 2.5 - 0.45 * 0.9);
    EXPECT_LT(hit.normal.y(), -0.5F);
    // A chair modelled y-up stands upright: its back (0.46..0.90 m) is hit at 0.7 m, above the
    // seat.
    const RayHit chair = caster->Cast({3.0, 9.5, 0.7}, {0.0, 1.0, 0.0}, 20.0);
    EXPECT_EQ(chair.object_index, world.FindObject("chair_1"));
}

TEST(RayCaster, EmptyWorldWithoutFloorMissesEverything) {
    const world::World world = LoadWorld(
        "format: ariadne-world/1\nname: void\nrobot: {start: [0, 0, 0]}\n"
        "floor: false\nobjects: []\n");
    const auto caster = RayCaster::Create(world);
    ASSERT_NE(caster, nullptr);
    EXPECT_EQ(caster->TriangleCount(), 0u);
    const RayHit hit = caster->Cast({0, 0, 1}, {0, 0, -1}, 100.0);
    EXPECT_FALSE(hit.Hit());
    EXPECT_TRUE(std::isinf(hit.distance_m));
}

}  // namespace
}  // namespace ariadne::laser_sim
