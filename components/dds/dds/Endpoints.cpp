// Non-template parts of Writer and Reader: creation from profiles, deletion, metadata, logging.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "dds/FastDdsLog.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"

namespace ariadne::dds::detail {
namespace {

void RequireProfile(const ProfilesSummary& profiles, const std::vector<std::string>& names,
                    std::string_view kind, std::string_view profile) {
    if (std::find(names.begin(), names.end(), profile) == names.end()) {
        throw std::runtime_error("no " + std::string(kind) + " profile '" + std::string(profile) +
                                 "' in " + profiles.file.string() +
                                 " (every topic needs one; see docs/interfaces.md)");
    }
}

std::chrono::system_clock::time_point ToTimePoint(const eprosima::fastrtps::rtps::Time_t& t) {
    return std::chrono::system_clock::time_point(
        std::chrono::duration_cast<std::chrono::system_clock::duration>(
            std::chrono::seconds(t.seconds()) + std::chrono::nanoseconds(t.nanosec())));
}

}  // namespace

fdds::DataWriter* CreateWriter(ParticipantCore& core, fdds::Topic& topic,
                               std::string_view profile) {
    RequireProfile(core.profiles(), core.profiles().data_writers, "data_writer", profile);
    fdds::DataWriter* writer =
        core.publisher().create_datawriter_with_profile(&topic, std::string(profile));
    if (writer == nullptr) {
        const auto errors = TakeFastDdsErrors();
        throw std::runtime_error("Fast DDS could not create a writer on '" + topic.get_name() +
                                 "' with data_writer profile '" + std::string(profile) +
                                 "': " + (errors.empty() ? "inconsistent QoS?" : errors.front()));
    }
    return writer;
}

void DeleteWriter(ParticipantCore& core, fdds::DataWriter* writer) {
    if (writer == nullptr) return;
    const ReturnCode rc = core.publisher().delete_datawriter(writer);
    if (rc != ReturnCode::RETCODE_OK) {
        spdlog::error("DDS teardown: delete_datawriter failed: {}", ReturnCodeName(rc));
    }
}

fdds::DataReader* CreateReader(ParticipantCore& core, fdds::Topic& topic, std::string_view profile,
                               fdds::DataReaderListener* listener, bool data_in_listener) {
    RequireProfile(core.profiles(), core.profiles().data_readers, "data_reader", profile);
    fdds::DataReaderQos qos;
    ThrowUnlessOk(core.subscriber().get_datareader_qos_from_profile(std::string(profile), qos),
                  "reading data_reader profile '" + std::string(profile) + "'");
    fdds::StatusMask mask =
        fdds::StatusMask::liveliness_changed()
        << fdds::StatusMask::requested_deadline_missed() << fdds::StatusMask::sample_lost()
        << fdds::StatusMask::sample_rejected() << fdds::StatusMask::requested_incompatible_qos();
    if (data_in_listener) mask << fdds::StatusMask::data_available();
    fdds::DataReader* reader = core.subscriber().create_datareader(&topic, qos, listener, mask);
    if (reader == nullptr) {
        const auto errors = TakeFastDdsErrors();
        throw std::runtime_error("Fast DDS could not create a reader on '" + topic.get_name() +
                                 "' with data_reader profile '" + std::string(profile) +
                                 "': " + (errors.empty() ? "inconsistent QoS?" : errors.front()));
    }
    return reader;
}

void DeleteReader(ParticipantCore& core, fdds::DataReader* reader) {
    if (reader == nullptr) return;
    // No more callbacks into the owner, which is being destroyed.
    LogUnlessOk(reader->set_listener(nullptr), "DDS teardown: removing a reader's listener");
    const ReturnCode rc = core.subscriber().delete_datareader(reader);
    if (rc != ReturnCode::RETCODE_OK) {
        spdlog::error("DDS teardown: delete_datareader failed: {}", ReturnCodeName(rc));
    }
}

SampleMeta ToMeta(const fdds::SampleInfo& info) {
    SampleMeta meta;
    meta.source_time = ToTimePoint(info.source_timestamp);
    meta.reception_time = ToTimePoint(info.reception_timestamp);
    meta.writer_sequence = info.sample_identity.sequence_number().to64long();
    // The same byte order as the InstanceHandle_t Fast DDS makes of a GUID (prefix, entity id),
    // so a sample's writer compares equal to a liveliness event's last_publication_handle.
    const auto& guid = info.sample_identity.writer_guid();
    std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, meta.writer.begin());
    std::copy(guid.entityId.value, guid.entityId.value + 4, meta.writer.begin() + 12);
    return meta;
}

LivelinessChange ToChange(const fdds::LivelinessChangedStatus& status) {
    LivelinessChange change;
    change.alive_writers = status.alive_count;
    change.not_alive_writers = status.not_alive_count;
    change.alive_change = status.alive_count_change;
    change.not_alive_change = status.not_alive_count_change;
    const eprosima::fastrtps::rtps::octet* handle = status.last_publication_handle.value;
    std::copy(handle, handle + change.writer.size(), change.writer.begin());
    change.wall_time = std::chrono::system_clock::now();
    return change;
}

void LogUnlessOk(const ReturnCode& code, const std::string& what) {
    if (code != ReturnCode::RETCODE_OK) spdlog::error("{}: {}", what, ReturnCodeName(code));
}

void LogReaderEvent(const std::string& topic, std::size_t occurrence, std::string_view what) {
    if (occurrence == 0) {
        spdlog::warn("{}: {} (further occurrences are counted, not logged)", topic, what);
    } else {
        spdlog::debug("{}: {} (occurrence {})", topic, what, occurrence + 1);
    }
}

}  // namespace ariadne::dds::detail
