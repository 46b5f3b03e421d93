#include "ProbeRoles.hpp"

#include <csignal>
#include <stdexcept>

#include "ProbeEcho.hpp"
#include "ProbePublisher.hpp"
#include "ProbeSubscriber.hpp"

namespace ariadne::probe {
namespace {

using namespace detail;

std::atomic<bool> g_go{false};
extern "C" void OnGo(int) { g_go.store(true); }

// ---------------------------------------------------------------- running a role

template <template <class> class Role>
struct Roles {
    std::unique_ptr<Role<ScanKind>> scan;
    std::unique_ptr<Role<OdometryKind>> odometry;
    std::unique_ptr<Role<GoalKind>> goal;

    Roles(dds::Participant& p, const ProbeOptions& o) {
        for (const auto& t : o.topics) {
            if (t == "scan") scan = std::make_unique<Role<ScanKind>>(p, o);
            if (t == "odometry") odometry = std::make_unique<Role<OdometryKind>>(p, o);
            if (t == "goal") goal = std::make_unique<Role<GoalKind>>(p, o);
        }
    }
    template <class F>
    bool All(F&& f) {  // runs f on every role, each in its own thread; true when all are true
        std::atomic<bool> ok{true};
        std::vector<std::thread> threads;
        const auto launch = [&](auto& role) {
            if (role)
                threads.emplace_back([&] {
                    if (!f(*role)) ok = false;
                });
        };
        launch(scan);
        launch(odometry);
        launch(goal);
        for (auto& t : threads) t.join();
        return ok.load();
    }
};

bool MatchOrSay(bool matched, const char* role) {
    if (!matched) Say("ERROR {}: discovery did not complete within --match-timeout-ms", role);
    return matched;
}

}  // namespace

// Adds a per-topic option: "N" for every topic, "topic=N" for one, comma separated.
CLI::Option* AddPerTopic(CLI::App* app, const std::string& name, PerTopic& value,
                         const std::string& help) {
    return app
        ->add_option_function<std::vector<std::string>>(
            name,
            [&value, name](const std::vector<std::string>& items) {
                for (const auto& item : items) {
                    const auto eq = item.find('=');
                    const std::string topic = eq == std::string::npos ? "" : item.substr(0, eq);
                    const std::string number = eq == std::string::npos ? item : item.substr(eq + 1);
                    if (!topic.empty() && topic != "scan" && topic != "odometry" &&
                        topic != "goal") {
                        throw CLI::ValidationError(
                            name, "unknown topic '" + topic + "' in '" + item + "'");
                    }
                    double v = 0.0;
                    try {
                        std::size_t used = 0;
                        v = std::stod(number, &used);
                        if (used != number.size() || v < 0.0) throw std::invalid_argument(item);
                    } catch (const std::exception&) {
                        throw CLI::ValidationError(
                            name, "'" + item + "' is not N or topic=N with N >= 0");
                    }
                    if (topic.empty())
                        value.all = v;
                    else
                        value.by_topic[topic] = v;
                }
            },
            help + " (N, or topic=N, comma separated)")
        ->delimiter(',');
}

void AddProbeOptions(CLI::App& app, ProbeOptions& o) {
    const auto common = [&o](CLI::App* sub) {
        sub->add_option("--topic", o.topics, "topics, comma separated: scan, odometry, goal")
            ->delimiter(',')
            ->check(CLI::IsMember({"scan", "odometry", "goal"}))
            ->capture_default_str();
        sub->add_option("--points", o.params.points_per_slice, "scan points per slice")
            ->check(CLI::Range(2, 100000))
            ->capture_default_str();
        sub->add_option("--slices", o.params.slices, "scan slices")
            ->check(CLI::Range(2, 100000))
            ->capture_default_str();
        sub->add_option("--match-timeout-ms", o.match_timeout_ms, "discovery timeout")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        sub->add_option("--timeout-ms", o.timeout_ms, "receive/acknowledge timeout")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
    };
    CLI::App* pub = app.add_subcommand("pub", "publish checked samples");
    common(pub);
    AddPerTopic(pub, "--count", o.count, "good samples per topic, default 10");
    pub->add_option("--linger-ms", o.linger_ms, "stay alive after publishing (late readers)")
        ->check(CLI::NonNegativeNumber);
    AddPerTopic(pub, "--rate-hz", o.rate_hz,
                "samples per second per topic (0 = burst), default 10");
    pub->add_option("--malformed", o.malformed, "also send malformed samples: size, nan")
        ->delimiter(',')
        ->check(CLI::IsMember({"size", "nan"}));
    pub->add_flag("--go-signal", o.go_signal, "after matching, wait for SIGUSR1 to start");
    pub->add_flag("--round-trip", o.round_trip, "wait for each sample's echo and time it");
    pub->add_option("--readers", o.readers, "readers to wait for")->capture_default_str();
    pub->callback([&o] { o.role = Role::kPublish; });

    CLI::App* sub = app.add_subcommand("sub", "receive, count and check samples");
    common(sub);
    AddPerTopic(sub, "--expect", o.expect, "good samples to receive per topic, default 10");
    sub->add_option("--expect-rejected", o.expect_rejected, "malformed samples to see rejected")
        ->capture_default_str();
    sub->add_flag("!--no-verify", o.verify, "do not compare values");
    sub->callback([&o] { o.role = Role::kSubscribe; });

    CLI::App* echo = app.add_subcommand("echo", "send every sample back on <topic>/echo");
    common(echo);
    echo->callback([&o] { o.role = Role::kEcho; });
}

int Run(const ProbeOptions& options, const dds::ParticipantConfig& dds_config) {
    dds::InstallShutdownHandlers();
    if (options.go_signal) std::signal(SIGUSR1, OnGo);
    dds::Participant participant(dds_config);
    Say("READY role={} domain={} profile={}",
        options.role == Role::kPublish     ? "pub"
        : options.role == Role::kSubscribe ? "sub"
                                           : "echo",
        dds_config.domain_id, dds_config.profile);
    if (options.role == Role::kPublish) {
        Roles<TopicPublisher> roles(participant, options);
        if (!MatchOrSay(roles.All([](auto& r) { return r.WaitForMatch(); }), "pub")) return 1;
        Say("MATCHED role=pub");
        while (options.go_signal && !g_go.load() && !dds::ShutdownRequested()) {
            std::this_thread::sleep_for(milliseconds(2));
        }
        const bool ok = roles.All([](auto& r) { return r.Publish(); });
        if (options.linger_ms > 0) {
            Say("LINGER ms={}", options.linger_ms);
            dds::SleepUnlessShutdown(milliseconds(options.linger_ms));
        }
        return ok ? 0 : 1;
    }
    if (options.role == Role::kSubscribe) {
        Roles<TopicSubscriber> roles(participant, options);
        if (!MatchOrSay(roles.All([](auto& r) { return r.WaitForMatch(); }), "sub")) return 1;
        Say("MATCHED role=sub");
        return roles.All([](auto& r) { return r.Receive(); }) ? 0 : 1;
    }
    Roles<TopicEcho> roles(participant, options);
    if (!MatchOrSay(roles.All([](auto& r) { return r.WaitForMatch(); }), "echo")) return 1;
    Say("MATCHED role=echo");
    return roles.All([](auto& r) { return r.Echo(); }) ? 0 : 1;
}

}  // namespace ariadne::probe