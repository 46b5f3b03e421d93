// Seen free space (mission/SeenFreeSpace.hpp) on analytic scans, and the object regions cut by
// it (ObjectMap::CarveSeenFree).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/Angles.hpp"
#include "geometry/ConvexHull.hpp"
#include "geometry/Polygon2.hpp"
#include "mission/ObjectMap.hpp"
#include "mission/ReturnObstacles.hpp"
#include "mission/SeenFreeSpace.hpp"

namespace ariadne::mission {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

struct Slab {  // an axis-aligned box of the robot frame, m
    Vector3d lo, hi;
};

// Distance along the unit ray o + t d to the box, or infinity.
double HitBox(const Slab& b, const Vector3d& o, const Vector3d& d) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
            if (o[k] < b.lo[k] || o[k] > b.hi[k]) return std::numeric_limits<double>::infinity();
            continue;
        }
        double a = (b.lo[k] - o[k]) / d[k], c = (b.hi[k] - o[k]) / d[k];
        if (a > c) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

// The robot frame's scene: floor, a 2.8 m ceiling, a wall at x = 4, a pillar in front of it
// and a thin plate (a table top without legs) at 0.70-0.73 m to the right.
const Slab kPillar{{2.0, -0.3, 0.0}, {2.4, 0.3, 2.0}};
const Slab kPlate{{2.0, -2.0, 0.70}, {3.0, -1.0, 0.73}};

double Range(const Vector3d& o, const Vector3d& d) {
    double t = std::numeric_limits<double>::infinity();
    if (d.z() < 0) t = std::min(t, -o.z() / d.z());
    if (d.z() > 0) t = std::min(t, (2.8 - o.z()) / d.z());
    if (d.x() > 0) t = std::min(t, (4.0 - o.x()) / d.x());
    t = std::min({t, HitBox(kPillar, o, d), HitBox(kPlate, o, d)});
    return t;
}

geometry::Scan3D AnalyticScan() {
    geometry::ScannerGeometry g;
    g.points_per_slice = 181;
    g.slices = 128;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = scan.slice_pitch_rad[static_cast<std::size_t>(s)];
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Vector3d o = geometry::RayOriginInRobot(g, pitch);
            const Vector3d d = geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            const double r = Range(o, d);
            const std::size_t i = scan.Index(s, p);
            scan.valid[i] = r >= g.min_range_m && r <= g.max_range_m;
            scan.range_m[i] = static_cast<float>(scan.valid[i] ? r : 0.0);
        }
    }
    return scan;
}

Eigen::Isometry3d RandomPose(std::mt19937& rng) {
    std::uniform_real_distribution<double> xy(-20.0, 20.0), yaw(-M_PI, M_PI);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Vector3d(xy(rng), xy(rng), 0.0);
    T.linear() = Eigen::AngleAxisd(yaw(rng), Vector3d::UnitZ()).toRotationMatrix();
    return T;
}

TEST(SeenFreeConfig, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(SeenFreeConfig{}).empty());
    SeenFreeConfig c;
    c.cell_m = 0.0;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("seen_free.cell_m"), std::string::npos);
}

// In front of what the beams hit: free; behind it, in its shadow, within the margin of a
// surface or behind the scanner: not. The same in the map frame from 20 seeded poses.
TEST(SeenFreeSpace, FreeIsWhatTheBeamsPassedInAnyFrame) {
    const geometry::Scan3D scan = AnalyticScan();
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Isometry3d T = RandomPose(rng);
        SeenFreeSpace seen;
        seen.AddScan(scan, T);
        const auto free = [&](double x, double y, double z) {
            return seen.PointFree(T * Vector3d(x, y, z));
        };
        EXPECT_TRUE(free(1.5, 0.0, 0.5)) << "before the pillar";
        EXPECT_TRUE(free(3.0, 1.5, 0.5)) << "beside it, before the wall";
        EXPECT_TRUE(free(3.0, 1.5, 2.2)) << "high up";
        EXPECT_FALSE(free(3.0, 0.0, 0.5)) << "in the pillar's shadow";
        EXPECT_FALSE(free(2.2, 0.0, 0.5)) << "inside the pillar";
        EXPECT_FALSE(free(3.95, 1.5, 0.5)) << "within the margin of the wall";
        EXPECT_FALSE(free(4.3, 1.5, 0.5)) << "behind the wall";
        EXPECT_FALSE(free(-1.0, 0.0, 0.5)) << "behind the scanner";
        EXPECT_FALSE(free(3.0, 1.5, 0.03)) << "at the floor";
        const auto column = [&](double x, double y) {
            return seen.ColumnFree((T * Vector3d(x, y, 0.0)).head<2>(), 0.1, 0.9);
        };
        EXPECT_TRUE(column(3.0, 1.5));
        EXPECT_TRUE(column(1.5, -1.5)) << "in front of the plate";
        EXPECT_FALSE(column(2.8, -1.5)) << "under the plate: its shadow";
        EXPECT_FALSE(column(2.9, 0.0)) << "behind the pillar";
    }
}

