#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ariadne::test {

/// How to start one process.
struct ProcessSpec {
    std::string name;  ///< label for messages and log file names
    std::filesystem::path executable;
    std::vector<std::string> args;                         ///< without argv[0]
    std::vector<std::pair<std::string, std::string>> env;  ///< added to (or replacing) ours
    std::filesystem::path log_dir;                         ///< <name>.out / <name>.err go here
};

/// A real executable started as a separate process (fork/exec) in its own process group, with
/// stdout/stderr captured to files. The destructor ends the whole group (SIGTERM, then SIGKILL
/// after a grace period) also when a test fails half-way, reaps it and removes the Fast DDS
/// shared-memory files a killed process leaves behind. If the test process itself dies, the
/// kernel kills the child (PR_SET_PDEATHSIG).
class Process {
  public:
    explicit Process(ProcessSpec spec);  ///< throws std::runtime_error when it cannot start
    ~Process();
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    /// Waits until a line of stdout contains `text`; returns that line, or nullopt on timeout or
    /// when the process exited without printing it.
    std::optional<std::string> WaitForLine(const std::string& text,
                                           std::chrono::milliseconds timeout);

    /// Waits for the process to exit; its exit status (128 + signal when killed), or nullopt.
    std::optional<int> WaitForExit(std::chrono::milliseconds timeout);

    bool Running();
    void Signal(int signal);
    /// SIGKILL to the whole group, then reap.
    void Kill();

    pid_t pid() const { return pid_; }
    std::string Stdout() const;
    std::string Stderr() const;
    /// Name, command line, state and the tails of stdout/stderr: for failure messages.
    std::string Describe() const;

  private:
    void Reap(bool block);
    void Stop();

    ProcessSpec spec_;
    std::filesystem::path out_path_, err_path_;
    pid_t pid_ = -1;
    std::chrono::steady_clock::time_point started_;
    std::optional<int> exit_status_;
    bool killed_ = false;
};

/// key=value fields of a probe line (values may be "quoted"), e.g. RESULT lines.
std::map<std::string, std::string> ParseFields(const std::string& line);

/// A DDS domain id no other running test holds (a lock file per id), so tests run in parallel
/// under ctest -j. Ids come from 100..232, starting at a hash of the test's name.
class DomainLease {
  public:
    explicit DomainLease(const std::string& test_name);
    ~DomainLease();
    DomainLease(const DomainLease&) = delete;
    DomainLease& operator=(const DomainLease&) = delete;
    int id() const { return id_; }

  private:
    int fd_ = -1;
    int id_ = -1;
};

/// `args` with "--domain <the lease's id>" appended: a component's command line on the domain.
inline std::vector<std::string> WithDomain(std::vector<std::string> args,
                                           const DomainLease& domain) {
    args.push_back("--domain");
    args.push_back(std::to_string(domain.id()));
    return args;
}

/// BinaryDir()/test-logs/<suite>.<test>, created empty: where a test's processes log.
std::filesystem::path TestLogDir();

/// Name of the running gtest test, "Suite.Test".
std::string CurrentTestName();

/// BinaryDir()/test-data/<suite>.<test>/<name> (the test's own folder when name is empty),
/// removed if it exists and created empty unless `create` is false (for a program that must
/// create its output folder itself): files a test writes and reads back, which TestLogDir()
/// would not keep (every process spec that names it empties it).
std::filesystem::path TestDataDir(const std::string& name = {}, bool create = true);

}  // namespace ariadne::test
