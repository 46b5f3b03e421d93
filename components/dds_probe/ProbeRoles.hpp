#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ProbeData.hpp"
#include "dds/Participant.hpp"

namespace ariadne::probe {

enum class Role { kPublish, kSubscribe, kEcho };

/// A number for every topic, with per-topic overrides: "--count 300,scan=4" means 4 scans and
/// 300 of every other topic.
struct PerTopic {
    double all = 0.0;
    std::map<std::string, double> by_topic;
    double For(const std::string& topic) const {
        const auto it = by_topic.find(topic);
        return it == by_topic.end() ? all : it->second;
    }
};

/// Everything the probe's command line sets.
struct ProbeOptions {
    Role role = Role::kPublish;
    std::vector<std::string> topics{"scan"};  ///< scan, odometry, goal
    ProbeParams params;
    PerTopic count{10, {}};              ///< pub: good samples per topic
    int linger_ms = 0;                   ///< pub: stay alive this long after publishing
    PerTopic rate_hz{10, {}};            ///< pub: samples per second per topic, 0 = burst
    std::vector<std::string> malformed;  ///< pub: corruptions to send too: size, nan
    bool go_signal = false;              ///< pub: after matching, wait for SIGUSR1
    bool round_trip = false;             ///< pub: wait for each sample's echo, time it
    std::size_t readers = 1;             ///< pub: readers to wait for per topic
    int match_timeout_ms = 10000;        ///< pub/sub/echo: discovery must finish by then
    PerTopic expect{10, {}};             ///< sub: good samples to receive per topic
    std::uint64_t expect_rejected = 0;   ///< sub: malformed samples to see rejected
    int timeout_ms = 20000;              ///< sub/echo: give up (and fail) after this
    bool verify = true;                  ///< sub: compare every value
};

/// Registers the pub, sub and echo subcommands on app, filling options.
void AddProbeOptions(CLI::App& app, ProbeOptions& options);

/// Runs the chosen role; returns the exit status (0 ok, 1 samples missing/wrong).
int Run(const ProbeOptions& options, const dds::ParticipantConfig& dds_config);

}  // namespace ariadne::probe
