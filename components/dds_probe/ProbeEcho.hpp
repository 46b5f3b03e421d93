#pragma once

#include "ProbeCommon.hpp"

// echo role: sends every sample of one kind back on <topic>/echo.
namespace ariadne::probe::detail {

// ---------------------------------------------------------------- echo

template <class Kind>
class TopicEcho {
  public:
    TopicEcho(dds::Participant& participant, const ProbeOptions& options)
        : options_(options),
          reader_(participant, Kind::kTopic),
          writer_(participant, EchoTopic<Kind>(), Kind::kTopic.name) {}

    bool WaitForMatch() {
        const milliseconds timeout(options_.match_timeout_ms);
        return reader_.WaitForMatch(1, timeout) && writer_.WaitForMatch(1, timeout);
    }

    /// Sends every sample back unchanged until shutdown or `timeout_ms` without data.
    bool Echo() {
        std::uint64_t echoed = 0;
        auto idle_since = Clock::now();
        while (!dds::ShutdownRequested() &&
               Clock::now() - idle_since < milliseconds(options_.timeout_ms)) {
            for (auto& r : reader_.Wait(milliseconds(100))) {
                idle_since = Clock::now();
                if (writer_.Write(r.value)) ++echoed;
            }
        }
        Say("ECHOED topic={} count={}", Kind::kTopic.name, echoed);
        return true;
    }

  private:
    const ProbeOptions& options_;
    dds::Reader<typename Kind::PubSubType> reader_;
    dds::Writer<typename Kind::PubSubType> writer_;
};

}  // namespace ariadne::probe::detail
