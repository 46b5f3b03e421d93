#include "dds/Participant.hpp"

#include <malloc.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <stdexcept>

#include "dds/FastDdsLog.hpp"
#include "dds/ReturnCode.hpp"
#include "idl/AriadneCommonTypeObject.h"
#include "idl/AriadneMapTypeObject.h"
#include "idl/AriadneMotionTypeObject.h"
#include "idl/AriadneScanTypeObject.h"

namespace ariadne::dds {
namespace {

bool Contains(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> Validate(const ParticipantConfig& config) {
    std::vector<std::string> errors;
    if (config.domain_id < 0 || config.domain_id > kMaxDomainId) {
        errors.push_back("domain id " + std::to_string(config.domain_id) + " is out of range 0.." +
                         std::to_string(kMaxDomainId) +
                         " (7400 + 250 * id must be a valid UDP port)");
    }
    if (config.profile.empty()) errors.push_back("DDS participant profile name is empty");
    return errors;
}

bool ConfigureAllocatorForLargeSamples() {
    static const bool ok = [] {
        const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 64 << 20) == 1;
        const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 256 << 20) == 1;
        if (!mmap_ok || !trim_ok)
            spdlog::warn("glibc refused the allocator thresholds for large samples");
        return mmap_ok && trim_ok;
    }();
    return ok;
}

namespace detail {

ParticipantCore::ParticipantCore(const ParticipantConfig& config, ProfilesSummary profiles)
    : config_(config), profiles_(std::move(profiles)) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    fdds::DomainParticipantQos qos;
    ThrowUnlessOk(factory->get_participant_qos_from_profile(config_.profile, qos),
                  "reading DDS participant profile '" + config_.profile + "'");
    qos.name(config_.name);
    participant_ = factory->create_participant(config_.domain_id, qos);
    if (participant_ == nullptr) {
        const auto errors = TakeFastDdsErrors();
        throw std::runtime_error("Fast DDS could not create a participant on domain " +
                                 std::to_string(config_.domain_id) + " with profile '" +
                                 config_.profile + "'" +
                                 (errors.empty() ? std::string() : ": " + errors.front()));
    }
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr) {
        // The destructor does not run for a throwing constructor: clean up here.
        const ReturnCode rc = participant_->delete_contained_entities();
        if (rc == ReturnCode::RETCODE_OK) factory->delete_participant(participant_);
        throw std::runtime_error("Fast DDS could not create the publisher/subscriber");
    }
}

ParticipantCore::~ParticipantCore() {
    const ReturnCode contained = participant_->delete_contained_entities();
    if (contained != ReturnCode::RETCODE_OK) {
        spdlog::error("DDS teardown: delete_contained_entities failed: {}",
                      ReturnCodeName(contained));
        return;  // deleting a participant that still has entities fails anyway
    }
    const ReturnCode deleted =
        fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    if (deleted != ReturnCode::RETCODE_OK) {
        spdlog::error("DDS teardown: delete_participant failed: {}", ReturnCodeName(deleted));
    }
}

fdds::Topic& ParticipantCore::GetTopic(std::string_view name, fdds::TypeSupport type) {
    std::lock_guard lock(mutex_);
    if (const auto it = topics_.find(name); it != topics_.end()) {
        if (it->second->get_type_name() != type.get_type_name()) {
            throw std::runtime_error("topic '" + std::string(name) + "' is used with type " +
                                     it->second->get_type_name() + ", not " + type.get_type_name());
        }
        return *it->second;
    }
    const std::string type_name = type.get_type_name();
    if (participant_->find_type(type_name).empty()) {
        // Fast DDS 2.9.1's Discovery Server (fast-discovery-server, Debian 12) dies with SIGSEGV
        // in TypeObjectFactory::build_dynamic_type on the type objects of our odometry and goal
        // readers (measured, docs/deployment.md): clients of a server do not send type objects.
        // Type names and type information still go out, so matching is unchanged.
        const auto protocol = participant_->get_qos().wire_protocol().builtin.discovery_config
                                  .discoveryProtocol;
        if (protocol == eprosima::fastrtps::rtps::DiscoveryProtocol::CLIENT ||
            protocol == eprosima::fastrtps::rtps::DiscoveryProtocol::SUPER_CLIENT) {
            type->auto_fill_type_object(false);
        }
        ThrowUnlessOk(type.register_type(participant_), "registering DDS type " + type_name);
    }
    fdds::Topic* topic =
        participant_->create_topic(std::string(name), type_name, fdds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) {
        throw std::runtime_error("Fast DDS could not create topic '" + std::string(name) +
                                 "' of type " + type_name);
    }
    topics_.emplace(std::string(name), topic);
    return *topic;
}

}  // namespace detail

namespace {

// Type objects let DDS tools (Fast DDS Monitor, other vendors' spy tools) show our types.
void RegisterTypeObjects() {
    static std::once_flag once;
    std::call_once(once, [] {
        registerAriadneCommonTypes();
        registerAriadneScanTypes();
        registerAriadneMotionTypes();
        registerAriadneMapTypes();
    });
}

std::shared_ptr<detail::ParticipantCore> MakeCore(const ParticipantConfig& config) {
    if (const auto errors = Validate(config); !errors.empty()) {
        throw std::runtime_error(errors.front());
    }
    const std::filesystem::path file = config.profiles_file.empty()
                                           ? DefaultProfilesFile()
                                           : std::filesystem::path(config.profiles_file);
    ProfilesSummary profiles = LoadProfiles(file);
    if (!Contains(profiles.participants, config.profile)) {
        throw std::runtime_error("no DDS participant profile '" + config.profile + "' in " +
                                 file.string() + " (it has: " + JoinNames(profiles.participants) +
                                 ")");
    }
    RegisterTypeObjects();
    if (config.tune_allocator) ConfigureAllocatorForLargeSamples();
    return std::make_shared<detail::ParticipantCore>(config, std::move(profiles));
}

}  // namespace

Participant::Participant(const ParticipantConfig& config) : core_(MakeCore(config)) {}

}  // namespace ariadne::dds
