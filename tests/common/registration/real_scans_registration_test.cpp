// Registration of the third-party real scans (../shared/data/real-scans, see its README for the
// references and their spread). Label: realdata; skipped where the folder is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "io/PcdReader.hpp"
#include "io/UosReader.hpp"
#include "io/VtkReader.hpp"
#include "registration/RegisterPair.hpp"
#include "registration/ScanRegistrar.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::registration {
namespace {

Eigen::Isometry3d ReadRowMajor(const std::filesystem::path& path) {
    std::ifstream in(path);
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) in >> M(r, c);
    }
    EXPECT_FALSE(in.fail()) << path;
    Eigen::Isometry3d T;
    T.matrix() = M;
    return T;
}

/// The SE(3) midpoint of two poses: mean translation, rotation half-way (slerp).
Eigen::Isometry3d Midpoint(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(a.linear())
                     .slerp(0.5, Eigen::Quaterniond(b.linear()))
                     .toRotationMatrix();
    T.translation() = 0.5 * (a.translation() + b.translation());
    return T;
}

/// The free-space check's verdict on a correct registration (the margin to its limit is in
/// docs/algorithms.md, "Free-space check").
void PrintFreeSpace(const char* label, const IcpResult& icp) {
    std::printf(
        "%s: free-space contradiction %.4f (%zu of %zu visible target points, margin %.2f m)\n",
        label, icp.free_space.contradiction, icp.free_space.violations,
        icp.free_space.violations + icp.free_space.confirmed, icp.free_space.margin_m);
    EXPECT_TRUE(icp.free_space.available) << label;
}

geometry::PoseError Print(const char* label, const Eigen::Isometry3d& reference,
                          const Eigen::Isometry3d& estimate) {
    const geometry::PoseError e = geometry::ComparePoses(reference, estimate);
    std::printf("%s: %.3f deg, %.2f cm\n", label, geometry::RadToDeg(e.rotation_rad),
                100.0 * e.translation_m);
    return e;
}

TEST(RealScansRegistration, VelodynePairWithinTwoCentimetresAndQuarterDegree) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto set = dir / "koide3-velodyne-pair";
    io::ReaderConfig reader;
    reader.drop_origin_points = true;  // ~5,000 exact zeros per cloud are no-returns (README)
    const io::CloudReadResult target = io::ReadPcd(set / "251370668.pcd", reader);
    const io::CloudReadResult source = io::ReadPcd(set / "251371071.pcd", reader);
    ASSERT_TRUE(target.ok() && source.ok()) << target.error << source.error;
    PairRegistrationConfig config;
    config.voxel_m = 0.1;
    config.icp.initial_max_distance_m = 1.0;
    config.icp.final_max_distance_m = 0.25;
    const PairRegistrationResult r =
        RegisterPair(source.cloud, target.cloud, Eigen::Isometry3d::Identity(), config);
    ASSERT_TRUE(r.icp.converged) << r.icp.message;
    PrintFreeSpace("velodyne", r.icp);
    // The two published references (fast_gicp, small_gicp) differ by 0.23 deg / 1.9 cm: we test
    // against their midpoint with the brief's tolerance and print the distance to each.
    const Eigen::Isometry3d fast_gicp = ReadRowMajor(set / "relative.txt");
    const Eigen::Isometry3d small_gicp = ReadRowMajor(set / "small_gicp_T_target_source.txt");
    Print("velodyne vs fast_gicp relative.txt", fast_gicp, r.icp.T_target_source);
    Print("velodyne vs small_gicp", small_gicp, r.icp.T_target_source);
    const geometry::PoseError e =
        Print("velodyne vs their midpoint", Midpoint(fast_gicp, small_gicp), r.icp.T_target_source);
    EXPECT_LE(e.translation_m, 0.02);
    EXPECT_LE(geometry::RadToDeg(e.rotation_rad), 0.25);
}

TEST(RealScansRegistration, LibpointmatcherCloud1To0FromIdentity) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto set = dir / "libpointmatcher-examples";
    const io::CloudReadResult target = io::ReadVtk(set / "cloud.00000.vtk");
    const io::CloudReadResult source = io::ReadVtk(set / "cloud.00001.vtk");
    ASSERT_TRUE(target.ok() && source.ok()) << target.error << source.error;
    PairRegistrationConfig config;
    config.voxel_m = 0.1;
    config.icp.initial_max_distance_m = 1.0;
    config.icp.final_max_distance_m = 0.5;
    const Eigen::Isometry3d reference =
        ReadRowMajor(set / "icp_data/defaultIdentityDataPointsFilter.ref_trans");
    const geometry::PoseError start =
        Print("lpm initial error (identity)", reference, Eigen::Isometry3d::Identity());
    EXPECT_GT(geometry::RadToDeg(start.rotation_rad), 14.0);  // a real basin-of-convergence test
    const PairRegistrationResult r =
        RegisterPair(source.cloud, target.cloud, Eigen::Isometry3d::Identity(), config);
    ASSERT_TRUE(r.icp.converged) << r.icp.message;
    PrintFreeSpace("lpm", r.icp);
    const geometry::PoseError e = Print("lpm cloud1 -> cloud0", reference, r.icp.T_target_source);
    EXPECT_LE(e.translation_m, 0.05);
    EXPECT_LE(geometry::RadToDeg(e.rotation_rad), 0.5);
}

