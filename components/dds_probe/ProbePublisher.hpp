#pragma once

#include "ProbeCommon.hpp"

// pub role: publishes checked samples of one kind, optionally timing echoes.
namespace ariadne::probe::detail {

// ---------------------------------------------------------------- publisher

template <class Kind>
class TopicPublisher {
  public:
    TopicPublisher(dds::Participant& participant, const ProbeOptions& options)
        : options_(options), writer_(participant, Kind::kTopic) {
        if (options.round_trip) {
            echo_ = std::make_unique<dds::Reader<typename Kind::PubSubType, typename Kind::Value>>(
                participant, EchoTopic<Kind>(),
                DecodingOptions<Kind>(std::string(Kind::kTopic.name)));
        }
    }

    bool WaitForMatch() {
        const milliseconds timeout(options_.match_timeout_ms);
        if (!writer_.WaitForMatch(options_.readers, timeout)) return false;
        return !echo_ || echo_->WaitForMatch(1, timeout);
    }

    /// Publishes every sample; true when every write succeeded (and every echo came back).
    bool Publish() {
        std::vector<Corruption> bad;
        for (const auto& m : options_.malformed)
            bad.push_back(m == "size" ? Corruption::kGridSize : Corruption::kNaN);
        const double rate_hz = options_.rate_hz.For(Kind::kName);
        const auto period = rate_hz > 0.0 ? std::chrono::duration<double>(1.0 / rate_hz)
                                          : std::chrono::duration<double>(0.0);
        const auto start = Clock::now();
        std::size_t bytes = 0, failed = 0;
        std::vector<double> rtt_ms, write_ms;
        const auto count = static_cast<std::uint64_t>(options_.count.For(Kind::kName));
        for (std::uint64_t i = 0; i < count && !dds::ShutdownRequested(); ++i) {
            std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                      period * static_cast<double>(i)));
            typename Kind::Sample sample = Kind::Make(options_.params, i);
            bytes = Kind::Sample::getCdrSerializedSize(sample);
            const double sent = WallSeconds();
            Kind::Stamp(sample, sent);
            if (!writer_.Write(sample)) ++failed;
            write_ms.push_back((WallSeconds() - sent) * 1e3);
            if (echo_ && !AwaitEcho(i, sent, rtt_ms)) ++failed;
            // Malformed samples go between good ones, with indices no good sample has.
            if (i < bad.size()) {
                typename Kind::Sample broken = Kind::Make(options_.params, 1'000'000 + i);
                Kind::Stamp(broken, WallSeconds());
                Kind::Corrupt(broken, bad[i]);
                if (!writer_.Write(broken)) ++failed;
            }
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        const bool acked = writer_.WaitForAcknowledgments(milliseconds(options_.timeout_ms));
        const LatencyStats rtt = Summarize(rtt_ms);
        const LatencyStats write = Summarize(write_ms);
        Say("SENT topic={} count={} failed={} acked={} bytes={} seconds={:.6f} "
            "rtt_median_ms={:.4f} "
            "rtt_p95_ms={:.4f} rtt_max_ms={:.4f} write_median_ms={:.4f} write_max_ms={:.4f}",
            Kind::kTopic.name, count, failed, acked ? 1 : 0, bytes, seconds, rtt.median_ms,
            rtt.p95_ms, rtt.max_ms, write.median_ms, write.max_ms);
        return failed == 0 && acked;
    }

  private:
    bool AwaitEcho(std::uint64_t index, double sent, std::vector<double>& rtt_ms) {
        const auto deadline = Clock::now() + milliseconds(options_.timeout_ms);
        while (Clock::now() < deadline) {
            for (auto& r : echo_->Wait(milliseconds(100))) {
                if (Kind::Index(r.value) == index) {
                    rtt_ms.push_back((WallSeconds() - sent) * 1e3);
                    return true;
                }
            }
        }
        return false;
    }

    const ProbeOptions& options_;
    dds::Writer<typename Kind::PubSubType> writer_;
    std::unique_ptr<dds::Reader<typename Kind::PubSubType, typename Kind::Value>> echo_;
};

}  // namespace ariadne::probe::detail
