// `ariadne register` (components/cli/RegisterCommand.cpp, compiled into this test until the CLI
// target exists): the JSON report of RunRegister and the CLI11 wiring of RegisterRegister.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "RegisterCommand.hpp"
#include "SyntheticScene.hpp"
#include "geometry/Transform3.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::components::cli {
namespace {

using ::testing::HasSubstr;

class RegisterCommandTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("ariadne_register_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
        // A room seen from two poses; each cloud in its sensor's frame (files are assumed to be in
        // the frame of the sensor that took them: normals are judged from its origin).
        std::mt19937 rng(3);
        const geometry::ScannerGeometry g;
        const test::Scene scene = test::OfficeScene();
        const Eigen::Isometry3d a = test::PlanarPose(-1.0, 0.5, 0.2),
                                b = test::PlanarPose(-0.4, 0.2, 0.45);
        const Eigen::Isometry3d T_robot_sensor(Eigen::Translation3d(test::SensorInRobot(g)));
        truth_ = T_robot_sensor.inverse() * a.inverse() * b * T_robot_sensor;
        Write(dir_ / "target.xyz",
              geometry::TransformCloud(T_robot_sensor.inverse(),
                                       test::SimulateCloud(scene, g, a, 0.01, rng)));
        Write(dir_ / "source.xyz",
              geometry::TransformCloud(T_robot_sensor.inverse(),
                                       test::SimulateCloud(scene, g, b, 0.01, rng)));
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    static void Write(const std::filesystem::path& path, const geometry::PointCloud& cloud) {
        std::ofstream out(path);
        char line[96];
        for (const auto& p : cloud.points) {
            std::snprintf(line, sizeof(line), "%.6f %.6f %.6f\n", p.x(), p.y(), p.z());
            out << line;
        }
    }
    RegisterOptions Options() const {
        RegisterOptions o;
        o.source_path = (dir_ / "source.xyz").string();
        o.target_path = (dir_ / "target.xyz").string();
        const Eigen::Vector3d rpy = geometry::ToRpy(truth_.linear());
        o.initial = {truth_.translation().x() + 0.2,
                     truth_.translation().y() - 0.1,
                     truth_.translation().z(),
                     0.0,
                     0.0,
                     (rpy.z() + 0.08) * 180.0 / 3.14159265358979};
        return o;
    }
    std::filesystem::path dir_;
    Eigen::Isometry3d truth_ = Eigen::Isometry3d::Identity();
};

Eigen::Isometry3d FromJson(const nlohmann::json& rows) {
    Eigen::Isometry3d T;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c)
            T.matrix()(r, c) =
                rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
    }
    return T;
}

TEST_F(RegisterCommandTest, ReportHoldsTheTransformAndDiagnostics) {
    const nlohmann::json j = RunRegister(Options());
    ASSERT_FALSE(j.contains("error")) << j.dump(2);
    EXPECT_TRUE(j.at("converged").get<bool>()) << j.at("message");
    EXPECT_EQ(j.at("status"), "converged");
    EXPECT_GT(j.at("iterations").get<int>(), 0);
    EXPECT_LT(j.at("rmse_m").get<double>(), 0.02);
    EXPECT_GT(j.at("inlier_fraction").get<double>(), 0.5);
    EXPECT_FALSE(j.at("degenerate").get<bool>());
    EXPECT_EQ(j.at("constraint").at("translation_eigenvalues").size(), 3u);
    const Eigen::Isometry3d T = FromJson(j.at("T_target_source"));
    test::ExpectPoseNear(truth_, T, 0.002, 0.01);
    EXPECT_NEAR(j.at("xyz_m").at(0).get<double>(), T.translation().x(), 1e-12);
}

TEST_F(RegisterCommandTest, ErrorsAreReportedAsJson) {
    RegisterOptions o = Options();
    o.source_path = (dir_ / "missing.ply").string();
    EXPECT_THAT(RunRegister(o).at("error").get<std::string>(),
                HasSubstr("missing.ply: no such file"));
    o = Options();
    o.method = "gicp";
    EXPECT_THAT(RunRegister(o).at("error").get<std::string>(),
                HasSubstr("unknown --method 'gicp'"));
    o = Options();
    o.voxel_m = -1.0;
    EXPECT_THAT(RunRegister(o).at("error").get<std::string>(), HasSubstr("voxel_m"));
}

TEST_F(RegisterCommandTest, SubcommandParsesTheDocumentedOptions) {
    CLI::App app("ariadne");
    RegisterRegister(app);
    const RegisterOptions o = Options();
    char initial[160];
    std::snprintf(initial, sizeof(initial), "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", o.initial[0],
                  o.initial[1], o.initial[2], o.initial[3], o.initial[4], o.initial[5]);
    std::vector<std::string> args = {"ariadne",  "register",    "--source",  o.source_path,
                                     "--target", o.target_path, "--initial", initial,
                                     "--voxel",  "0.1"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    testing::internal::CaptureStdout();
    EXPECT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data()));
    const nlohmann::json printed = nlohmann::json::parse(testing::internal::GetCapturedStdout());
    EXPECT_TRUE(printed.at("converged").get<bool>());
    test::ExpectPoseNear(truth_, FromJson(printed.at("T_target_source")), 0.002, 0.01);

    CLI::App bad("ariadne");
    RegisterRegister(bad);
    std::vector<std::string> missing = {"ariadne", "register", "--source", "a.ply"};
    std::vector<char*> argv2;
    for (auto& a : missing) argv2.push_back(a.data());
    EXPECT_THROW(bad.parse(static_cast<int>(argv2.size()), argv2.data()), CLI::RequiredError);
}

}  // namespace
}  // namespace ariadne::components::cli