/// The four slam6d runs' final registrations of a 3DTK scan, and their spread (the largest
/// disagreement between any two: ~4 deg / 12.5 cm, README section 1).
struct Slam6dReferences {
    std::vector<Eigen::Isometry3d> poses;
    double spread_rad = 0.0;
    double spread_m = 0.0;
};

Slam6dReferences LoadReferences(const std::filesystem::path& tk, const std::string& scan) {
    Slam6dReferences refs;
    for (const char* commit : {"cf17522d", "1604b63b", "89ad9082", "4cc29d4c"}) {
        const io::UosFramesReadResult frames =
            io::ReadUosFrames(tk / "frames-history" / commit / (scan + ".frames"));
        EXPECT_TRUE(frames.ok()) << frames.error;
        if (frames.ok()) refs.poses.push_back(frames.T_world_scan.back());
    }
    for (const auto& a : refs.poses) {
        for (const auto& b : refs.poses) {
            const geometry::PoseError e = geometry::ComparePoses(a, b);
            refs.spread_rad = std::max(refs.spread_rad, e.rotation_rad);
            refs.spread_m = std::max(refs.spread_m, e.translation_m);
        }
    }
    return refs;
}

/// Within the spread: no farther from any reference than the references are from each other.
void ExpectWithinSpread(const char* label, const Slam6dReferences& refs,
                        const Eigen::Isometry3d& estimate) {
    std::printf("%s (spread %.2f deg / %.1f cm):", label, geometry::RadToDeg(refs.spread_rad),
                100.0 * refs.spread_m);
    for (const auto& reference : refs.poses) {
        const geometry::PoseError e = geometry::ComparePoses(reference, estimate);
        std::printf(" %.2f deg / %.1f cm;", geometry::RadToDeg(e.rotation_rad),
                    100.0 * e.translation_m);
        EXPECT_LE(e.rotation_rad, refs.spread_rad) << label;
        EXPECT_LE(e.translation_m, refs.spread_m) << label;
    }
    std::printf("\n");
}

class ThreeDtkScans : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto dir = test::RealScansDir();
        if (!dir)
            GTEST_SKIP() << "skipped: ../shared/data/real-scans is absent beside the checkout";
        tk_ = *dir / "3dtk-dat";
        for (const char* name : {"scan000.3d", "scan001.3d", "scan002.3d"}) {
            scans_.push_back(io::ReadUosScan(tk_ / name, io::Uos3dtkDatRangeFilter()));
            ASSERT_TRUE(scans_.back().ok() && scans_.back().T_world_scan) << scans_.back().error;
        }
    }
    /// The .pose guesses are already corrected poses (README): perturb them (10 cm, 2 deg yaw).
    Eigen::Isometry3d Guess(int scan) const {
        return *scans_[static_cast<std::size_t>(scan)].T_world_scan *
               geometry::FromXyzRpy(0.1, -0.05, 0.02, 0.01, -0.01, geometry::DegToRad(2.0));
    }
    std::filesystem::path tk_;
    std::vector<io::UosScan> scans_;
};

TEST_F(ThreeDtkScans, Scan1ToScan0PairwiseWithinTheSlam6dSpread) {
    PairRegistrationConfig config;
    config.voxel_m = 0.05;
    config.normals.max_radius_m = 0.5;
    config.icp.initial_max_distance_m = 0.5;
    config.icp.final_max_distance_m = 0.1;
    const PairRegistrationResult r =
        RegisterPair(scans_[1].cloud_scan, scans_[0].cloud_scan, Guess(1), config);
    ASSERT_TRUE(r.icp.converged) << r.icp.message;
    PrintFreeSpace("3dtk scan001 -> scan000", r.icp);
    ExpectWithinSpread("3dtk scan001 -> scan000 pairwise", LoadReferences(tk_, "scan001"),
                       r.icp.T_target_source);
}

TEST_F(ThreeDtkScans, Scans1And2ScanToMapLikeMetascanWithinTheSlam6dSpread) {
    // slam6d --metascan registers each scan against the union of the earlier ones: ScanRegistrar.
    // The clouds are in the sensor frame, so the viewpoint is the origin. Finer map than for our
    // robot's rooms: these rooms are small (median range 1.4-1.8 m).
    ScanRegistrarConfig config;
    config.viewpoint_robot = Eigen::Vector3d::Zero();
    config.source_voxel_m = 0.15;
    config.map.voxel_size_m = 0.1;
    config.insert_voxel_m = 0.1 / 3.0;
    config.icp.initial_max_distance_m = 0.45;
    config.icp.final_max_distance_m = 0.05;
    ScanRegistrar registrar(config);
    const ScanRegistration first = registrar.AddScan(scans_[0].cloud_scan, *scans_[0].T_world_scan);
    ASSERT_TRUE(first.first_scan);
    for (int s = 1; s <= 2; ++s) {
        const ScanRegistration r =
            registrar.AddScan(scans_[static_cast<std::size_t>(s)].cloud_scan, Guess(s));
        ASSERT_TRUE(r.registered) << r.message;
        const std::string scan = "scan00" + std::to_string(s);
        PrintFreeSpace(("3dtk " + scan + " scan-to-map").c_str(), r.icp);
        ExpectWithinSpread(("3dtk " + scan + " scan-to-map").c_str(), LoadReferences(tk_, scan),
                           r.T_map_robot);
    }
}

}  // namespace
}  // namespace ariadne::registration
