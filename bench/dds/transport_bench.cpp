// DDS transport benchmark: two real processes (ariadne-dds-probe) on this host, RELIABLE, the
// production QoS profiles. One-way latency is write() call -> value in the reader's hands
// (deserialised, validated, converted), from the system clock both processes share; losses are
// counted per sample index. Prints a markdown table for docs/benchmarks.md.
//   bench_dds_transport [--quick]
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::bench {
namespace {

using namespace std::chrono_literals;
using test::ParseFields;
using test::Process;
using test::ProcessSpec;

struct Case {
    std::string label;    // what the row measures
    std::string profile;  // default (SHM + UDP) or udp
    std::string topic;    // scan, odometry
    int points = 181;
    int count = 50;
    double rate_hz = 10.0;    // 0 = burst (throughput)
    bool round_trip = false;  // pub waits for an echo of each sample
};

ProcessSpec Probe(const std::string& name, const std::vector<std::string>& args, int domain) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--domain", std::to_string(domain)});
    return {name,
            test::BinaryDir() / "bin" / "ariadne-dds-probe",
            a,
            {},
            test::BinaryDir() / "bench-logs" / "dds"};
}

std::string Num(const std::map<std::string, std::string>& f, const std::string& key) {
    const auto it = f.find(key);
    return it == f.end() ? "?" : it->second;
}

void Run(const Case& c, int domain) {
    const std::string count = std::to_string(c.count);
    const std::vector<std::string> common{
        "--topic",       c.topic,
        "--points",      std::to_string(c.points),
        "--slices",      "256",
        "--dds-profile", c.profile,
        "--timeout-ms",  c.rate_hz == 0.0 && c.topic == "odometry" ? "5000" : "60000"};
    std::vector<std::string> pub_args{
        "pub", "--count", count, "--rate-hz", std::to_string(c.rate_hz), "--go-signal"};
    pub_args.insert(pub_args.end(), common.begin(), common.end());
    std::vector<std::string> peer_args{c.round_trip ? "echo" : "sub"};
    if (!c.round_trip) peer_args.insert(peer_args.end(), {"--expect", count, "--no-verify"});
    if (c.round_trip) pub_args.push_back("--round-trip");
    peer_args.insert(peer_args.end(), common.begin(), common.end());
    if (c.round_trip) peer_args.back() = "3000";  // echo: idle timeout

    Process peer(Probe(c.label + "-peer", peer_args, domain));
    Process pub(Probe(c.label + "-pub", pub_args, domain));
    if (!peer.WaitForLine("MATCHED", 20s) || !pub.WaitForLine("MATCHED", 20s)) {
        std::printf("| %s | no match: %s |\n", c.label.c_str(),
                    (peer.Describe() + pub.Describe()).c_str());
        return;
    }
    pub.Signal(SIGUSR1);
    const auto sent = pub.WaitForLine("SENT", 120s);
    const auto fields = sent ? ParseFields(*sent) : std::map<std::string, std::string>{};
    const double bytes = sent ? std::stod(Num(fields, "bytes")) : 0.0;
    if (c.round_trip) {
        std::printf(
            "| %s | %s | %s B | %s | RTT median %s / p95 %s / max %s ms | | failed writes %s |\n",
            c.label.c_str(), c.profile.c_str(), Num(fields, "bytes").c_str(), count.c_str(),
            Num(fields, "rtt_median_ms").c_str(), Num(fields, "rtt_p95_ms").c_str(),
            Num(fields, "rtt_max_ms").c_str(), Num(fields, "failed").c_str());
        return;
    }
    const auto result = peer.WaitForLine("RESULT", 120s);
    if (!result) {
        std::printf("| %s | no result: %s |\n", c.label.c_str(), peer.Describe().c_str());
        return;
    }
    auto r = ParseFields(*result);
    const double rate = std::stod(Num(r, "rate_hz"));
    std::printf(
        "| %s | %s | %.0f B | %s | %s / %s / %s ms | %.1f/s, %.1f MB/s | %s lost (%s received) |\n",
        c.label.c_str(), c.profile == "default" ? "SHM (default)" : "UDP only", bytes,
        count.c_str(), Num(r, "lat_median_ms").c_str(), Num(r, "lat_p95_ms").c_str(),
        Num(r, "lat_max_ms").c_str(), rate, rate * bytes / 1e6, Num(r, "missing").c_str(),
        Num(r, "received").c_str());
    std::fflush(stdout);
}

std::string LoadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

}  // namespace
}  // namespace ariadne::bench

int main(int argc, char** argv) {
    using ariadne::bench::Case;
    const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
    const int n = quick ? 4 : 1;  // --quick divides the counts
    std::vector<Case> cases;
    for (const std::string profile : {"default", "udp"}) {
        cases.push_back({"scan 181x256, 10 Hz", profile, "scan", 181, 100 / n, 10.0});
        cases.push_back({"scan 721x256, 10 Hz", profile, "scan", 721, 50 / n, 10.0});
        cases.push_back({"scan 181x256, burst", profile, "scan", 181, 200 / n, 0.0});
        cases.push_back({"scan 721x256, burst", profile, "scan", 721, 100 / n, 0.0});
        cases.push_back({"scan 181x256, echo", profile, "scan", 181, 50 / n, 10.0, true});
        cases.push_back({"odometry, 100 Hz", profile, "odometry", 181, 500 / n, 100.0});
        cases.push_back({"odometry, burst", profile, "odometry", 181, 20000 / n, 0.0});
    }
    ariadne::test::DomainLease domain("bench_dds_transport");
    std::printf("load average at start: %s\n\n", ariadne::bench::LoadAverage().c_str());
    std::printf(
        "| case | transport | sample | samples | one-way latency median / p95 / max | "
        "throughput | losses |\n|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) ariadne::bench::Run(c, domain.id());
    std::printf("\nload average at end: %s\n", ariadne::bench::LoadAverage().c_str());
    return 0;
}
