#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "conversions/ScanConversions.hpp"

namespace ariadne::conversions {
namespace {

geometry::Scan3D RandomScan(int points, int slices, std::uint32_t seed, bool with_points) {
    geometry::ScannerGeometry g;
    g.points_per_slice = points;
    g.slices = slices;
    g.mount_x_m = 0.123;
    g.optical_offset_z_m = 0.061;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> range(0.1f, 32.0f), unit(0.0f, 1.0f);
    scan.sequence = seed;
    scan.stamp_start_s = 12.25;
    scan.stamp_end_s = 15.65;
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        scan.valid[i] = unit(rng) < 0.8f ? 1 : 0;
        scan.range_m[i] = scan.valid[i] ? range(rng) : std::nanf("");  // invalid cells may hold NaN
        scan.reflectance[i] = unit(rng);
    }
    for (auto& pitch : scan.slice_pitch_rad) pitch += 1e-4 * unit(rng);
    scan.T_odom_robot = {1.5, -2.25, 0.75};
    if (with_points) {
        scan.cell_points_robot.resize(scan.CellCount());
        for (auto& p : scan.cell_points_robot) p = {range(rng), -range(rng), unit(rng)};
    }
    return scan;
}

void ExpectSame(const geometry::Scan3D& a, const geometry::Scan3D& b) {
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.stamp_start_s, b.stamp_start_s);
    EXPECT_EQ(a.stamp_end_s, b.stamp_end_s);
    EXPECT_EQ(a.geometry.points_per_slice, b.geometry.points_per_slice);
    EXPECT_EQ(a.geometry.slices, b.geometry.slices);
    EXPECT_EQ(a.geometry.mount_x_m, b.geometry.mount_x_m);
    EXPECT_EQ(a.geometry.optical_offset_z_m, b.geometry.optical_offset_z_m);
    EXPECT_EQ(a.geometry.max_range_m, b.geometry.max_range_m);
    EXPECT_EQ(a.slice_pitch_rad, b.slice_pitch_rad);
    ASSERT_EQ(a.range_m.size(), b.range_m.size());
    for (std::size_t i = 0; i < a.range_m.size(); ++i) {
        // Bitwise: NaN in invalid cells survives too.
        EXPECT_EQ(std::memcmp(&a.range_m[i], &b.range_m[i], sizeof(float)), 0) << i;
    }
    EXPECT_EQ(a.reflectance, b.reflectance);
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.cell_points_robot, b.cell_points_robot);
    EXPECT_EQ(a.T_odom_robot.x_m, b.T_odom_robot.x_m);
    EXPECT_EQ(a.T_odom_robot.y_m, b.T_odom_robot.y_m);
    EXPECT_EQ(a.T_odom_robot.yaw_rad, b.T_odom_robot.yaw_rad);
}

TEST(ScanConversions, RoundTripIsExactForEveryResolution) {
    for (int points : {181, 361, 721}) {
        for (int slices : {128, 256}) {
            ScanMessage m{
                RandomScan(points, slices, static_cast<std::uint32_t>(points + slices), false), 42,
                "ariadne/scanner"};
            const auto back = FromIdl(ToIdl(m));
            ASSERT_TRUE(back.ok()) << back.error;
            EXPECT_EQ(back.value->request_id, 42u);
            EXPECT_EQ(back.value->sensor_id, "ariadne/scanner");
            ExpectSame(m.scan, back.value->scan);
        }
    }
}

TEST(ScanConversions, RoundTripKeepsExplicitCellPoints) {
    ScanMessage m{RandomScan(181, 128, 3, true), 0, "uos"};
    const idl::Scan3D wire = ToIdl(m);
    EXPECT_EQ(wire.cell_x_m().size(), m.scan.CellCount());
    const auto back = FromIdl(wire);
    ASSERT_TRUE(back.ok()) << back.error;
    ExpectSame(m.scan, back.value->scan);
}

TEST(ScanConversions, GridThatDisagreesWithGeometryIsRejected) {
    idl::Scan3D wire = ToIdl({RandomScan(181, 256, 5, false), 1, "s"});
    wire.reflectance().resize(wire.reflectance().size() - 100);
    const auto decoded = FromIdl(wire);
    ASSERT_FALSE(decoded.ok());
    EXPECT_NE(decoded.error.find("Scan3D 5: "), std::string::npos) << decoded.error;
    EXPECT_NE(decoded.error.find("reflectance has 46236 values for a 256 x 181 grid"),
              std::string::npos)
        << decoded.error;
}

TEST(ScanConversions, NaNInAValidCellIsRejected) {
    idl::Scan3D wire = ToIdl({RandomScan(181, 128, 6, false), 1, "s"});
    for (std::size_t i = 0; i < wire.valid().size(); ++i) {
        if (wire.valid()[i]) {
            wire.range_m()[i] = std::nanf("");
            break;
        }
    }
    const auto decoded = FromIdl(wire);
    ASSERT_FALSE(decoded.ok());
    EXPECT_NE(decoded.error.find("non-finite"), std::string::npos) << decoded.error;
}

TEST(ScanConversions, BadWireFieldsAreRejectedBeforeAllocation) {
    idl::Scan3D wire = ToIdl({RandomScan(181, 128, 8, false), 1, "s"});
    idl::Scan3D huge = wire;
    huge.geometry().points_per_slice(100000);
    huge.geometry().slices(100000);
    EXPECT_NE(FromIdl(huge).error.find("not a plausible grid"), std::string::npos);

    idl::Scan3D flags = wire;
    flags.valid()[3] = 7;
    EXPECT_NE(FromIdl(flags).error.find("only 0 or 1"), std::string::npos);

    idl::Scan3D partial_points = wire;
    partial_points.cell_x_m().assign(wire.range_m().size(), 1.0f);
    EXPECT_NE(FromIdl(partial_points).error.find("all empty or"), std::string::npos);

    idl::Scan3D stamps = wire;
    stamps.stamp_end().sec(1.0);
    EXPECT_NE(FromIdl(stamps).error.find("stamp_end precedes"), std::string::npos);

    idl::Scan3D pose = wire;
    pose.odom_pose().x_m(std::nan(""));
    EXPECT_NE(FromIdl(pose).error.find("odometry pose"), std::string::npos);

    idl::Scan3D geometry = wire;
    geometry.geometry().pitch_min_deg(70.0);
    EXPECT_NE(FromIdl(geometry).error.find("pitch_min_deg"), std::string::npos);
}

TEST(ScanConversions, ScanRequestValidation) {
    idl::ScanRequest r;
    r.request_id(3);
    r.points_per_slice(721);
    r.slices(256);
    EXPECT_TRUE(Validated(r).ok());
    r.points_per_slice(500);
    r.slices(100);
    r.request_id(0);
    const auto d = Validated(r);
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error.find("request_id must not be 0"), std::string::npos);
    EXPECT_NE(d.error.find("points_per_slice 500"), std::string::npos);
    EXPECT_NE(d.error.find("slices 100"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::conversions
