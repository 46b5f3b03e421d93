#pragma once

#include "ProbeCommon.hpp"

// sub role: receives, counts and compares every sample of one kind.
namespace ariadne::probe::detail {

// ---------------------------------------------------------------- subscriber

template <class Kind>
class TopicSubscriber {
  public:
    TopicSubscriber(dds::Participant& participant, const ProbeOptions& options)
        : options_(options),
          reader_(participant, Kind::kTopic, DecodingOptions<Kind>()),
          expect_(static_cast<std::uint64_t>(options.expect.For(Kind::kName))),
          seen_(expect_, false) {}

    bool WaitForMatch() { return reader_.WaitForMatch(1, milliseconds(options_.match_timeout_ms)); }

    /// Receives until everything expected arrived or the timeout; prints RESULT; true when ok.
    bool Receive() {
        const auto deadline = Clock::now() + milliseconds(options_.timeout_ms);
        double first_s = 0.0, last_s = 0.0;
        while (!Complete() && Clock::now() < deadline && !dds::ShutdownRequested()) {
            for (auto& r : reader_.Wait(milliseconds(100))) {
                const double now = WallSeconds();
                if (received_ == 0) first_s = Kind::SentAt(r.value);
                last_s = now;
                // Where the time goes: write() call -> DDS reception -> value in hand.
                const auto to_s = [](auto tp) {
                    return std::chrono::duration<double>(tp.time_since_epoch()).count();
                };
                transport_ms_.push_back((to_s(r.meta.reception_time) - Kind::SentAt(r.value)) *
                                        1e3);
                taken_ms_.push_back((g_taken_at<Kind>.load() - Kind::SentAt(r.value)) * 1e3);
                Account(r.value, now);
            }
        }
        const auto counters = reader_.Counters();
        const LatencyStats lat = Summarize(latency_ms_);
        const LatencyStats transport = Summarize(transport_ms_);
        const LatencyStats taken = Summarize(taken_ms_);
        const std::uint64_t missing = expect_ - std::min(expect_, received_);
        const double span = last_s - first_s;
        Say("RESULT topic={} received={} rejected={} missing={} duplicates={} unexpected={} "
            "mismatched={} dds_lost={} lat_median_ms={:.4f} lat_p95_ms={:.4f} lat_max_ms={:.4f} "
            "reception_median_ms={:.4f} taken_median_ms={:.4f} rate_hz={:.2f} first_error=\"{}\" "
            "last_rejection=\"{}\"",
            Kind::kTopic.name, received_, counters.rejected, missing, duplicates_, unexpected_,
            mismatched_, counters.lost, lat.median_ms, lat.p95_ms, lat.max_ms, transport.median_ms,
            taken.median_ms, span > 0.0 ? static_cast<double>(received_) / span : 0.0, first_error_,
            reader_.LastRejection());
        return missing == 0 && duplicates_ == 0 && unexpected_ == 0 && mismatched_ == 0 &&
               counters.rejected == options_.expect_rejected;
    }

  private:
    bool Complete() const {
        return received_ >= expect_ && reader_.Counters().rejected >= options_.expect_rejected;
    }

    void Account(const typename Kind::Value& value, double now_s) {
        const std::uint64_t index = Kind::Index(value);
        if (index >= expect_) {
            ++unexpected_;
            return;
        }
        if (seen_[index]) {
            ++duplicates_;
            return;
        }
        seen_[index] = true;
        ++received_;
        latency_ms_.push_back((now_s - Kind::SentAt(value)) * 1e3);
        if (options_.verify) {
            if (const std::string e = Kind::Compare(options_.params, index, value); !e.empty()) {
                if (mismatched_++ == 0) first_error_ = e;
            }
        }
    }

    const ProbeOptions& options_;
    dds::Reader<typename Kind::PubSubType, typename Kind::Value> reader_;
    std::uint64_t expect_;
    std::vector<bool> seen_;
    std::uint64_t received_ = 0, duplicates_ = 0, unexpected_ = 0, mismatched_ = 0;
    std::vector<double> latency_ms_, transport_ms_, taken_ms_;
    std::string first_error_;
};

}  // namespace ariadne::probe::detail
