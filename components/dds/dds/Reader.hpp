#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <vector>

#include "dds/Decoded.hpp"
#include "dds/Participant.hpp"
#include "dds/ReturnCode.hpp"
#include "dds/Topics.hpp"

namespace ariadne::dds {

/// Names one DataWriter (its RTPS GUID: 12 bytes of participant prefix, 4 of entity id), so a
/// reader can tell which writer sent a sample and which one lost its liveliness.
using WriterId = std::array<std::uint8_t, 16>;

/// What DDS says about one received sample.
struct SampleMeta {
    std::chrono::system_clock::time_point source_time;     ///< the writer's clock at write()
    std::chrono::system_clock::time_point reception_time;  ///< this host's clock on arrival
    std::int64_t writer_sequence = 0;                      ///< RTPS sequence number, from 1
    WriterId writer{};                                     ///< the writer that sent it
};

/// One change of the liveliness of the writers matched to a reader (DDS LIVELINESS_CHANGED).
struct LivelinessChange {
    int alive_writers = 0;      ///< writers whose liveliness holds now
    int not_alive_writers = 0;  ///< matched writers whose lease ran out
    int alive_change = 0;       ///< change of alive_writers by this event (-1: one was lost)
    int not_alive_change = 0;   ///< change of not_alive_writers by this event
    WriterId writer{};          ///< the writer whose liveliness changed
    std::chrono::system_clock::time_point wall_time;  ///< when this reader was told
};

/// A decoded value with its metadata.
template <class Value>
struct Received {
    Value value;
    SampleMeta meta;
};

/// Counters of one reader (monotonic over its life).
struct ReaderCounters {
    std::size_t accepted = 0;  ///< samples decoded and delivered
    std::size_t rejected = 0;  ///< samples the decoder refused (malformed content)
    std::size_t lost = 0;      ///< samples DDS reports lost (never received)
    std::size_t refused = 0;   ///< samples DDS refused for lack of history room (resent later)
    std::size_t deadline_missed = 0;
    int alive_writers = 0;  ///< writers whose liveliness currently holds
};

/// Options of a Reader. `Value` is what the reader delivers: the IDL sample itself, or the
/// common/ type a decoder (components/conversions) makes of it.
template <class Sample, class Value>
struct ReaderOptions {
    std::string qos_profile;  ///< data_reader profile; empty = the topic's name
    /// Converts and validates a sample; a sample it refuses is counted, logged once, dropped.
    /// Empty = deliver the sample unchanged (then Value must be Sample).
    std::function<Decoded<Value>(const Sample&)> decode;
    /// Set = callback mode: called on Fast DDS's listener thread for every accepted value.
    /// Empty = waitset mode: call Wait() / Take() from your own thread.
    std::function<void(const Value&, const SampleMeta&)> on_value;
    /// Called when the number of alive matched writers changes (liveliness QoS), e.g. to stop
    /// the robot when the goal's writer is lost.
    std::function<void(int alive_writers)> on_liveliness_changed;
    /// The same event in full: which writer changed, and when this reader heard of it.
    std::function<void(const LivelinessChange& change)> on_liveliness_change;
    /// Called when the requested deadline passed without a sample.
    std::function<void()> on_deadline_missed;
};

namespace detail {

fdds::DataReader* CreateReader(ParticipantCore& core, fdds::Topic& topic, std::string_view profile,
                               fdds::DataReaderListener* listener, bool data_in_listener);
void DeleteReader(ParticipantCore& core, fdds::DataReader* reader);
SampleMeta ToMeta(const fdds::SampleInfo& info);
LivelinessChange ToChange(const fdds::LivelinessChangedStatus& status);
/// Logs (spdlog error) a return code that is not RETCODE_OK: for paths that must not throw.
void LogUnlessOk(const ReturnCode& code, const std::string& what);
/// Logs the first occurrence of a reader problem at warn level, the others at debug level.
void LogReaderEvent(const std::string& topic, std::size_t occurrence, std::string_view what);

}  // namespace detail

/// A typed DataReader on one topic with the data_reader profile named after the topic.
/// Delivers decoded values either through a callback (Options::on_value) or through
/// Wait()/Take() (WaitSet style, the component's own thread). Malformed samples are rejected by
/// the decoder, counted and logged once; the reader keeps running.
template <class PubSubType, class Value = typename PubSubType::type>
class Reader {
  public:
    using Sample = typename PubSubType::type;
    using Options = ReaderOptions<Sample, Value>;

