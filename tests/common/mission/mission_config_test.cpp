// The mission's defaults (mission/MissionConfig.hpp) against the simulated drive they are set for.
#include "mission/MissionConfig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/RobotSimulator.hpp"
#include "control/Rollout.hpp"

namespace ariadne::mission {
namespace {

// The rollout's drift-grown clearance is meant to bound how far the robot's pose strays sideways
// from its odometry along a drive (docs/algorithms.md, "Drift-grown clearance"). Checked against
// the simulated drive's default odometry error (wheel radii +-0.1 %, wheel base 1 %, slip
// 0.5 cm per sqrt(m)): 200 seeded straight drives of 4 m, the true pose's sideways offset from
// the odometry's at every metre. The slip's heading random walk alone strays 5 cm (median) by
// 4 m; a clearance of 1 cm per metre was exceeded by about half of the drives.
TEST(MissionConfig, TheRolloutsDriftBoundsTheSimulatedOdometrysSidewaysError) {
    const control::RolloutConfig rollout = MissionConfig{}.rollout;
    geometry::LabeledPolygon open;
    open.outer.vertices = {{-2, -5}, {10, -5}, {10, 5}, {-2, 5}};
    open.outer.labels.assign(4, geometry::EdgeLabel::kSeen);
    const control::CollisionScene scene({}, open);
    constexpr int kRuns = 200, kMetres = 4;
    std::vector<double> margin(kMetres + 1);
    for (int m = 1; m <= kMetres; ++m) {
        const control::RolloutResult r = control::Rollout(rollout, scene, {0, 0, 0},
                                                          {static_cast<double>(m), 0, 0});
        ASSERT_TRUE(r.collision_free) << r.reason;
        margin[m] = r.drift.margin_m;
    }
    std::vector<int> exceeded(kMetres + 1, 0);
    for (int seed = 1; seed <= kRuns; ++seed) {
        control::RobotSimConfig config;
        config.seed = static_cast<std::uint64_t>(seed);
        control::RobotSimulator robot(config, {0, 0, 0});
        robot.SetCommand({0.5, 0.0});
        for (int m = 1; m <= kMetres; ++m) {
            robot.Advance(2.0);  // 1 m at 0.5 m/s
            const geometry::Pose2& t = robot.TruePose();
            const geometry::Pose2& o = robot.OdometryPose();
            const double sideways = -std::sin(o.yaw_rad) * (t.x_m - o.x_m) +
                                    std::cos(o.yaw_rad) * (t.y_m - o.y_m);
            if (std::abs(sideways) > margin[m]) ++exceeded[m];
        }
    }
    for (int m = 1; m <= kMetres; ++m) {
        // One sigma of the heading walk, integrated as a bound: about 1 drive in 20 strays
        // farther (measured: 1-5 %); 10 % allowed for the sample of 200.
        EXPECT_LE(exceeded[m], kRuns / 10) << "after " << m << " m (clearance grown by "
                                           << margin[m] << " m)";
    }
}

}  // namespace
}  // namespace ariadne::mission
