// Component swapping on real data: ariadne-sensor --backend replay serves 3DTK's own indoor
// recording (../shared/data/real-scans/3dtk-dat: a pitched SICK scanner, 360 x 226 cells, the
// .pose files as odometry) to ariadne-mapper --no-plan (map-only: nothing plans a drive that
// the recording could not follow). The mapper registers scans 1 and 2 into the map of scan 0;
// each registered pose must lie within the spread of slam6d's four final registrations
// (frames-history/, README section 1; the criterion of RealScansRegistration: no farther from
// any reference than the references are from each other). The mapper corrects the planar pose
// only (x, y, yaw: the replay puts the .pose's z, roll and pitch into the cells), so its 6-DoF
// estimate is the recorded pose moved by the planar correction; the planar errors are printed
// against the references' planar spread too. The .pose files are already corrected poses (one of
// the references equals them), so the test serves a recording folder of symlinks to the real .3d
// files (never a copy) with the .pose of scans 1 and 2 moved by 10 cm / 2 deg, as the
// registration tests perturb their guesses. Labels loopback and realdata (skips without ../shared).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/Angles.hpp"
#include "geometry/Pose2.hpp"
#include "geometry/Transform3.hpp"
#include "io/UosFrame.hpp"
#include "io/UosReader.hpp"
#include "RunFiles.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

struct PlanarError {
    double translation_m = 0.0;
    double rotation_rad = 0.0;
};

PlanarError Compare(const geometry::Pose2& a, const geometry::Pose2& b) {
    return {std::hypot(a.x_m - b.x_m, a.y_m - b.y_m),
            std::abs(geometry::AngleDiff(a.yaw_rad, b.yaw_rad))};
}

/// slam6d's four final registrations of one scan (6-DoF and planar part) and their spreads.
struct References {
    std::vector<Eigen::Isometry3d> poses3;
    std::vector<geometry::Pose2> poses;
    PlanarError spread;           ///< planar
    geometry::PoseError spread3;  ///< 6-DoF
};

References LoadReferences(const std::filesystem::path& tk, const std::string& scan) {
    References refs;
    for (const char* commit : {"cf17522d", "1604b63b", "89ad9082", "4cc29d4c"}) {
        const io::UosFramesReadResult frames =
            io::ReadUosFrames(tk / "frames-history" / commit / (scan + ".frames"));
        EXPECT_TRUE(frames.ok()) << frames.error;
        if (!frames.ok()) continue;
        refs.poses3.push_back(frames.T_world_scan.back());
        refs.poses.push_back(geometry::FromIsometry3(frames.T_world_scan.back()));
    }
    for (const auto& a : refs.poses3) {
        for (const auto& b : refs.poses3) {
            const geometry::PoseError e = geometry::ComparePoses(a, b);
            refs.spread3.translation_m = std::max(refs.spread3.translation_m, e.translation_m);
            refs.spread3.rotation_rad = std::max(refs.spread3.rotation_rad, e.rotation_rad);
        }
    }
    for (const auto& a : refs.poses) {
        for (const auto& b : refs.poses) {
            const PlanarError e = Compare(a, b);
            refs.spread.translation_m = std::max(refs.spread.translation_m, e.translation_m);
            refs.spread.rotation_rad = std::max(refs.spread.rotation_rad, e.rotation_rad);
        }
    }
    return refs;
}

/// dir/scanNNN.3d -> the real file; dir/scanNNN.pose = the real .pose, scans 1 and 2 moved by
/// (0.10, -0.05) m and 2 deg of yaw in their own frame (written to *poses). "" or what failed.
std::string MakePerturbedRecording(const std::filesystem::path& tk,
                                   const std::filesystem::path& dir,
                                   std::vector<Eigen::Isometry3d>* poses) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (int i = 0; i < 3; ++i) {
        const std::string name = "scan00" + std::to_string(i);
        std::filesystem::create_symlink(tk / (name + ".3d"), dir / (name + ".3d"));
        const io::UosPoseReadResult pose = io::ReadUosPose(tk / (name + ".pose"));
        if (!pose.ok()) return pose.error;
        Eigen::Isometry3d T = pose.T_world_scan;
        if (i > 0)
            T = T * geometry::FromXyzRpy(0.10, -0.05, 0.0, 0.0, 0.0, geometry::DegToRad(2.0));
        poses->push_back(T);
        const io::UosEuler e = io::OursToUosPoseDeg(T);  // degrees in theta_rad (the file's unit)
        std::ofstream out(dir / (name + ".pose"));
        out << std::setprecision(12) << e.t_cm.x() << ' ' << e.t_cm.y() << ' ' << e.t_cm.z() << '\n'
            << e.theta_rad.x() << ' ' << e.theta_rad.y() << ' ' << e.theta_rad.z() << '\n';
        if (!out) return "cannot write " + (dir / (name + ".pose")).string();
    }
    return {};
}