    Reader(Participant& participant, TopicDef<PubSubType> topic, Options options = {})
        : core_(participant.core()),
          topic_name_(topic.name),
          options_(std::move(options)),
          listener_(*this) {
        if constexpr (!std::is_same_v<Sample, Value>) {
            if (!options_.decode) {
                throw std::logic_error(topic_name_ + ": a Reader of another type needs a decoder");
            }
        }
        fdds::Topic& t = core_->GetTopic(topic.name, fdds::TypeSupport(new PubSubType()));
        const std::string_view profile =
            options_.qos_profile.empty() ? topic.name : std::string_view(options_.qos_profile);
        reader_ = detail::CreateReader(*core_, t, profile, &listener_,
                                       static_cast<bool>(options_.on_value));
        if (!options_.on_value) {
            fdds::StatusCondition& condition = reader_->get_statuscondition();
            ThrowUnlessOk(condition.set_enabled_statuses(fdds::StatusMask::data_available()),
                          topic_name_ + ": enabling the data-available condition");
            ThrowUnlessOk(waitset_.attach_condition(condition), topic_name_ + ": waitset");
            ThrowUnlessOk(waitset_.attach_condition(wake_), topic_name_ + ": waitset");
        }
    }

    ~Reader() {
        if (!options_.on_value) {
            // Detach before the reader goes: the condition belongs to it.
            detail::LogUnlessOk(waitset_.detach_condition(reader_->get_statuscondition()),
                                topic_name_ + ": detaching the data condition");
            detail::LogUnlessOk(waitset_.detach_condition(wake_),
                                topic_name_ + ": detaching the wake condition");
        }
        detail::DeleteReader(*core_, reader_);
    }
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    /// Takes every sample waiting now (non-blocking), decoded; rejected ones are dropped.
    std::vector<Received<Value>> Take() {
        std::vector<Received<Value>> out;
        TakeEach([&](Value&& v, const SampleMeta& m) { out.push_back({std::move(v), m}); });
        return out;
    }

    /// Waits up to `timeout` for data, then takes it (empty on timeout or after Wake()).
    std::vector<Received<Value>> Wait(std::chrono::milliseconds timeout) {
        auto values = Take();
        if (!values.empty() || options_.on_value) return values;
        fdds::ConditionSeq active;
        const eprosima::fastrtps::Duration_t t(static_cast<long double>(timeout.count()) / 1000.0L);
        const ReturnCode rc = waitset_.wait(active, t);
        if (rc != ReturnCode::RETCODE_OK && rc != ReturnCode::RETCODE_TIMEOUT) {
            detail::LogReaderEvent(topic_name_, wait_errors_++,
                                   "wait failed: " + ReturnCodeName(rc));
        }
        if (wake_.get_trigger_value()) {
            detail::LogUnlessOk(wake_.set_trigger_value(false), topic_name_ + ": resetting wake");
        }
        return Take();
    }

    /// Makes a Wait() in progress (or the next one) return early, e.g. on shutdown.
    void Wake() { detail::LogUnlessOk(wake_.set_trigger_value(true), topic_name_ + ": wake"); }

    /// Waits until at least `writers` writers are matched; false on timeout.
    bool WaitForMatch(std::size_t writers, std::chrono::milliseconds timeout) const {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (MatchedWriters() < writers) {
            if (std::chrono::steady_clock::now() >= deadline) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }

    std::size_t MatchedWriters() const {
        fdds::SubscriptionMatchedStatus status;
        if (reader_->get_subscription_matched_status(status) != ReturnCode::RETCODE_OK) return 0;
        return static_cast<std::size_t>(status.current_count);
    }

    ReaderCounters Counters() const {
        ReaderCounters c;
        c.accepted = accepted_.load();
        c.rejected = rejected_.load();
        c.lost = lost_.load();
        c.refused = refused_.load();
        c.deadline_missed = deadline_missed_.load();
        c.alive_writers = alive_writers_.load();
        return c;
    }

    /// The reason of the latest rejection (empty when none).
    std::string LastRejection() const {
        std::lock_guard lock(mutex_);
        return last_rejection_;
    }

    const std::string& topic_name() const { return topic_name_; }
    fdds::DataReader& get() { return *reader_; }

  private:
    class Listener : public fdds::DataReaderListener {
      public:
        explicit Listener(Reader& owner) : owner_(owner) {}
        void on_data_available(fdds::DataReader*) override {
            if (!owner_.options_.on_value) return;
            owner_.TakeEach(
                [&](Value&& v, const SampleMeta& m) { owner_.options_.on_value(v, m); });
        }
        void on_liveliness_changed(fdds::DataReader*,
                                   const fdds::LivelinessChangedStatus& status) override {
            owner_.alive_writers_.store(status.alive_count);
            if (owner_.options_.on_liveliness_changed) {
                owner_.options_.on_liveliness_changed(status.alive_count);
            }
            if (owner_.options_.on_liveliness_change) {
                owner_.options_.on_liveliness_change(detail::ToChange(status));
            }
        }
        void on_requested_deadline_missed(fdds::DataReader*,
                                          const fdds::RequestedDeadlineMissedStatus&) override {
            owner_.deadline_missed_.fetch_add(1);
            if (owner_.options_.on_deadline_missed) owner_.options_.on_deadline_missed();
        }
        void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) override {
            owner_.lost_.store(static_cast<std::size_t>(status.total_count));
        }
        void on_sample_rejected(fdds::DataReader*,
                                const fdds::SampleRejectedStatus& status) override {
            owner_.refused_.store(static_cast<std::size_t>(status.total_count));
        }
        void on_requested_incompatible_qos(
            fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& status) override {
            detail::LogReaderEvent(owner_.topic_name_, owner_.incompatible_++,
                                   "a writer offers incompatible QoS (policy id " +
                                       std::to_string(status.last_policy_id) + ")");
        }

      private:
        Reader& owner_;
    };

