// Object segmentation on simulated scans (common/laser_sim, Embree, 1 cm range noise) of the
// shipped worlds (deploy/worlds) from seeded random robot poses. The simulator labels every
// cell with the world object its ray hit, so the ground truth is exact: every object that
// overlaps the robot's height (0..0.9 m) and lies within 8 m of the scanner has >= 98 % of its
// returns and of its dense visible samples (4x finer rays, grazing >= 5 deg) inside boxes; no
// box is mostly wall, floor or ceiling; boxes stay close to the objects they hold (no corner
// more than 1.2 m off, at most 4 times their resolution footprint); a table's box covers the
// full footprint of its top from the floor up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "common/scan_processing/SimulatedWorldEvaluation.hpp"
#include "geometry/Angles.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "scan_processing/ScanProcessor.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::scan_processing::test {
namespace {

constexpr double kRobotHeightM = 0.9;
constexpr double kCoverageRangeM = 8.0;
constexpr int kDenseFactor = 4;
// Objects the scan saw with fewer returns cannot be told from noise (segmentation drops clusters
// of fewer than min_object_points = 5 returns as clutter); they are reported, not required.
constexpr int kMinReturns = 10;
// Box size bounds. In absolute terms, as for the synthetic scenes: a box reaches at most
// max_shadow_extension_m (1 m) behind a top seen at grazing incidence and max_edge_extension_m
// (0.5 m) beside an edge into unobserved space, plus a ray spacing and the margin.
constexpr double kMaxExcessM = 1.2;
// Relative to the object: not to its true footprint (a box cannot be narrower than the object
// plus the margins plus the unobserved gap to the neighbouring ray on each side: 0.17 m a side
// at 9.5 m with 1 deg rays: seen at 45 deg, a ratio of 2.8 for a 0.4 m box and 7.7 for a
// 1.5 x 0.05 m sign before anything else), but to its resolution footprint
// (ResolutionFootprintArea): the smallest box this scan's ray spacing at the object's range can
// justify. What a box may hold beyond that is what the scan cannot rule out further off (a line's
// extension or the wedge up to a farther hit, <= 0.5 m a side; the shadow behind a top, <= 1 m on
// the far side) and the least-area rectangle of an object seen obliquely. The bound: on average
// (geometric mean) no side of a box is more than twice as long as the resolution justifies, a ratio
// of 2 x 2 = 4.
constexpr double kMaxResolutionRatio = 4.0;

struct Case {
    std::string world;
    int pose_index = 0;  ///< 0: the world's start pose; k > 0: k-th seeded random pose
    int points_per_slice = 181;
};

const world::World& LoadShipped(const std::string& name) {
    static std::map<std::string, world::World> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        const auto file = ariadne::test::SourceDir() / "deploy" / "worlds" / (name + ".yaml");
        world::WorldLoadResult loaded = world::LoadWorldFile(file);
        EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
        if (!loaded.ok()) std::abort();
        it = cache.emplace(name, std::move(*loaded.world)).first;
    }
    return it->second;
}

// The start pose, or the k-th of a seeded sequence of random poses where the robot fits.
geometry::Pose2 PoseOf(const world::World& world, int k) {
    if (k == 0) return world.robot_start;
    const auto [lo, hi] = world::PlanarExtent(world);
    std::mt19937_64 rng(20031u);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()),
        uyaw(-M_PI, M_PI);
    int found = 0;
    for (int trial = 0; trial < 100000; ++trial) {
        const geometry::Pose2 pose{ux(rng), uy(rng), uyaw(rng)};
        if (world::CheckRobotStart(world, pose).empty() && ++found == k) return pose;
    }
    ADD_FAILURE() << "no free pose " << k << " in " << world.name;
    return world.robot_start;
}

std::string Describe(const Case& c, const geometry::Pose2& pose) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s pose %d (%.2f, %.2f, %.0f deg), %d x 256", c.world.c_str(),
                  c.pose_index, pose.x_m, pose.y_m, geometry::RadToDeg(pose.yaw_rad),
                  c.points_per_slice);
    return buf;
}

