#include <gtest/gtest.h>

#include <cmath>

#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

TEST(MotionConversions, OdometryChecks) {
    idl::Odometry o;
    o.sequence_number(9);
    o.stamp(ToIdlTime(1.0));
    o.odom_pose(ToIdl(geometry::Pose2{1.0, 2.0, 0.1}));
    EXPECT_TRUE(Validated(o).ok());
    o.pose_covariance()[4] = std::nan("");
    EXPECT_EQ(Validated(o).error, "Odometry 9: pose_covariance is not finite");
    o.pose_covariance()[4] = 0.0;
    o.angular_radps(INFINITY);
    EXPECT_EQ(Validated(o).error, "Odometry 9: velocities are not finite");
}

TEST(MotionConversions, GoalChecks) {
    idl::MotionGoal g;
    g.goal_id(5);
    g.max_speed_mps(0.5);
    g.target(ToIdl(geometry::Pose2{3.0, 1.0, 0.0}));
    g.waypoints().push_back(ToIdl(geometry::Pose2{1.0, 1.0, 0.0}));
    EXPECT_TRUE(Validated(g).ok());
    g.max_speed_mps(1.2);
    EXPECT_NE(Validated(g).error.find("max_speed_mps 1.2"), std::string::npos);
    g.max_speed_mps(0.5);
    g.waypoints()[0].y_m(std::nan(""));
    EXPECT_NE(Validated(g).error.find("waypoint 0 is not finite"), std::string::npos);
    g.waypoints().clear();
    g.goal_id(0);
    EXPECT_NE(Validated(g).error.find("goal_id must not be 0"), std::string::npos);
}

TEST(MotionConversions, StatusAndStop) {
    idl::MotionStatus s;
    s.goal_id(2);
    s.state(idl::MOTION_ACTIVE);
    s.distance_remaining_m(1.0);
    EXPECT_TRUE(Validated(s).ok());
    s.state(static_cast<idl::MotionState>(42));
    EXPECT_NE(Validated(s).error.find("unknown state 42"), std::string::npos);
    s.state(idl::MOTION_SUCCEEDED);
    s.distance_remaining_m(-1.0);
    EXPECT_NE(Validated(s).error.find("distance_remaining_m"), std::string::npos);

    idl::Stop stop;
    stop.stamp(ToIdlTime(std::nan("")));
    EXPECT_TRUE(Validated(stop).ok()) << "a Stop must never be refused";

    idl::GroundTruthPose t;
    EXPECT_TRUE(Validated(t).ok());
    t.world_pose().yaw_rad(std::nan(""));
    EXPECT_FALSE(Validated(t).ok());
}

}  // namespace
}  // namespace ariadne::conversions