    template <class Sink>
    void TakeEach(Sink&& sink) {
        std::lock_guard take_lock(take_mutex_);
        Sample sample;
        fdds::SampleInfo info;
        while (true) {
            const ReturnCode rc = reader_->take_next_sample(&sample, &info);
            if (rc == ReturnCode::RETCODE_NO_DATA) return;
            if (rc != ReturnCode::RETCODE_OK) {
                detail::LogReaderEvent(topic_name_, take_errors_++,
                                       "take failed: " + ReturnCodeName(rc));
                return;
            }
            if (!info.valid_data) continue;
            const SampleMeta meta = detail::ToMeta(info);
            if constexpr (std::is_same_v<Sample, Value>) {
                if (!options_.decode) {
                    accepted_.fetch_add(1);
                    sink(std::move(sample), meta);
                    continue;
                }
            }
            Decoded<Value> decoded = options_.decode(sample);
            if (!decoded.ok()) {
                Reject(decoded.error);
                continue;
            }
            accepted_.fetch_add(1);
            sink(std::move(*decoded.value), meta);
        }
    }

    void Reject(const std::string& error) {
        {
            std::lock_guard lock(mutex_);
            last_rejection_ = error;
        }
        detail::LogReaderEvent(topic_name_, rejected_.fetch_add(1),
                               "rejected a malformed sample: " + error);
    }

    std::shared_ptr<detail::ParticipantCore> core_;
    std::string topic_name_;
    Options options_;
    Listener listener_;
    fdds::DataReader* reader_ = nullptr;
    fdds::WaitSet waitset_;
    fdds::GuardCondition wake_;
    std::atomic<std::size_t> accepted_ = 0, rejected_ = 0, lost_ = 0, refused_ = 0;
    std::atomic<std::size_t> deadline_missed_ = 0, incompatible_ = 0, take_errors_ = 0;
    std::size_t wait_errors_ = 0;
    std::atomic<int> alive_writers_ = 0;
    mutable std::mutex mutex_;
    std::mutex take_mutex_;
    std::string last_rejection_;
};

template <class PubSubType>
Reader(Participant&, TopicDef<PubSubType>) -> Reader<PubSubType>;

namespace detail {
template <class T>
struct DecodedValue;
template <class T>
struct DecodedValue<Decoded<T>> {
    using type = T;
};
template <class PubSubType, class Decode>
using DecodedValueOf =
    typename DecodedValue<std::invoke_result_t<Decode, const typename PubSubType::type&>>::type;
}  // namespace detail

/// A reader that delivers what `decode` makes of each sample (its Decoded<Value>), e.g.
///   auto scans = MakeReader(participant, topics::kScan,
///                           [](const idl::Scan3D& s) { return conversions::FromIdl(s); });
/// Readers cannot move (Fast DDS holds their listener), hence the unique_ptr.
template <class PubSubType, class Decode>
auto MakeReader(Participant& participant, TopicDef<PubSubType> topic, Decode decode,
                ReaderOptions<typename PubSubType::type, detail::DecodedValueOf<PubSubType, Decode>>
                    options = {}) {
    using Value = detail::DecodedValueOf<PubSubType, Decode>;
    options.decode = std::move(decode);
    return std::make_unique<Reader<PubSubType, Value>>(participant, topic, std::move(options));
}

}  // namespace ariadne::dds
