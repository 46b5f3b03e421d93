#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "dds/Profiles.hpp"

namespace ariadne::dds {

namespace fdds = eprosima::fastdds::dds;  // not "dds": Fast DDS declares a global ::dds

/// Largest usable domain id with the default port mapping (7400 + 250 * id must stay below
/// 65536); at 233 Fast DDS 2.9 calls exit(1) inside create_participant.
inline constexpr int kMaxDomainId = 232;

/// How to create a participant. Filled from flags/environment by AddDdsOptions (DdsOptions.hpp).
struct ParticipantConfig {
    int domain_id = 0;                ///< DDS domain, 0..kMaxDomainId
    std::string profile = "default";  ///< participant profile name in profiles_file
    std::string profiles_file;        ///< XML profiles; empty = DefaultProfilesFile()
    std::string name = "ariadne";     ///< participant name shown by DDS tools
    /// Raise glibc's mmap and trim thresholds once per process (ConfigureAllocatorForLargeSamples).
    bool tune_allocator = true;
};

/// Makes glibc serve large blocks from its heap instead of fresh mmap()s: every sample of an
/// unbounded type (a scan is 0.4-1.7 MB) allocates and frees buffers above the default mmap and
/// trim thresholds, so each one page-faults its memory in anew. Measured on loopback: 181x256
/// scans 7.6 -> 0.86 ms one way (median), 721x256 26.6 -> 2.0 ms. Idempotent; false if glibc
/// refused. The cost: freed memory up to 256 MB stays with the process.
bool ConfigureAllocatorForLargeSamples();

/// One message per problem of the config (empty when valid).
std::vector<std::string> Validate(const ParticipantConfig& config);

namespace detail {

/// Owns the DomainParticipant and its one Publisher and Subscriber. Writers and readers hold a
/// shared_ptr to it, so it is torn down (delete_contained_entities, then delete_participant)
/// only after the last of them is gone, whatever order the owner destroys things in.
class ParticipantCore {
  public:
    ParticipantCore(const ParticipantConfig& config, ProfilesSummary profiles);
    ~ParticipantCore();
    ParticipantCore(const ParticipantCore&) = delete;
    ParticipantCore& operator=(const ParticipantCore&) = delete;

    fdds::DomainParticipant& participant() { return *participant_; }
    fdds::Publisher& publisher() { return *publisher_; }
    fdds::Subscriber& subscriber() { return *subscriber_; }
    const ProfilesSummary& profiles() const { return profiles_; }
    const ParticipantConfig& config() const { return config_; }

    /// The topic `name` of the given type, created (and the type registered) on first use.
    /// Throws std::runtime_error when the name is already used with another type.
    fdds::Topic& GetTopic(std::string_view name, fdds::TypeSupport type);

  private:
    ParticipantConfig config_;
    ProfilesSummary profiles_;
    fdds::DomainParticipant* participant_ = nullptr;
    fdds::Publisher* publisher_ = nullptr;
    fdds::Subscriber* subscriber_ = nullptr;
    std::mutex mutex_;
    std::map<std::string, fdds::Topic*, std::less<>> topics_;
};

}  // namespace detail

/// A DDS domain participant created from an XML profile (deploy/dds/ariadne_profiles.xml).
/// Construction fails with std::runtime_error and a clear message (bad domain id, missing or
/// malformed profiles file, unknown profile, Fast DDS refusing the participant).
class Participant {
  public:
    explicit Participant(const ParticipantConfig& config);

    fdds::DomainParticipant& get() { return core_->participant(); }
    const ParticipantConfig& config() const { return core_->config(); }
    const ProfilesSummary& profiles() const { return core_->profiles(); }
    const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

  private:
    std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace ariadne::dds
