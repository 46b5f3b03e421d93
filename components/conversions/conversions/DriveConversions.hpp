#pragma once

#include <cstdint>

#include "control/DriveBackend.hpp"
#include "control/GoalStatus.hpp"
#include "dds/Decoded.hpp"
#include "geometry/Pose2.hpp"
#include "idl/AriadneMap.h"
#include "idl/AriadneMotion.h"

// The motor's topics <-> the control module's types (common/control). Poses and times convert
// exactly (same units, float64 both sides); the goal's life maps onto MotionState as
//   accepted, active, succeeded, preempted -> the same state;
//   aborted with reason unreachable (refused on arrival) -> MOTION_REJECTED; other aborts ->
//   MOTION_ABORTED. MotionStatus.reason is "<reason>: <message>" (reason as control::ToString
//   names it, e.g. "writer_lost: ..."), empty while the goal runs or when it succeeded.
namespace ariadne::conversions {

/// A MotionGoal as the drive runs it: id, target (map frame), speed limit and direction.
/// Validated as Validated(MotionGoal) does; goals with waypoints are refused with a reason
/// (the executor drives to one pose; send the waypoints as goals of their own).
dds::Decoded<control::DriveGoal> FromIdl(const idl::MotionGoal& goal);
/// A DriveGoal on the wire, stamped stamp_s (the writer's sim time); no waypoints.
idl::MotionGoal ToIdl(const control::DriveGoal& goal, double stamp_s);

/// The wire state of a goal status (see above).
idl::MotionState ToIdlState(const control::GoalStatus& status);
/// "<reason>: <message>" for ended goals other than succeeded, else "".
std::string ToIdlReason(const control::GoalStatus& status);

/// A goal transition on the wire with where the robot is (odometry frame) and how far it is
/// from the target in a straight line (map frame), m.
idl::MotionStatus ToIdl(const control::GoalStatus& status, const geometry::Pose2& T_odom_robot,
                        double distance_remaining_m);
/// Wire -> goal status, validated as Validated(MotionStatus) plus a known reason prefix.
dds::Decoded<control::GoalStatus> FromIdl(const idl::MotionStatus& status);

/// One odometry sample: the drive's reading and the corrected pose (map frame).
struct OdometrySample {
    std::uint64_t sequence = 0;
    control::OdometryReading reading;  ///< stamp, T_odom_robot, measured velocity
    geometry::Pose2 T_map_robot;       ///< T_map_odom * T_odom_robot
};
/// Odometry sample <-> wire (covariance zeros: the motor does not estimate it yet).
idl::Odometry ToIdl(const OdometrySample& odometry);
dds::Decoded<OdometrySample> FromIdl(const idl::Odometry& odometry);

/// The simulator's true pose (world frame) on the wire.
idl::GroundTruthPose ToIdlGroundTruth(std::uint64_t sequence, double stamp_s,
                                      const geometry::Pose2& T_world_robot);

/// A registration result of the mapper: scan scan_sequence, taken at odometry pose T_odom_robot,
/// lies at T_map_robot in the map (so T_map_odom = T_map_robot * T_odom_robot^-1).
struct RegisteredPose {
    double stamp_s = 0.0;  ///< sim time of the scan, s
    std::uint64_t scan_sequence = 0;
    geometry::Pose2 T_odom_robot;
    geometry::Pose2 T_map_robot;
};
idl::PoseCorrection ToIdl(const RegisteredPose& correction);
/// Wire -> registration, validated as Validated(PoseCorrection).
dds::Decoded<RegisteredPose> FromIdl(const idl::PoseCorrection& correction);

}  // namespace ariadne::conversions
