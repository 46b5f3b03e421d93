#pragma once

#include <array>
#include <string_view>

#include "idl/AriadneMapPubSubTypes.h"
#include "idl/AriadneMotionPubSubTypes.h"
#include "idl/AriadneScanPubSubTypes.h"

namespace ariadne::dds {

/// A topic: its name and, in the type, its IDL PubSubType. The name is also the name of the
/// data_writer and data_reader profiles holding its QoS in deploy/dds/ariadne_profiles.xml.
template <class PubSubType>
struct TopicDef {
    std::string_view name;
};

/// Every topic of Ariadne (docs/interfaces.md lists writers, readers and QoS).
namespace topics {
inline constexpr TopicDef<idl::ScanRequestPubSubType> kScanRequest{"ariadne/scan_request"};
inline constexpr TopicDef<idl::ScanStatusPubSubType> kScanStatus{"ariadne/scan_status"};
inline constexpr TopicDef<idl::Scan3DPubSubType> kScan{"ariadne/scan"};
inline constexpr TopicDef<idl::OdometryPubSubType> kOdometry{"ariadne/odometry"};
inline constexpr TopicDef<idl::MotionGoalPubSubType> kMotionGoal{"ariadne/motion_goal"};
inline constexpr TopicDef<idl::MotionStatusPubSubType> kMotionStatus{"ariadne/motion_status"};
inline constexpr TopicDef<idl::StopPubSubType> kStop{"ariadne/stop"};
inline constexpr TopicDef<idl::GroundTruthPosePubSubType> kGroundTruthPose{
    "ariadne/ground_truth_pose"};
inline constexpr TopicDef<idl::PoseCorrectionPubSubType> kPoseCorrection{"ariadne/pose_correction"};
inline constexpr TopicDef<idl::MapUpdatePubSubType> kMap{"ariadne/map"};
inline constexpr TopicDef<idl::PlanUpdatePubSubType> kPlan{"ariadne/plan"};
inline constexpr TopicDef<idl::ObjectsUpdatePubSubType> kObjects{"ariadne/objects"};

/// All topic names, e.g. to check that the profiles file covers each of them.
inline constexpr std::array<std::string_view, 12> kAllNames = {
    kScanRequest.name,    kScanStatus.name,   kScan.name, kOdometry.name,
    kMotionGoal.name,     kMotionStatus.name, kStop.name, kGroundTruthPose.name,
    kPoseCorrection.name, kMap.name,          kPlan.name, kObjects.name};
}  // namespace topics

}  // namespace ariadne::dds
