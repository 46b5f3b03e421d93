#include "mission/MissionRecord.hpp"

#include <gtest/gtest.h>

namespace ariadne::mission {
namespace {

MissionRecord TwoScans() {
    MissionRecord r;
    r.world = "test";
    r.terminated = "no_unseen_edges";
    for (int i = 0; i < 2; ++i) {
        ScanRecord s;
        s.index = static_cast<std::size_t>(i);
        s.T_map_robot = {1.0 * i, 0.0, 0.0};
        s.T_world_robot = geometry::Pose2{1.0 * i + 0.03, 0.04, 0.01};
        s.icp = nlohmann::json::object();
        s.plan = nlohmann::json::object();
        s.drive.path_length_m = 1.5;
        r.scans.push_back(s);
    }
    return r;
}

TEST(MissionRecord, AteIsTheRmsOfPositionAndHeadingErrors) {
    const auto ate = ComputeAte(TwoScans().scans);
    ASSERT_TRUE(ate);
    EXPECT_NEAR(ate->translation_m, 0.05, 1e-12);
    EXPECT_NEAR(ate->rotation_deg, 0.5729577951, 1e-6);
    EXPECT_FALSE(ComputeAte({}));
}

TEST(MissionRecord, ReportHasTheDocumentedSchema) {
    const nlohmann::json report = ReportToJson(TwoScans());
    EXPECT_TRUE(CheckReportSchema(report).empty());
    EXPECT_EQ(report["summary"]["scans"], 2);
    EXPECT_DOUBLE_EQ(report["summary"]["path_length_m"].get<double>(), 3.0);
    EXPECT_TRUE(report["summary"]["coverage_area"].is_null());
    nlohmann::json broken = report;
    broken["summary"].erase("terminated");
    broken["scans"][1].erase("drive");
    const auto errors = CheckReportSchema(broken);
    ASSERT_EQ(errors.size(), 2U);
    EXPECT_EQ(errors[0], "/summary/terminated: missing");
    EXPECT_EQ(errors[1], "/scans/1/drive: missing");
}

}  // namespace
}  // namespace ariadne::mission