// Measured numbers over every case, printed once at the end for the report.
struct Totals {
    double min_scan = 1.0, min_dense = 1.0, min_top_columns = 1.0;
    std::vector<double> ratios, resolution_ratios, excess;
    int required = 0, tables = 0, boxes = 0;
};
Totals totals;

class SegmentationOnSimulatedWorlds : public ::testing::TestWithParam<Case> {
  public:
    static void TearDownTestSuite() {
        if (totals.ratios.empty()) return;
        std::sort(totals.ratios.begin(), totals.ratios.end());
        std::sort(totals.resolution_ratios.begin(), totals.resolution_ratios.end());
        std::sort(totals.excess.begin(), totals.excess.end());
        std::printf(
            "[ totals   ] %d required objects (%d tables): returns covered >= %.2f %%, dense "
            "samples covered >= %.2f %%, table-top columns >= %.2f %%\n",
            totals.required, totals.tables, 100.0 * totals.min_scan, 100.0 * totals.min_dense,
            100.0 * totals.min_top_columns);
        std::printf(
            "[ totals   ] %d boxes: area ratio median %.2f max %.2f; to the resolution footprint "
            "median %.2f max %.2f; excess median %.2f m max %.2f m\n",
            totals.boxes, totals.ratios[totals.ratios.size() / 2], totals.ratios.back(),
            totals.resolution_ratios[totals.resolution_ratios.size() / 2],
            totals.resolution_ratios.back(), totals.excess[totals.excess.size() / 2],
            totals.excess.back());
    }
};

void CheckObjects(const world::World& world, const WorldEvaluation& eval,
                  const std::string& where) {
    for (const WorldObjectCoverage& o : eval.objects) {
        const auto& bb = world.objects[static_cast<std::size_t>(o.index)].bounding_box;
        const bool required = o.scan_returns >= kMinReturns && o.nearest_m <= kCoverageRangeM &&
                              bb.z_min_m < kRobotHeightM;
        if (o.dense_samples == 0) continue;
        const bool table = o.kind == world::ObjectKind::kTable;
        std::printf(
            "[ object   ] %-18s returns %5d covered %6.2f %%  dense %6d covered %6.2f %%  nearest "
            "%5.2f m  resolution %5.2f m^2 at %5.2f m%s%s\n",
            o.name.c_str(), o.scan_returns, 100.0 * o.ScanFraction(), o.dense_samples,
            100.0 * o.DenseFraction(), o.nearest_m, o.resolution_area_m2, o.resolution_range_m,
            required ? "" : "  (not required)",
            table ? (o.footprint_in_one_box ? "  top in one box" : "  top NOT in one box") : "");
        if (table) {
            std::printf("[ top      ] %-18s %d top samples, columns covered %6.2f %%, corners %s\n",
                        o.name.c_str(), o.top_samples, 100.0 * o.TopColumnFraction(),
                        o.top_fully_visible ? "all seen" : "not all seen");
        }
        if (!required) continue;
        ++totals.required;
        totals.min_scan = std::min(totals.min_scan, o.ScanFraction());
        totals.min_dense = std::min(totals.min_dense, o.DenseFraction());
        EXPECT_GE(o.ScanFraction(), 0.98) << o.name << " returns in " << where;
        EXPECT_GE(o.DenseFraction(), 0.98) << o.name << " dense samples in " << where;
        if (table) {
            // What the scan saw of the top stands on the floor in one box; where all four
            // corners of the top were seen, its whole footprint does.
            ++totals.tables;
            totals.min_top_columns = std::min(totals.min_top_columns, o.TopColumnFraction());
            EXPECT_GE(o.TopColumnFraction(), 0.98) << o.name << " top columns in " << where;
            if (o.top_fully_visible) {
                EXPECT_TRUE(o.footprint_in_one_box) << o.name << " top not in one box in " << where;
            }
        }
    }
}

