#pragma once

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "dds/Participant.hpp"
#include "dds/ReturnCode.hpp"
#include "dds/Topics.hpp"

namespace ariadne::dds {

/// The outcome of one write: ok, or the Fast DDS reason (e.g. RETCODE_TIMEOUT when a reliable
/// KEEP_ALL history stayed full for max_blocking_time).
struct WriteResult {
    bool ok = false;
    std::string error;
    explicit operator bool() const { return ok; }
};

namespace detail {

/// Creates a DataWriter with the data_writer profile `profile`; throws with a clear message.
fdds::DataWriter* CreateWriter(ParticipantCore& core, fdds::Topic& topic, std::string_view profile);
/// Deletes it, logging (not throwing) a failure: used from destructors.
void DeleteWriter(ParticipantCore& core, fdds::DataWriter* writer);

}  // namespace detail

/// A typed DataWriter on one topic. `PubSubType` is the fastddsgen-generated type support
/// (e.g. idl::Scan3DPubSubType); its QoS is the data_writer profile named after the topic,
/// unless `qos_profile` names another. The participant stays alive as long as the writer.
template <class PubSubType>
class Writer {
  public:
    using Sample = typename PubSubType::type;

    Writer(Participant& participant, TopicDef<PubSubType> topic, std::string_view qos_profile = {})
        : core_(participant.core()), topic_name_(topic.name) {
        fdds::Topic& t = core_->GetTopic(topic.name, fdds::TypeSupport(new PubSubType()));
        writer_ = detail::CreateWriter(*core_, t, qos_profile.empty() ? topic.name : qos_profile);
    }
    ~Writer() { detail::DeleteWriter(*core_, writer_); }
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    /// Publishes one sample. A failure is returned, counted and logged once per writer.
    WriteResult Write(const Sample& sample) {
        // write() takes a non-const pointer but only serialises the sample.
        const ReturnCode rc = writer_->write(const_cast<Sample*>(&sample), fdds::HANDLE_NIL);
        if (rc == ReturnCode::RETCODE_OK) return {true, {}};
        if (failed_.fetch_add(1) == 0) {
            spdlog::error("{}: write failed: {} (further failures are only counted)", topic_name_,
                          ReturnCodeName(rc));
        }
        return {false, ReturnCodeName(rc)};
    }

    /// Waits until at least `readers` readers are matched; false on timeout. Mind that a writer
    /// may see the match before the reader does (Reader::WaitForMatch covers the other side).
    bool WaitForMatch(std::size_t readers, std::chrono::milliseconds timeout) const {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (MatchedReaders() < readers) {
            if (std::chrono::steady_clock::now() >= deadline) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }

    /// Number of readers currently matched.
    std::size_t MatchedReaders() const {
        fdds::PublicationMatchedStatus status;
        if (writer_->get_publication_matched_status(status) != ReturnCode::RETCODE_OK) return 0;
        return static_cast<std::size_t>(status.current_count);
    }

    /// Blocks until every matched reliable reader acknowledged every sample, or the timeout.
    /// Call before exiting right after a write, or the last samples may never leave.
    bool WaitForAcknowledgments(std::chrono::milliseconds timeout) {
        const eprosima::fastrtps::Duration_t t(static_cast<long double>(timeout.count()) / 1000.0L);
        return writer_->wait_for_acknowledgments(t) == ReturnCode::RETCODE_OK;
    }

    /// Writes that failed so far.
    std::size_t FailedWrites() const { return failed_.load(); }
    const std::string& topic_name() const { return topic_name_; }
    fdds::DataWriter& get() { return *writer_; }

  private:
    std::shared_ptr<detail::ParticipantCore> core_;
    std::string topic_name_;
    fdds::DataWriter* writer_ = nullptr;
    std::atomic<std::size_t> failed_ = 0;
};

template <class PubSubType>
Writer(Participant&, TopicDef<PubSubType>, std::string_view = {}) -> Writer<PubSubType>;

}  // namespace ariadne::dds
