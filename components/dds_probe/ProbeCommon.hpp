#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ProbeOutput.hpp"
#include "ProbeRoles.hpp"
#include "dds/Reader.hpp"
#include "dds/Shutdown.hpp"
#include "dds/Writer.hpp"

// Shared by the probe's roles: the echo topic of a kind, and decoding reader options.
namespace ariadne::probe::detail {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
template <class Kind>
dds::TopicDef<typename Kind::PubSubType> EchoTopic() {
    static const std::string name = std::string(Kind::kTopic.name) + "/echo";
    return {name};
}

// Wall time at which the latest sample of a kind was taken (decoding starts right after take).
template <class Kind>
inline std::atomic<double> g_taken_at{0.0};

template <class Kind>
dds::ReaderOptions<typename Kind::Sample, typename Kind::Value> DecodingOptions(
    std::string qos_profile = {}) {
    dds::ReaderOptions<typename Kind::Sample, typename Kind::Value> o;
    o.qos_profile = std::move(qos_profile);
    o.decode = [](const typename Kind::Sample& sample) {
        g_taken_at<Kind>.store(WallSeconds());
        return Kind::Decode(sample);
    };
    o.on_liveliness_changed = [](int alive) {
        Say("LIVELINESS topic={} alive={} wall={:.6f}", Kind::kTopic.name, alive, WallSeconds());
    };
    return o;
}

}  // namespace ariadne::probe::detail
