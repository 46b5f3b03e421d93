#include "ProbeRoles.hpp"

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <thread>

#include "ProbeOutput.hpp"
#include "dds/Reader.hpp"
#include "dds/Shutdown.hpp"
#include "dds/Writer.hpp"

namespace ariadne::probe {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::atomic<bool> g_go{false};
extern "C" void OnGo(int) { g_go.store(true); }

template <class Kind>
dds::TopicDef<typename Kind::PubSubType> EchoTopic() {
    static const std::string name = std::string(Kind::kTopic.name) + "/echo";
    return {name};
}

// Wall time at which the latest sample of a kind was taken (decoding starts right after take).
template <class Kind>
std::atomic<double> g_taken_at{0.0};

template <class Kind>
dds::ReaderOptions<typename Kind::Sample, typename Kind::Value> DecodingOptions(
    std::string qos_profile = {}) {
    dds::ReaderOptions<typename Kind::Sample, typename Kind::Value> o;
    o.qos_profile = std::move(qos_profile);
    o.decode = [](const typename Kind::Sample& sample) {
        g_taken_at<Kind>.store(WallSeconds());
        return Kind::Decode(sample);
    };
    o.on_liveliness_changed = [](int alive) {
        Say("LIVELINESS topic={} alive={} wall={:.6f}", Kind::kTopic.name, alive, WallSeconds());
    };
    return o;
}

// ---------------------------------------------------------------- publisher

template <class Kind>
class TopicPublisher {
public:
    TopicPublisher(dds::Participant& participant, const ProbeOptions& options)
        : options_(options), writer_(participant, Kind::kTopic) {
        if (options.round_trip) {
            echo_ = std::make_unique<dds::Reader<typename Kind::PubSubType, typename Kind::Value>>(
                participant, EchoTopic<Kind>(), DecodingOptions<Kind>(std::string(Kind::kTopic.name)));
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
        for (const auto& m : options_.malformed) bad.push_back(m == "size" ? Corruption::kGridSize : Corruption::kNaN);
        const double rate_hz = options_.rate_hz.For(Kind::kName);
        const auto period = rate_hz > 0.0 ? std::chrono::duration<double>(1.0 / rate_hz)
                                          : std::chrono::duration<double>(0.0);
        const auto start = Clock::now();
        std::size_t bytes = 0, failed = 0;
        std::vector<double> rtt_ms, write_ms;
        const auto count = static_cast<std::uint64_t>(options_.count.For(Kind::kName));
        for (std::uint64_t i = 0; i < count && !dds::ShutdownRequested(); ++i) {
            std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(i)));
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
        Say("SENT topic={} count={} failed={} acked={} bytes={} seconds={:.6f} rtt_median_ms={:.4f} "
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

// ---------------------------------------------------------------- subscriber

template <class Kind>
class TopicSubscriber {
public:
    TopicSubscriber(dds::Participant& participant, const ProbeOptions& options)
        : options_(options), reader_(participant, Kind::kTopic, DecodingOptions<Kind>()),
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
                transport_ms_.push_back((to_s(r.meta.reception_time) - Kind::SentAt(r.value)) * 1e3);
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
            "reception_median_ms={:.4f} taken_median_ms={:.4f} rate_hz={:.2f} first_error=\"{}\" last_rejection=\"{}\"",
            Kind::kTopic.name, received_, counters.rejected, missing, duplicates_, unexpected_,
            mismatched_, counters.lost, lat.median_ms, lat.p95_ms, lat.max_ms,
            transport.median_ms, taken.median_ms, span > 0.0 ? static_cast<double>(received_) / span : 0.0, first_error_,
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

// ---------------------------------------------------------------- echo

template <class Kind>
class TopicEcho {
public:
    TopicEcho(dds::Participant& participant, const ProbeOptions& options)
        : options_(options), reader_(participant, Kind::kTopic),
          writer_(participant, EchoTopic<Kind>(), Kind::kTopic.name) {}

    bool WaitForMatch() {
        const milliseconds timeout(options_.match_timeout_ms);
        return reader_.WaitForMatch(1, timeout) && writer_.WaitForMatch(1, timeout);
    }

    /// Sends every sample back unchanged until shutdown or `timeout_ms` without data.
    bool Echo() {
        std::uint64_t echoed = 0;
        auto idle_since = Clock::now();
        while (!dds::ShutdownRequested() && Clock::now() - idle_since < milliseconds(options_.timeout_ms)) {
            for (auto& r : reader_.Wait(milliseconds(100))) {
                idle_since = Clock::now();
                if (writer_.Write(r.value)) ++echoed;
            }
        }
        Say("ECHOED topic={} count={}", Kind::kTopic.name, echoed);
        return true;
    }

private:
    const ProbeOptions& options_;
    dds::Reader<typename Kind::PubSubType> reader_;
    dds::Writer<typename Kind::PubSubType> writer_;
};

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
            if (role) threads.emplace_back([&] { if (!f(*role)) ok = false; });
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
    return app->add_option_function<std::vector<std::string>>(
                  name,
                  [&value, name](const std::vector<std::string>& items) {
                      for (const auto& item : items) {
                          const auto eq = item.find('=');
                          const std::string topic = eq == std::string::npos ? "" : item.substr(0, eq);
                          const std::string number = eq == std::string::npos ? item : item.substr(eq + 1);
                          if (!topic.empty() && topic != "scan" && topic != "odometry" && topic != "goal") {
                              throw CLI::ValidationError(name, "unknown topic '" + topic + "' in '" + item + "'");
                          }
                          double v = 0.0;
                          try {
                              std::size_t used = 0;
                              v = std::stod(number, &used);
                              if (used != number.size() || v < 0.0) throw std::invalid_argument(item);
                          } catch (const std::exception&) {
                              throw CLI::ValidationError(name, "'" + item + "' is not N or topic=N with N >= 0");
                          }
                          if (topic.empty()) value.all = v; else value.by_topic[topic] = v;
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
            ->check(CLI::Range(2, 100000))->capture_default_str();
        sub->add_option("--slices", o.params.slices, "scan slices")
            ->check(CLI::Range(2, 100000))->capture_default_str();
        sub->add_option("--match-timeout-ms", o.match_timeout_ms, "discovery timeout")
            ->check(CLI::PositiveNumber)->capture_default_str();
        sub->add_option("--timeout-ms", o.timeout_ms, "receive/acknowledge timeout")
            ->check(CLI::PositiveNumber)->capture_default_str();
    };
    CLI::App* pub = app.add_subcommand("pub", "publish checked samples");
    common(pub);
    AddPerTopic(pub, "--count", o.count, "good samples per topic, default 10");
    pub->add_option("--linger-ms", o.linger_ms, "stay alive after publishing (late readers)")
        ->check(CLI::NonNegativeNumber);
    AddPerTopic(pub, "--rate-hz", o.rate_hz, "samples per second per topic (0 = burst), default 10");
    pub->add_option("--malformed", o.malformed, "also send malformed samples: size, nan")
        ->delimiter(',')->check(CLI::IsMember({"size", "nan"}));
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
    Say("READY role={} domain={} profile={}", options.role == Role::kPublish ? "pub"
                                              : options.role == Role::kSubscribe ? "sub" : "echo",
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
