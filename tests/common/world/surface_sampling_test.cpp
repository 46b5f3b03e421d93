#include <gtest/gtest.h>

#include "WorldTestUtil.hpp"
#include "world/CollisionChecker.hpp"
#include "world/SurfaceSampling.hpp"

namespace ariadne::world {
namespace {

using test::Load;
using test::RoomHeader;

World LoadOk(const std::string& yaml) {
    const WorldLoadResult r = Load(yaml);
    EXPECT_TRUE(r.ok()) << r.ErrorText();
    return r.ok() ? *r.world : World{};
}

TEST(SurfaceSampling, CoversExposedFacesUniformly) {
    const World w = LoadOk(RoomHeader());
    SurfaceSamplingConfig c;
    c.spacing_m = 0.1;
    const SurfaceSamples s = SampleSurfaces(w, c);
    ASSERT_TRUE(s.error.empty());
    // Floor and ceiling inside (wall tops meet the ceiling, bottoms the floor: hidden), the
    // walls' inner and outer faces.
    const double inner = 9.8 * 7.8, perimeter_in = 2 * (9.8 + 7.8),
                 perimeter_out = 2 * (10.2 + 8.2);
    const double area = 2 * inner + (perimeter_in + perimeter_out) * 3.0;
    EXPECT_NEAR(static_cast<double>(s.size()), area / 0.01, 0.02 * area / 0.01);
    std::size_t floor = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_NEAR(s.normals[i].norm(), 1.0, 1e-9);
        const Eigen::Vector3d& p = s.points[i];
        if (s.object_index[i] == w.floor_index) {
            ++floor;
            EXPECT_EQ(p.z(), 0.0);
            EXPECT_GE(p.x(), 0.1 - 1e-9);  // not under the walls
            EXPECT_LE(p.x(), 9.9 + 1e-9);
        } else if (s.object_index[i] == 0) {
            // On a wall face: inner or outer, never a hidden joint.
            const double d =
                std::min({std::abs(p.x() - 0.1), std::abs(p.x() - 9.9), std::abs(p.x() + 0.1),
                          std::abs(p.x() - 10.1), std::abs(p.y() - 0.1), std::abs(p.y() - 7.9),
                          std::abs(p.y() + 0.1), std::abs(p.y() - 8.1)});
            EXPECT_LT(d, 1e-9) << p.transpose();
            EXPECT_LT(std::abs(s.normals[i].z()), 1e-12);
        }
    }
    EXPECT_NEAR(static_cast<double>(floor), inner / 0.01, 0.03 * inner / 0.01);
}

TEST(SurfaceSampling, NormalsPointIntoFreeSpaceAndHiddenCapsAreDropped) {
    const World w = LoadOk(RoomHeader(
        "  - table: {center: [5, 4], size: [1.6, 0.8], height: 1.05, top_thickness: 0.04,\n"
        "            leg_radius: 0.03, leg_inset: 0.25, yaw: 0}\n"
        "  - box: {center: [2, 6, 0.5], size: [1, 1, 1]}\n"));
    SurfaceSamplingConfig c;
    c.spacing_m = 0.03;
    const SurfaceSamples s = SampleSurfaces(w, c);
    const CollisionChecker checker(w);
    int table_top_upper = 0, table_top_lower = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Eigen::Vector3d ahead = s.points[i] + 0.005 * s.normals[i];
        EXPECT_EQ(checker.SolidAt(ahead), -1) << s.points[i].transpose();
        if (s.object_index[i] == 1) {
            EXPECT_FALSE(std::abs(s.points[i].z() - 1.01) < 1e-9 && s.normals[i].z() > 0.5)
                << "leg end under the top";
            table_top_upper += std::abs(s.points[i].z() - 1.05) < 1e-9 ? 1 : 0;
            table_top_lower += std::abs(s.points[i].z() - 1.01) < 1e-9 ? 1 : 0;
        }
        EXPECT_TRUE(s.object_index[i] != 2 ||
                    s.points[i].z() > 0.0);  // box bottom stands on the floor
    }
    EXPECT_NEAR(table_top_upper, 1.28 / 0.0009, 0.05 * 1.28 / 0.0009);
    // The underside minus the four legs' ends.
    EXPECT_NEAR(table_top_lower, 1.28 / 0.0009, 0.05 * 1.28 / 0.0009);
}

TEST(SurfaceSampling, SameSeedSameSamples) {
    const World w = LoadOk(RoomHeader());
    SurfaceSamplingConfig c;
    c.spacing_m = 0.2;
    const SurfaceSamples a = SampleSurfaces(w, c);
    const SurfaceSamples b = SampleSurfaces(w, c);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.points, b.points);
    c.seed = 2;
    EXPECT_NE(SampleSurfaces(w, c).points, a.points);
}

TEST(SurfaceSampling, RefusesTooManySamples) {
    const World w = LoadOk(RoomHeader());
    SurfaceSamplingConfig c;
    c.spacing_m = 0.001;
    c.max_samples = 1000000;
    const SurfaceSamples s = SampleSurfaces(w, c);
    EXPECT_EQ(s.size(), 0u);
    EXPECT_NE(s.error.find("exceed max_samples"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::world
