#include "support/Netns.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <regex>
#include <stdexcept>

namespace ariadne::test {
namespace {

namespace fs = std::filesystem;

fs::path IpBinary() {
    for (const char* candidate : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
        if (::access(candidate, X_OK) == 0) return candidate;
    }
    return {};
}

struct Output {
    int status = -1;
    std::string text;
};

// Runs `ip args...` (stdout + stderr captured). Our own arguments only: no shell quoting needed.
Output RunIp(const std::vector<std::string>& args) {
    std::string command = IpBinary().string();
    for (const auto& a : args) command += " " + a;
    command += " 2>&1";
    Output out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        out.text = "popen failed: " + std::string(std::strerror(errno));
        return out;
    }
    std::array<char, 512> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out.text += buffer.data();
    const int raw = ::pclose(pipe);
    out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return out;
}

// ---- deletion on SIGINT/SIGTERM/SIGHUP: precomputed argv, fork + execv only (signal-safe) ----

constexpr std::size_t kMaxNamespaces = 64;
constexpr std::size_t kNameLength = 96;
char g_ip_path[256] = {};
char g_namespaces[kMaxNamespaces][kNameLength] = {};
std::atomic<bool> g_used[kMaxNamespaces] = {};
std::mutex g_registry_mutex;

void DeleteNamespaceSignalSafe(const char* name) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        char netns[] = "netns", del[] = "del";
        char* argv[] = {g_ip_path, netns, del, const_cast<char*>(name), nullptr};
        ::execv(g_ip_path, argv);
        ::_exit(127);
    }
    if (pid > 0) ::waitpid(pid, nullptr, 0);
}

extern "C" void DeleteLabsAndDie(int signal) {
    for (std::size_t i = 0; i < kMaxNamespaces; ++i) {
        if (g_used[i].load()) DeleteNamespaceSignalSafe(g_namespaces[i]);
    }
    ::signal(signal, SIG_DFL);
    ::raise(signal);
}

void Register(const std::string& name) {
    std::lock_guard lock(g_registry_mutex);
    static std::once_flag handlers;
    std::call_once(handlers, [] {
        std::snprintf(g_ip_path, sizeof g_ip_path, "%s", IpBinary().c_str());
        for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, DeleteLabsAndDie);
    });
    for (std::size_t i = 0; i < kMaxNamespaces; ++i) {
        if (!g_used[i].load()) {
            std::snprintf(g_namespaces[i], kNameLength, "%s", name.c_str());
            g_used[i].store(true);
            return;
        }
    }
}

void Unregister(const std::string& name) {
    std::lock_guard lock(g_registry_mutex);
    for (std::size_t i = 0; i < kMaxNamespaces; ++i) {
        if (g_used[i].load() && name == g_namespaces[i]) g_used[i].store(false);
    }
}

void AddNamespace(const std::string& name) {
    Register(name);  // first: a signal between the two steps still deletes it
    Ip({"netns", "add", name});
    Ip({"-n", name, "link", "set", "lo", "up"});
}

void DeleteNamespace(const std::string& name) {
    (void)RunIp({"netns", "del", name});  // best effort: it may not have been made yet
    Unregister(name);
}

}  // namespace

void Ip(const std::vector<std::string>& args) {
    const Output out = RunIp(args);
    if (out.status != 0) {
        std::string command = "ip";
        for (const auto& a : args) command += " " + a;
        throw std::runtime_error("`" + command + "` failed (status " + std::to_string(out.status) +
                                 "): " + out.text);
    }
}

int SweepStaleNamespaces() {
    if (IpBinary().empty()) return 0;
    const Output list = RunIp({"netns", "list"});
    static const std::regex kOurs(R"(^(ariadne-t(\d+)-\d+-[a-z0-9]+))");
    int swept = 0;
    std::size_t start = 0;
    while (start < list.text.size()) {
        const std::size_t end = list.text.find('\n', start);
        const std::string line = list.text.substr(start, end - start);
        start = end == std::string::npos ? list.text.size() : end + 1;
        std::smatch m;
        if (!std::regex_search(line, m, kOurs)) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(m[2].str()));
        if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // its run is still alive
        if (RunIp({"netns", "del", m[1].str()}).status == 0) ++swept;
    }
    return swept;
}

std::string NetnsUnavailableReason() {
    static const std::string reason = []() -> std::string {
        if (::geteuid() != 0) {
            return "needs root to create network namespaces (running as uid " +
                   std::to_string(::geteuid()) + "); run the netns label as root";
        }
        if (IpBinary().empty()) return "no `ip` executable (install iproute2)";
        SweepStaleNamespaces();
        const std::string probe = "ariadne-t" + std::to_string(::getpid()) + "-0-probe";
        const Output add = RunIp({"netns", "add", probe});
        if (add.status != 0) {
            return "`ip netns add` is not permitted here (" + add.text +
                   "); a container needs CAP_SYS_ADMIN and a writable /run/netns";
        }
        const Output veth = RunIp({"-n", probe, "link", "add", "name", "va", "type", "veth", "peer",
                                   "name", "vb"});
        const Output bridge = RunIp({"-n", probe, "link", "add", "name", "br", "type", "bridge"});
        (void)RunIp({"netns", "del", probe});
        if (veth.status != 0) return "cannot create veth pairs: " + veth.text;
        if (bridge.status != 0) return "cannot create bridges: " + bridge.text;
        return {};
    }();
    return reason;
}

