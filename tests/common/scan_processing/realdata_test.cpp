// Scan processing on the real pitched-SICK indoor scans of 3DTK (../shared/data/real-scans/
// 3dtk-dat, README section 1): a corridor with clutter. No ground truth exists; the references
// below are planes fitted independently with Open3D 0.16 RANSAC (segment_plane, 3 cm threshold,
// 3 cm voxels) in the frame x = z3, y = -x3, z = y3 (m, origin at the scanner), n.p + d = 0.
// Their spread against our fits is about 1 deg: the floor of these scans is not quite planar.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/scan_processing/ThreeDtkScan.hpp"
#include "geometry/Angles.hpp"
#include "scan_processing/Export.hpp"
#include "scan_processing/ScanProcessor.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::scan_processing::test {
namespace {

// Where the robot-frame origin is put below the scanner; levelling measures the real floor.
constexpr double kSensorHeightM = 0.35;

struct Plane {
    Eigen::Vector3d n;
    double d;  // n.p + d = 0, scanner-origin frame
};

struct Reference {
    std::string file;
    Plane floor, ceiling, right_wall, left_wall;
};

const Reference kReferences[] = {
    {"scan000.3d",
     {{0.069, 0.022, 0.997}, 0.353},
     {{0.043, 0.019, 0.999}, -2.072},
     {{-0.023, 1.0, -0.015}, 0.965},
     {{-0.018, 1.0, -0.012}, -1.401}},
    {"scan001.3d",
     {{0.057, 0.011, 0.998}, 0.354},
     {{0.037, 0.016, 0.999}, -2.086},
     {{-0.010, 1.0, -0.018}, 0.965},
     {{-0.003, 1.0, -0.007}, -1.415}},
    {"scan002.3d",
     {{0.060, 0.004, 0.998}, 0.363},
     {{0.037, 0.026, 0.999}, -2.062},
     {{-0.011, 1.0, -0.015}, 0.962},
     {{-0.007, 1.0, -0.001}, -1.418}},
};

// Height of a plane above the robot-frame origin (x = y = 0), robot frame.
double HeightAtOrigin(const Plane& p) { return -p.d / p.n.z() + kSensorHeightM; }

// Signed distance of the robot-frame origin's scanner point to a reference wall, and the
// wall group that matches it (normal within max_angle_deg, plane within max_offset_m).
bool HasMatchingWall(const ScanProcessingResult& r, const Plane& ref, double max_angle_deg,
                     double max_offset_m) {
    const Eigen::Vector3d n_ref = ref.n.normalized();
    const double d_ref = ref.d / ref.n.norm();
    const Eigen::Isometry3d T_robot_level = r.floor.T_level_robot.inverse();
    for (const WallGroup& g : r.classification.groups) {
        if (!g.is_wall) continue;
        const Eigen::Vector3d n = T_robot_level.linear() * g.normal;
        // A point of the group's plane in the scanner-origin frame.
        const Eigen::Vector3d p =
            T_robot_level * g.origin_m - Eigen::Vector3d(0, 0, kSensorHeightM);
        const double angle = geometry::RadToDeg(std::acos(std::min(1.0, std::abs(n.dot(n_ref)))));
        if (angle <= max_angle_deg && std::abs(n_ref.dot(p) + d_ref) <= max_offset_m) return true;
    }
    return false;
}

class RealScans : public ::testing::TestWithParam<Reference> {};

TEST_P(RealScans, FindsFloorCeilingWallsAndSaneObjects) {
    ARIADNE_REQUIRE_REAL_SCANS(real_scans);
    const Reference& ref = GetParam();
    const ThreeDtkScan loaded =
        LoadThreeDtkScan(real_scans / "3dtk-dat" / ref.file, kSensorHeightM);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const std::filesystem::path out =
        ::testing::TempDir() + "/scan_processing_realdata_" + ref.file;
    const SegmentReport report = RunSegment(loaded.scan, out);
    ASSERT_TRUE(report.ok) << (report.files.errors.empty() ? "" : report.files.errors.front());
    const ScanProcessingResult& r = report.result;

    // Floor: found, levelled, agreeing with the reference plane.
    ASSERT_TRUE(r.floor.found) << r.floor.note;
    EXPECT_TRUE(r.floor.applied);
    EXPECT_GT(r.floor.support_points, 5000);
    const double floor_angle =
        geometry::RadToDeg(std::acos(r.floor.normal_robot.dot(ref.floor.n.normalized())));
    EXPECT_LT(floor_angle, 1.5) << "floor normal off the reference";
    EXPECT_NEAR(r.floor.height_at_origin_m, HeightAtOrigin(ref.floor), 0.03);
    // Ceiling, measured from the floor at the robot.
    ASSERT_TRUE(r.classification.ceiling_found);
    EXPECT_NEAR(r.classification.ceiling_z_m,
                HeightAtOrigin(ref.ceiling) - HeightAtOrigin(ref.floor), 0.10);
    // Walls: both sides of the corridor.
    EXPECT_TRUE(HasMatchingWall(r, ref.right_wall, 3.0, 0.05)) << "right corridor wall not found";
    EXPECT_TRUE(HasMatchingWall(r, ref.left_wall, 3.0, 0.10)) << "left corridor wall not found";
    if (::testing::Test::HasFailure()) {
        for (const WallGroup& g : r.classification.groups) {
            std::printf("[ group    ] n (%.3f %.3f) offset %.3f m, length %.2f m, z %.2f..%.2f m: %s (%s)\n",
                        g.normal.x(), g.normal.y(), g.offset_m, g.Length(), g.z_min_m, g.z_max_m,
                        g.is_wall ? "wall" : "other", g.reason.c_str());
        }
    }

    // Sanity of everything else.
    const double valid = static_cast<double>(r.stats.valid_returns);
    const auto& s = r.segmentation;
    const double explained = s.explained_by_surfaces + s.floor_band + s.ceiling_band + s.wall_band;
    EXPECT_GT(explained / valid, 0.8) << "floor, ceiling and walls explain too little";
    EXPECT_LT(s.clutter_points / valid, 0.02);
    EXPECT_LE(r.objects.size(), 60u);
    for (const SegmentedObject& o : r.objects) {
        EXPECT_FALSE(geometry::Contains(o.box, Eigen::Vector3d(0.0, 0.0, 0.2)))
            << "a box holds the robot";
        EXPECT_GE(o.box.z_min_m, 0.0);
        EXPECT_LT(o.box.z_max_m, 12.0);
        EXPECT_LT(geometry::FootprintArea(o.box), 10.0);
        EXPECT_GE(o.num_points, ScanProcessingConfig{}.segmentation.min_object_points);
    }
    // The files observers get.
    std::ifstream json_file(out / "segment.json");
    const nlohmann::json json = nlohmann::json::parse(json_file, nullptr, false);
    ASSERT_FALSE(json.is_discarded());
    EXPECT_EQ(json["objects"].size(), r.objects.size());
    EXPECT_EQ(json["surfaces"].size(), r.surfaces.size());
    EXPECT_GT(std::filesystem::file_size(out / "segment.png"), 10000u);
    std::printf(
        "[ realdata ] %s: floor tilt %.2f deg (%.2f off ref), ceiling %.2f m, %d wall groups, %zu "
        "objects, "
        "%.1f %% explained\n",
        ref.file.c_str(), r.floor.tilt_deg, floor_angle, r.classification.ceiling_z_m,
        static_cast<int>(std::count_if(r.classification.groups.begin(),
                                       r.classification.groups.end(),
                                       [](const WallGroup& g) { return g.is_wall; })),
        r.objects.size(), 100.0 * explained / valid);
}

INSTANTIATE_TEST_SUITE_P(ThreeDtk, RealScans, ::testing::ValuesIn(kReferences),
                         [](const ::testing::TestParamInfo<Reference>& info) {
                             return info.param.file.substr(0, 7);
                         });

}  // namespace
}  // namespace ariadne::scan_processing::test
