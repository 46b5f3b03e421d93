#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ProbeData.hpp"
#include "dds/Participant.hpp"

namespace ariadne::probe {

enum class Role { kPublish, kSubscribe, kEcho };

/// Everything the probe's command line sets.
struct ProbeOptions {
    Role role = Role::kPublish;
    std::vector<std::string> topics{"scan"};  ///< scan, odometry, goal
    ProbeParams params;
    std::uint64_t count = 10;                 ///< pub: good samples per topic
    std::optional<std::uint64_t> scan_count;  ///< pub: good scans (scans are big), default count
    int linger_ms = 0;                        ///< pub: stay alive this long after publishing
    double rate_hz = 10.0;                    ///< pub: samples per second per topic, 0 = burst
    std::vector<std::string> malformed;       ///< pub: corruptions to send too: size, nan
    bool go_signal = false;                   ///< pub: after matching, wait for SIGUSR1
    bool round_trip = false;                  ///< pub: wait for each sample's echo, time it
    std::size_t readers = 1;                  ///< pub: readers to wait for per topic
    int match_timeout_ms = 10000;             ///< pub/sub/echo: discovery must finish by then
    std::uint64_t expect = 10;                ///< sub: good samples to receive per topic
    std::optional<std::uint64_t> scan_expect; ///< sub: good scans to receive, default expect
    std::uint64_t expect_rejected = 0;        ///< sub: malformed samples to see rejected
    int timeout_ms = 20000;                   ///< sub/echo: give up (and fail) after this
    bool verify = true;                       ///< sub: compare every value
};

/// Samples to send (pub) or expect (sub) on the topic of `kind_name`.
std::uint64_t CountFor(const ProbeOptions& options, const std::string& kind_name);

/// Registers the pub, sub and echo subcommands on app, filling options.
void AddProbeOptions(CLI::App& app, ProbeOptions& options);

/// Runs the chosen role; returns the exit status (0 ok, 1 samples missing/wrong).
int Run(const ProbeOptions& options, const dds::ParticipantConfig& dds_config);

}  // namespace ariadne::probe