NetnsLab::NetnsLab(std::vector<std::string> hosts) : hosts_(std::move(hosts)) {
    static std::atomic<int> labs{0};
    const int n = ++labs;
    prefix_ = "ariadne-t" + std::to_string(::getpid()) + "-" + std::to_string(n);
    // Namespaces isolate the labs anyway; distinct subnets keep logs unambiguous.
    subnet_ = static_cast<int>((static_cast<unsigned>(::getpid()) * 7u + static_cast<unsigned>(n)) %
                               250u) + 1;
    const std::string lan = prefix_ + "-lan";
    try {
        AddNamespace(lan);
        // No IGMP snooping: multicast is flooded to every port whose mcast_flood is on.
        Ip({"-n", lan, "link", "add", "name", "br0", "type", "bridge", "mcast_snooping", "0"});
        Ip({"-n", lan, "link", "set", "br0", "up"});
        for (const auto& host : hosts_) {
            const std::string ns = Namespace(host);
            AddNamespace(ns);
            Ip({"-n", lan, "link", "add", "name", Port(host), "type", "veth", "peer", "name",
                "eth0", "netns", ns});
            Ip({"-n", lan, "link", "set", Port(host), "master", "br0"});
            Ip({"-n", lan, "link", "set", Port(host), "up"});
            Ip({"-n", ns, "addr", "add", Address(host) + "/24", "dev", "eth0"});
            Ip({"-n", ns, "link", "set", "eth0", "up"});
        }
    } catch (...) {
        for (const auto& host : hosts_) DeleteNamespace(Namespace(host));
        DeleteNamespace(lan);
        throw;
    }
}

NetnsLab::~NetnsLab() {
    for (const auto& host : hosts_) DeleteNamespace(Namespace(host));
    DeleteNamespace(prefix_ + "-lan");
}

std::size_t NetnsLab::Index(const std::string& host) const {
    for (std::size_t i = 0; i < hosts_.size(); ++i) {
        if (hosts_[i] == host) return i;
    }
    throw std::invalid_argument("no host '" + host + "' in this netns lab");
}

std::string NetnsLab::Namespace(const std::string& host) const {
    return prefix_ + "-" + hosts_[Index(host)];
}

std::string NetnsLab::Port(const std::string& host) const {
    std::string port = std::to_string(Index(host));
    port.insert(port.begin(), 'p');  // not "p" + ...: GCC 12 -Wrestrict false positive
    return port;
}

std::string NetnsLab::Address(const std::string& host) const {
    return "10.77." + std::to_string(subnet_) + "." + std::to_string(Index(host) + 1);
}

std::vector<std::string> NetnsLab::Addresses() const {
    std::vector<std::string> out;
    for (const auto& host : hosts_) out.push_back(Address(host));
    return out;
}

ProcessSpec NetnsLab::In(const std::string& host, ProcessSpec spec) const {
    std::vector<std::string> args{"netns", "exec", Namespace(host), spec.executable.string()};
    args.insert(args.end(), spec.args.begin(), spec.args.end());
    spec.executable = IpBinary();
    spec.args = std::move(args);
    return spec;
}

void NetnsLab::Cut(const std::string& host) {
    Ip({"-n", prefix_ + "-lan", "link", "set", Port(host), "down"});
}

void NetnsLab::Restore(const std::string& host) {
    Ip({"-n", prefix_ + "-lan", "link", "set", Port(host), "up"});
}

void NetnsLab::SetMulticast(bool forward) {
    for (const auto& host : hosts_) {
        Ip({"-n", prefix_ + "-lan", "link", "set", "dev", Port(host), "type", "bridge_slave",
            "mcast_flood", forward ? "on" : "off"});
    }
}

ScopedNetns::ScopedNetns(const std::string& namespace_name) {
    original_fd_ = ::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
    const std::string path = "/run/netns/" + namespace_name;
    const int target = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (original_fd_ < 0 || target < 0) {
        const std::string error = std::strerror(errno);
        if (original_fd_ >= 0) ::close(original_fd_);
        if (target >= 0) ::close(target);
        throw std::runtime_error("cannot open network namespace " + path + ": " + error);
    }
    const int rc = ::setns(target, CLONE_NEWNET);
    const int error = errno;
    ::close(target);
    if (rc != 0) {
        ::close(original_fd_);
        throw std::runtime_error("setns into " + namespace_name + " failed: " +
                                 std::strerror(error));
    }
}

ScopedNetns::~ScopedNetns() {
    if (::setns(original_fd_, CLONE_NEWNET) != 0) {
        std::fprintf(stderr, "ScopedNetns: could not return to the original namespace: %s\n",
                     std::strerror(errno));
        std::abort();  // going on would run the rest of the test in the wrong network
    }
    ::close(original_fd_);
}

}  // namespace ariadne::test