// Just above the floor, a beam that met the floor beyond a point passed it: the point is free
// with the floor's margin (2 cm), where the 10 cm margin asks for a beam meeting the floor
// 10 cm further on. Below the floor band nothing is free, and a surface's margin stays 10 cm.
TEST(SeenFreeSpace, BeamsThatMetTheFloorPassedWhatLiesAboveIt) {
    const geometry::Scan3D scan = AnalyticScan();
    std::mt19937 rng(23);
    SeenFreeConfig strict;
    strict.floor_margin_m = strict.margin_m;
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Isometry3d T = RandomPose(rng);
        SeenFreeSpace seen, seen_strict(strict);
        seen.AddScan(scan, T);
        seen_strict.AddScan(scan, T);
        // At 1.0 m ahead and 0.06 m up, the four beams around the point meet the floor about
        // 0.1 m (along the beam) further on, the steepest less: free with the floor's margin,
        // not with the surface's.
        const Vector3d low = T * Vector3d(1.0, 1.0, 0.06);
        EXPECT_TRUE(seen.PointFree(low)) << "trial " << trial;
        EXPECT_FALSE(seen_strict.PointFree(low)) << "trial " << trial;
        EXPECT_FALSE(seen.PointFree(T * Vector3d(1.0, 1.0, 0.03))) << "in the floor band";
        EXPECT_FALSE(seen.PointFree(T * Vector3d(3.95, 1.5, 0.5))) << "the wall keeps 10 cm";
        EXPECT_FALSE(seen.PointFree(T * Vector3d(3.0, 0.0, 0.06))) << "the pillar's shadow";
    }
}

TEST(SeenFreeSpace, NothingIsFreeWithoutScansOrFromRecordedCells) {
    SeenFreeSpace seen;
    EXPECT_FALSE(seen.PointFree({1.0, 0.0, 0.5}));
    EXPECT_FALSE(seen.ColumnFree({1.0, 0.0}, 0.1, 0.9));
    geometry::Scan3D recorded = AnalyticScan();
    recorded.cell_points_robot.assign(recorded.CellCount(), Eigen::Vector3f::Zero());
    seen.AddScan(recorded, Eigen::Isometry3d::Identity());
    EXPECT_EQ(seen.NumScans(), 0u) << "another scanner's cells do not define its beams";
}

geometry::PointCloud MapCloud(const geometry::Scan3D& scan, const Eigen::Isometry3d& T) {
    return geometry::TransformCloud(T, geometry::ToRobotCloud(scan));
}

