#pragma once

#include <cstdint>
#include <string>

#include "conversions/ScanConversions.hpp"
#include "dds/Decoded.hpp"
#include "dds/Topics.hpp"
#include "idl/AriadneMotion.h"

// Deterministic probe traffic: sample `index` of every kind is a pure function of (index, the
// resolution), so a receiver regenerates what it should have got and compares every value.
// Probe samples carry the writer's wall clock at write() in their stamps (seconds since the
// epoch) to measure one-way latency between processes of one host; they are not sim time.
namespace ariadne::probe {

/// What a probe sends: a kind, and for scans the resolution.
struct ProbeParams {
    int points_per_slice = 181;
    int slices = 256;
};

/// Ways a probe corrupts a sample on purpose (the receiver must reject and count it).
enum class Corruption { kGridSize, kNaN };

/// Wall-clock seconds since the epoch (system_clock, shared by the processes of one host).
double WallSeconds();

struct ScanKind {
    using PubSubType = idl::Scan3DPubSubType;
    using Sample = idl::Scan3D;
    using Value = conversions::ScanMessage;
    static constexpr dds::TopicDef<PubSubType> kTopic = dds::topics::kScan;
    static constexpr const char* kName = "scan";
    static Sample Make(const ProbeParams& params, std::uint64_t index);
    static void Stamp(Sample& sample, double wall_s);
    static void Corrupt(Sample& sample, Corruption corruption);
    static dds::Decoded<Value> Decode(const Sample& sample);
    static std::uint64_t Index(const Value& value) { return value.scan.sequence; }
    static double SentAt(const Value& value) { return value.scan.stamp_start_s; }
    /// "" when value is exactly sample `index`, else what differs first.
    static std::string Compare(const ProbeParams& params, std::uint64_t index, const Value& value);
};

struct OdometryKind {
    using PubSubType = idl::OdometryPubSubType;
    using Sample = idl::Odometry;
    using Value = idl::Odometry;
    static constexpr dds::TopicDef<PubSubType> kTopic = dds::topics::kOdometry;
    static constexpr const char* kName = "odometry";
    static Sample Make(const ProbeParams& params, std::uint64_t index);
    static void Stamp(Sample& sample, double wall_s);
    static void Corrupt(Sample& sample, Corruption corruption);
    static dds::Decoded<Value> Decode(const Sample& sample);
    static std::uint64_t Index(const Value& value) { return value.sequence_number(); }
    static double SentAt(const Value& value) { return value.stamp().sec(); }
    static std::string Compare(const ProbeParams& params, std::uint64_t index, const Value& value);
};

struct GoalKind {
    using PubSubType = idl::MotionGoalPubSubType;
    using Sample = idl::MotionGoal;
    using Value = idl::MotionGoal;
    static constexpr dds::TopicDef<PubSubType> kTopic = dds::topics::kMotionGoal;
    static constexpr const char* kName = "goal";
    static Sample Make(const ProbeParams& params, std::uint64_t index);
    static void Stamp(Sample& sample, double wall_s);
    static void Corrupt(Sample& sample, Corruption corruption);
    static dds::Decoded<Value> Decode(const Sample& sample);
    static std::uint64_t Index(const Value& value) { return value.goal_id() - 1; }
    static double SentAt(const Value& value) { return value.stamp().sec(); }
    static std::string Compare(const ProbeParams& params, std::uint64_t index, const Value& value);
};

}  // namespace ariadne::probe
