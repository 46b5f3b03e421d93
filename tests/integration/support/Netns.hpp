#pragma once

// Network namespaces for the netns tests: one namespace per Ariadne host (robot, pc104,
// offboard) plus a "lan" namespace holding the bridge that joins them, all made and removed by
// the test itself (root only). Nothing touches the host's own network namespace.
#include <filesystem>
#include <string>
#include <vector>

#include "support/Process.hpp"

namespace ariadne::test {

/// Why netns tests cannot run here (not root, no `ip`, `ip netns add` refused), or "" when they
/// can. Tried once per process (it adds and deletes a probe namespace).
std::string NetnsUnavailableReason();

/// Skips the current test with the reason when network namespaces are not available.
#define ARIADNE_REQUIRE_NETNS()                                                              \
    do {                                                                                     \
        if (const std::string why = ::ariadne::test::NetnsUnavailableReason(); !why.empty()) \
            GTEST_SKIP() << "netns test skipped: " << why;                                   \
    } while (0)

/// Three (or more) hosts on a private /24 behind one bridge. Namespaces are named
/// ariadne-t<pid>-<n>-<host>, so that a later run can sweep what a killed run left (the pid is
/// dead). The destructor, and SIGINT/SIGTERM/SIGHUP, delete every namespace of the lab; the
/// processes started in them are the caller's (Process ends them).
class NetnsLab {
  public:
    /// Hosts get 10.77.<subnet>.<1 + index>; <subnet> differs between concurrent labs.
    /// Throws std::runtime_error (with the failing `ip` command and its output) on failure.
    explicit NetnsLab(std::vector<std::string> hosts = {"robot", "pc104", "offboard"});
    ~NetnsLab();
    NetnsLab(const NetnsLab&) = delete;
    NetnsLab& operator=(const NetnsLab&) = delete;

    const std::vector<std::string>& hosts() const { return hosts_; }
    std::string Namespace(const std::string& host) const;  ///< the host's namespace name
    std::string Address(const std::string& host) const;    ///< its IPv4 address on the lab LAN
    std::vector<std::string> Addresses() const;            ///< every host's, in host order

    /// `spec` run inside the host's namespace (`ip netns exec NS executable args...`).
    ProcessSpec In(const std::string& host, ProcessSpec spec) const;

    /// Takes the host's bridge port down (its link loses carrier: nothing in or out) / up again.
    void Cut(const std::string& host);
    void Restore(const std::string& host);

    /// Stops the bridge from forwarding multicast (a network without multicast) or lets it.
    void SetMulticast(bool forward);

  private:
    std::size_t Index(const std::string& host) const;
    std::string Port(const std::string& host) const;

    std::vector<std::string> hosts_;
    std::string prefix_;  ///< ariadne-t<pid>-<n>
    int subnet_ = 0;
};

/// Moves the calling thread into a host's namespace for its lifetime (setns), and back.
/// Sockets (and threads) created meanwhile belong to that namespace: a DDS participant created
/// inside the scope lives on the lab's LAN, not on the host's network.
class ScopedNetns {
  public:
    explicit ScopedNetns(const std::string& namespace_name);
    ~ScopedNetns();
    ScopedNetns(const ScopedNetns&) = delete;
    ScopedNetns& operator=(const ScopedNetns&) = delete;

  private:
    int original_fd_ = -1;
};

/// Runs `ip args...` in the host namespace; throws with the output when it fails.
void Ip(const std::vector<std::string>& args);

/// Deletes namespaces ariadne-t<pid>-* whose pid is no longer alive; returns how many.
int SweepStaleNamespaces();

}  // namespace ariadne::test