void CheckBoxes(const world::World& world, const WorldEvaluation& eval,
                const ScanProcessingResult& result, const std::string& where) {
    for (std::size_t b = 0; b < eval.boxes.size(); ++b) {
        const WorldBoxVerdict& v = eval.boxes[b];
        const auto& box = result.objects[b].box;
        const std::string name =
            v.majority_object >= 0
                ? world.objects[static_cast<std::size_t>(v.majority_object)].name
                : "nothing";
        std::printf(
            "[ box      ] %2zu %-18s structure %5.1f %%  objects %zu  area ratio %5.2f  to "
            "resolution %4.2f  excess %.2f m  %.2f x %.2f m, z %.2f..%.2f\n",
            b, name.c_str(), 100.0 * v.structure_fraction, v.objects.size(), v.area_ratio,
            v.resolution_ratio, v.excess_m, 2 * box.half_extent.x(), 2 * box.half_extent.y(),
            box.z_min_m, box.z_max_m);
        EXPECT_FALSE(v.majority_is_structure) << "box " << b << " is mostly " << name << " in "
                                              << where;
        EXPECT_LE(v.structure_fraction, 0.2) << "box " << b << " in " << where;
        if (v.majority_is_structure || v.objects.empty()) continue;
        ++totals.boxes;
        totals.ratios.push_back(v.area_ratio);
        totals.resolution_ratios.push_back(v.resolution_ratio);
        totals.excess.push_back(v.excess_m);
        EXPECT_LE(v.excess_m, kMaxExcessM) << "box " << b << " (" << name << ") in " << where;
        EXPECT_LE(v.resolution_ratio, kMaxResolutionRatio)
            << "box " << b << " (" << name << ") in " << where;
    }
}

TEST_P(SegmentationOnSimulatedWorlds, CoversObjectsWithoutWallsAndTightBoxes) {
    const Case& c = GetParam();
    const world::World& world = LoadShipped(c.world);
    laser_sim::LaserSimConfig config;
    config.geometry.points_per_slice = c.points_per_slice;
    config.seed = 7u + static_cast<std::uint64_t>(c.pose_index);
    auto created = laser_sim::LaserSimulator::Create(world, config);
    ASSERT_TRUE(created.simulator) << created.errors.front();
    const geometry::Pose2 pose = PoseOf(world, c.pose_index);
    const std::string where = Describe(c, pose);
    const laser_sim::SimulatedScan sim = created.simulator->Simulate(pose, pose, 0u, 0.0);
    const ScanProcessingResult result = ProcessScan(sim.scan, ScanProcessingConfig{});
    ASSERT_TRUE(result.ok) << result.errors.front();
    ASSERT_TRUE(result.floor.found) << result.floor.note;
    EXPECT_LT(result.floor.tilt_deg, 0.2);
    EXPECT_NEAR(result.floor.height_at_origin_m, 0.0, 0.01);
    std::printf("[ scene    ] %s: %zu boxes, %zu surfaces, %zu lines\n", where.c_str(),
                result.objects.size(), result.surfaces.size(), result.lines.size());
    const WorldEvaluation eval = EvaluateWorld(world, *created.simulator, sim, result, kDenseFactor,
                                               ScanProcessingConfig{}.segmentation.box_margin_m);
    CheckObjects(world, eval, where);
    CheckBoxes(world, eval, result, where);
}

