#pragma once

// One Ariadne deployment in a NetnsLab: the discovery mode's profiles file and profile (written
// by deploy/dds/make-profiles.sh, as on a real robot), the Discovery Server when the mode needs
// one, and the environment every process gets (the variables the systemd units set).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "support/Netns.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

enum class Discovery { kMulticast, kUnicast, kDiscoveryServer };

inline std::string Name(Discovery mode) {
    switch (mode) {
        case Discovery::kMulticast: return "Multicast";
        case Discovery::kUnicast: return "UnicastPeers";
        case Discovery::kDiscoveryServer: return "DiscoveryServer";
    }
    return "?";
}

/// The Discovery Server listens on this port of the offboard host. A fixed port is safe: it is
/// bound inside the lab's own namespace, which nothing else uses.
inline constexpr int kDiscoveryServerPort = 11811;

class NetnsDeployment {
  public:
    /// Makes the lab, writes the mode's profiles into the test's data dir and, for the Discovery
    /// Server mode, starts `fast-discovery-server` on the offboard host. Without multicast
    /// discovery the bridge is told to drop multicast: those modes must work without it.
    NetnsDeployment(Discovery mode, int domain_id)
        : mode_(mode), domain_id_(domain_id), log_dir_(TestLogDir()) {
        const auto deploy = SourceDir() / "deploy" / "dds";
        profiles_file_ = deploy / "ariadne_profiles.xml";
        if (mode == Discovery::kMulticast) {
            profile_ = "udp";  // UDP only: shared memory would bypass the namespaces' links
            return;
        }
        lab_.SetMulticast(false);
        const auto dir = BinaryDir() / "test-data" / CurrentTestName();
        std::filesystem::create_directories(dir);
        profiles_file_ = dir / "profiles.xml";
        std::string command = (deploy / "make-profiles.sh").string();
        if (mode == Discovery::kUnicast) {
            profile_ = "unicast";
            command += " unicast";
            for (const auto& a : lab_.Addresses()) command += " " + a;
        } else {
            profile_ = "discovery_client";
            command += " discovery-client " + lab_.Address("offboard") + ":" +
                       std::to_string(kDiscoveryServerPort);
        }
        command += " --out " + profiles_file_.string() + " 2>&1";
        if (std::system(command.c_str()) != 0) {
            throw std::runtime_error("make-profiles.sh failed: " + command);
        }
        if (mode == Discovery::kDiscoveryServer) {
            server_ = std::make_unique<Process>(lab_.In(
                "offboard",
                ProcessSpec{"discovery-server",
                            "/usr/bin/fast-discovery-server",
                            {"-i", "0", "-l", lab_.Address("offboard"), "-p",
                             std::to_string(kDiscoveryServerPort)},
                            {},
                            log_dir_}));
            if (!server_->WaitForLine("Server is running", std::chrono::seconds(30))) {
                throw std::runtime_error("the Discovery Server did not start: " +
                                         server_->Describe());
            }
        }
    }

    /// "" while the Discovery Server (if any) runs, else what became of it: a dead server
    /// would fail only the participants started after its death, so tests check it at the end.
    std::string ServerProblem() {
        if (server_ == nullptr || server_->Running()) return {};
        return "the Discovery Server died: " + server_->Describe();
    }

    NetnsLab& lab() { return lab_; }
    Discovery mode() const { return mode_; }
    int domain() const { return domain_id_; }
    const std::string& profile() const { return profile_; }
    const std::filesystem::path& profiles_file() const { return profiles_file_; }

    /// What deploy/<host>/ariadne.env sets on a real host.
    std::vector<std::pair<std::string, std::string>> Env() const {
        return {{"ARIADNE_DOMAIN_ID", std::to_string(domain_id_)},
                {"ARIADNE_DDS_PROFILE", profile_},
                {"ARIADNE_DDS_PROFILES_FILE", profiles_file_.string()}};
    }

    /// An Ariadne executable of bin/ started on `host` with the deployment's environment.
    std::unique_ptr<Process> Start(const std::string& host, const std::string& name,
                                   const std::string& executable, std::vector<std::string> args) {
        return std::make_unique<Process>(lab_.In(host, HostSpec(name, executable, std::move(args))));
    }

    /// A host's launch script (deploy/<script>) on `host`, exactly as its systemd unit runs it:
    /// with an environment file this writes like a user would (deploy/ariadne.env.example), the
    /// component's flags in `args_variable` (e.g. ARIADNE_SENSOR_ARGS).
    std::unique_ptr<Process> StartLaunchScript(const std::string& host, const std::string& script,
                                               const std::string& args_variable,
                                               const std::string& args) {
        const auto dir = BinaryDir() / "test-data" / CurrentTestName();
        std::filesystem::create_directories(dir / "run");
        const auto env_file = dir / (host + ".env");
        std::ofstream env(env_file);
        env << "ARIADNE_DOMAIN_ID=" << domain_id_ << "\n";
        switch (mode_) {
            case Discovery::kMulticast:
                env << "ARIADNE_DISCOVERY=multicast\nARIADNE_DDS_PROFILE=udp\n";
                break;
            case Discovery::kUnicast: {
                env << "ARIADNE_DISCOVERY=unicast\nARIADNE_HOSTS=\"";
                for (const auto& a : lab_.Addresses()) env << a << " ";
                env << "\"\n";
                break;
            }
            case Discovery::kDiscoveryServer:
                env << "ARIADNE_DISCOVERY=discovery-server\nARIADNE_DISCOVERY_SERVER=\""
                    << lab_.Address("offboard") << ":" << kDiscoveryServerPort << "\"\n";
                break;
        }
        env << args_variable << "=\"" << args << "\"\n";
        env.close();
        return std::make_unique<Process>(lab_.In(
            host, ProcessSpec{host + "-launch",
                              SourceDir() / "deploy" / script,
                              {env_file.string()},
                              {{"ARIADNE_PREFIX", BinaryDir().string()},
                               {"RUNTIME_DIRECTORY", (dir / "run").string()}},
                              log_dir_}));
    }

    /// The same, on the machine's own network (outside every lab namespace).
    ProcessSpec HostSpec(const std::string& name, const std::string& executable,
                         std::vector<std::string> args) const {
        return ProcessSpec{name, BinaryDir() / "bin" / executable, std::move(args), Env(),
                           log_dir_};
    }

  private:
    NetnsLab lab_;
    Discovery mode_;
    int domain_id_;
    std::filesystem::path log_dir_;
    std::string profile_;
    std::filesystem::path profiles_file_;
    std::unique_ptr<Process> server_;
};

}  // namespace ariadne::test