geometry::Pose2 PoseOf(const nlohmann::json& j) {
    return {j["x_m"].get<double>(), j["y_m"].get<double>(), j["yaw_rad"].get<double>()};
}

TEST(MapperRealDataReplay, ThreeDtkScansRegisterWithinTheSlam6dSpread) {
    ARIADNE_REQUIRE_REAL_SCANS(real);
    const auto tk = real / "3dtk-dat";
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const auto data = BinaryDir() / "test-data" / CurrentTestName();
    const auto out = data / "run";
    std::filesystem::remove_all(out);
    const auto recording = data / "recording";
    std::vector<Eigen::Isometry3d> recorded;  // the served .pose, 6-DoF
    ASSERT_EQ(MakePerturbedRecording(tk, recording, &recorded), "");
    const std::string d = std::to_string(domain.id());
    // 0.39 m: the floor below the recording's origin (components/sensor/README.md).
    Process sensor(ProcessSpec{"sensor",
                               BinaryDir() / "bin" / "ariadne-sensor",
                               {"--backend", "replay", "--dir", recording.string(),
                                "--origin-height-m", "0.39", "--time-scale", "0", "--domain", d},
                               {},
                               logs});
    Process mapper(
        ProcessSpec{"mapper",
                    BinaryDir() / "bin" / "ariadne-mapper",
                    {"--no-plan", "--out", out.string(), "--world-name", "3dtk-dat", "--domain", d},
                    {},
                    logs});
    const auto status = mapper.WaitForExit(170s);
    ASSERT_TRUE(status) << mapper.Describe();
    ASSERT_EQ(*status, 0) << mapper.Describe() << sensor.Describe();
    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded()) << mapper.Describe();
    EXPECT_EQ(report["summary"]["terminated"], "end_of_recording");
    const nlohmann::json& scans = report["scans"];
    ASSERT_EQ(scans.size(), 3u) << mapper.Describe();
    for (std::size_t i = 1; i < 3; ++i) {
        const std::string name = "scan00" + std::to_string(i);
        const References refs = LoadReferences(tk, name);
        ASSERT_EQ(refs.poses.size(), 4u);
        EXPECT_TRUE(scans[i]["icp"]["registered"].get<bool>()) << scans[i]["icp"].dump();
        const geometry::Pose2 estimate = PoseOf(scans[i]["registered_pose"]);
        const geometry::Pose2 odometry = PoseOf(scans[i]["odometry_pose"]);
        // The recorded 6-DoF pose moved by the mapper's planar correction (z-rotations and
        // planar shifts commute with the replay's vertical origin shift).
        const Eigen::Isometry3d estimate3 =
            geometry::ToIsometry3(geometry::Compose(estimate, geometry::Inverse(odometry))) *
            recorded[i];
        const geometry::PoseError start = geometry::ComparePoses(refs.poses3.back(), recorded[i]);
        std::printf(
            "[ 3dtk replay ] %s: odometry %.2f deg / %.1f cm from 4cc29d4c; slam6d spread "
            "%.2f deg / %.1f cm (planar %.2f deg / %.1f cm); registered vs each "
            "reference, 6-DoF (planar):",
            name.c_str(), geometry::RadToDeg(start.rotation_rad), 100.0 * start.translation_m,
            geometry::RadToDeg(refs.spread3.rotation_rad), 100.0 * refs.spread3.translation_m,
            geometry::RadToDeg(refs.spread.rotation_rad), 100.0 * refs.spread.translation_m);
        for (std::size_t r = 0; r < refs.poses.size(); ++r) {
            const geometry::PoseError e3 = geometry::ComparePoses(refs.poses3[r], estimate3);
            const PlanarError e = Compare(refs.poses[r], estimate);
            std::printf(" %.2f deg / %.1f cm (%.2f deg / %.1f cm);",
                        geometry::RadToDeg(e3.rotation_rad), 100.0 * e3.translation_m,
                        geometry::RadToDeg(e.rotation_rad), 100.0 * e.translation_m);
            EXPECT_LE(e3.rotation_rad, refs.spread3.rotation_rad) << name << " reference " << r;
            EXPECT_LE(e3.translation_m, refs.spread3.translation_m) << name << " reference " << r;
            EXPECT_LE(e.translation_m, refs.spread.translation_m) << name << " reference " << r;
        }
        std::printf("\n");
    }
    EXPECT_GT(std::filesystem::file_size(out / "cloud.ply"), 1000u);
    EXPECT_GT(scans[2]["free_area_m2"].get<double>(), 10.0);
}

}  // namespace
}  // namespace ariadne::test