// A 1.0 x 0.4 m footprint seen face-on straight ahead 10 m away by a level scanner with 1 deg
// rays: its 1 m side widens by two margins and the gap to the neighbouring ray on each side
// (10 m * 1 deg = 0.175 m), its depth only by the margins (both neighbouring rays run nearly
// along it: 10 m * (1 - cos 1 deg) = 1.5 mm, within the 1 cm^2 tolerance); turned by 90 deg,
// its 0.4 m side faces the scanner and widens instead.
TEST(ResolutionFootprint, GrowsByTheMarginAndTheGapToTheNeighbouringRay) {
    geometry::ScannerGeometry g;  // 181 rays over 180 deg
    geometry::OrientedBox face_on;
    face_on.center_xy = {10.0, 0.0};
    face_on.half_extent = {0.2, 0.5};  // 0.4 m deep along the ray, 1 m wide across it
    const double gap = 10.0 * geometry::DegToRad(1.0), margin = 0.02;
    const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
    EXPECT_NEAR(ResolutionFootprintArea(face_on, g, level, 0.0, 0.0, 10.0, margin),
                (0.4 + 2 * margin) * (1.0 + 2 * (margin + gap)), 0.01);
    geometry::OrientedBox turned = face_on;
    turned.yaw_rad = M_PI / 2;
    EXPECT_NEAR(ResolutionFootprintArea(turned, g, level, 0.0, 0.0, 10.0, margin),
                (1.0 + 2 * margin) * (0.4 + 2 * (margin + gap)), 0.01);
    // Half the range, half the gap.
    EXPECT_NEAR(ResolutionFootprintArea(face_on, g, level, 0.0, 0.0, 5.0, margin),
                (0.4 + 2 * margin) * (1.0 + 2 * (margin + gap / 2)), 0.01);
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
    return info.param.world + "_pose" + std::to_string(info.param.pose_index) + "_" +
           std::to_string(info.param.points_per_slice);
}

// Poses: each world's start pose (0) and the first seeded random poses where the robot fits.
// These views failed once and were fixed (the segmentation rule or the test bound named):
// shelf_w beside the robot taken for a wall by rule 4 (cluttered_hall 2, 3), low_box climbed by
// the floor growth (cluttered_hall 4) and missing a corner (cluttered_hall 0), counter_n split at
// grazing incidence (cluttered_hall 1), wall strips seen through openings between occluders
// (cluttered_hall 2, castle_hall 0), standing tables' top corners beside a leg (castle_hall 0,
// 2), wall strips far away linked to an object across a depth jump (castle_hall 0, 1: split off
// as the cluster's dominant vertical plane), the area ratio of objects small or thin for their
// range (hanging_sign 9.9-13, box_small_2 7.8, box_small_1 6.5, chair_2_back 6.0 times their
// true footprint; cluttered_hall 0, 1, 2, castle_hall 2: the bound is now on the ratio to the
// resolution footprint, 1.1-2.6 for them), table_1 at 7.8 m whose top and far leg stayed apart
// (cluttered_hall 0: 24 returns, the top's near edge seen by slice 125 only, rays 54-59, the
// far leg by ray 61 at 9.1 m; slices 125 and 126, 6.6 cm apart there, pass just under and just
// over its 4 cm top, so its shadow is open beyond the 1 m cap, and the open shadow along ray 60
// beside it reaches the leg: joined as what holds the top up), the jamb of the salon door in
// hall_north_wall 23 m to the side, all the scan saw of that wall (castle_hall 4: 1166 returns,
// 0.4 m deep, which one view cannot tell from the facet of a 0.4 m square pillar: objects are
// now segmented up to max_object_range_m = 15 m only, and a closer scan sees the wall's face),
// and a spot of the salon's east wall 28 m away seen through that door (castle_hall 4: on the
// plane of the hall's east wall beyond its seen extent, taken as that wall). All thirteen views
// pass; none is kept disabled.
INSTANTIATE_TEST_SUITE_P(ShippedWorlds, SegmentationOnSimulatedWorlds,
                         ::testing::Values(Case{"castle_hall", 0}, Case{"castle_hall", 1},
                                           Case{"castle_hall", 2}, Case{"castle_hall", 3},
                                           Case{"castle_hall", 4, 721}, Case{"small_room", 0},
                                           Case{"small_room", 1}, Case{"small_room", 2},
                                           Case{"cluttered_hall", 0}, Case{"cluttered_hall", 1},
                                           Case{"cluttered_hall", 2}, Case{"cluttered_hall", 3},
                                           Case{"cluttered_hall", 4, 721}),
                         CaseName);

}  // namespace
}  // namespace ariadne::scan_processing::test