// Returns of a scan registered off (a phantom beside the pillar, where the beams of the good
// scans pass) are forgotten once three scans saw through them, whether they came before or
// after; the pillar's and the wall's own returns, hit by every scan, stay. 20 seeded poses.
TEST(ReturnObstaclesSeenThrough, PhantomsGoWhatEveryScanHitStays) {
    const geometry::Scan3D scan = AnalyticScan();
    std::mt19937 rng(17);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Isometry3d T = RandomPose(rng);
        const Vector3d phantom_robot(3.0, 1.5, 0.5), pillar_face(2.0, 0.0, 0.5);
        const auto cell_near = [&](const ReturnObstacles& returns, const Vector3d& p_robot) {
            const Vector2d p = (T * p_robot).head<2>();
            for (const auto& s : returns.Segments()) {
                if ((0.5 * (s.a + s.b) - p).norm() < 0.05) return true;
            }
            return false;
        };
        ReturnObstacles returns;
        SeenFreeSpace seen;
        geometry::PointCloud phantom;
        phantom.points = {T * phantom_robot, T * (phantom_robot + Vector3d(0.0, 0.0, 0.2))};
        returns.AddScan(phantom, (T * Vector3d::Zero()).head<2>());
        EXPECT_EQ(returns.CountSeenThrough(seen), 0u);
        for (int k = 1; k <= 3; ++k) {
            returns.AddScan(MapCloud(scan, T), (T * Vector3d::Zero()).head<2>());
            seen.AddScan(scan, T);
            const std::size_t forgotten = returns.CountSeenThrough(seen);
            EXPECT_EQ(cell_near(returns, phantom_robot), k < 3) << "trial " << trial << " scan " << k;
            EXPECT_EQ(forgotten, k < 3 ? 0u : 1u) << "trial " << trial;
            EXPECT_TRUE(cell_near(returns, pillar_face)) << "trial " << trial;
        }
        EXPECT_EQ(returns.NumForgotten(), 1u);
        // The same phantom arriving after the three scans goes at once.
        returns.AddScan(phantom, (T * Vector3d::Zero()).head<2>());
        EXPECT_TRUE(cell_near(returns, phantom_robot)) << "hit again: an obstacle until counted";
        returns.CountSeenThrough(seen);
        EXPECT_TRUE(cell_near(returns, phantom_robot)) << "two hits now outweigh three passes";
        ReturnObstacles late;
        late.AddScan(phantom, (T * Vector3d::Zero()).head<2>());
        EXPECT_EQ(late.CountSeenThrough(seen), 1u) << "trial " << trial;
        EXPECT_FALSE(cell_near(late, phantom_robot));
        // Switched off, nothing is forgotten.
        ReturnObstacleConfig keep;
        keep.forget_seen_through = false;
        ReturnObstacles kept(keep);
        kept.AddScan(phantom, (T * Vector3d::Zero()).head<2>());
        EXPECT_EQ(kept.CountSeenThrough(seen), 0u);
        EXPECT_TRUE(cell_near(kept, phantom_robot));
    }
}

// A view from afar claimed the pillar's surroundings (its bound); a scan that saw past the
// pillar's side cuts that back to the returns, but not the pillar's shadow behind it.
TEST(ObjectMapCarveSeenFree, CutsWhatWasSeenThroughAndKeepsTheShadow) {
    const geometry::Scan3D scan = AnalyticScan();
    std::mt19937 rng(11);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Isometry3d T = RandomPose(rng);
        const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
        const auto box = [&](double x0, double y0, double x1, double y1) {
            geometry::OrientedBox b;
            b.center_xy = (T * Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0)).head<2>();
            b.half_extent = {0.5 * (x1 - x0), 0.5 * (y1 - y0)};
            b.yaw_rad = yaw;
            b.z_max_m = 2.0;
            return b;
        };
        ObjectView view;
        view.bound = box(1.0, -0.8, 3.8, 0.6);  // reaches 1 m before and 0.3-0.5 m beside it
        view.observed = box(2.0, -0.3, 2.05, 0.3);  // the face the scan saw
        ObjectMap objects;
        objects.AddScanObjects({view});
        SeenFreeSpace seen;
        seen.AddScan(scan, T);
        EXPECT_EQ(objects.CarveSeenFree(seen, 0.05, 0.1, 0.9), 1u);
        const MappedObject& o = objects.objects().front();
        const auto inside = [&](double x, double y) {
            return ContainsPoint(o.region_m, (T * Vector3d(x, y, 0.0)).head<2>());
        };
        EXPECT_FALSE(inside(1.5, 0.0)) << "trial " << trial << ": the space in front is cut";
        EXPECT_FALSE(inside(1.9, -0.6)) << "and the space beside the face";
        EXPECT_TRUE(inside(2.02, 0.0)) << "the returns stay";
        EXPECT_TRUE(inside(3.5, 0.0)) << "the shadow behind the pillar stays";
        EXPECT_LE(geometry::SignedArea(o.region_m), 2.8 * 1.6 + 1e-9);
    }
}

}  // namespace
}  // namespace ariadne::mission
