#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ariadne::cli {

/// A component started by `ariadne explore`: fork/exec in its own process group (so a Ctrl-C at
/// the terminal reaches only `ariadne`, which shuts the children down in order), stdout/stderr
/// to a log file or inherited. The child gets SIGTERM if `ariadne` dies (PR_SET_PDEATHSIG); the
/// destructor ends a child still running (SIGTERM, then SIGKILL after a grace period).
class ChildProcess {
  public:
    /// Starts `executable args...` with stdout and stderr to `log` (empty: inherited); with
    /// pipe_stdout its stdout comes to ReadLines() instead. Throws std::runtime_error when the
    /// executable is missing or cannot be started.
    ChildProcess(std::string name, const std::filesystem::path& executable,
                 const std::vector<std::string>& args, const std::filesystem::path& log,
                 bool pipe_stdout = false);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    /// Exit status (128 + signal when killed) once it ended; nothing while it runs.
    std::optional<int> Poll();
    /// Sends `signal` to the child's process group (nothing when it has ended).
    void Signal(int signal);
    /// SIGTERM, wait up to `grace`, then SIGKILL; returns the exit status.
    int Terminate(std::chrono::milliseconds grace);

    /// The complete lines of piped stdout that arrived so far (non-blocking); at the end of
    /// the stream also an unterminated last line.
    std::vector<std::string> ReadLines();

    const std::string& name() const { return name_; }
    const std::filesystem::path& log() const { return log_; }

  private:
    std::string name_;
    std::filesystem::path log_;
    pid_t pid_ = -1;
    int stdout_fd_ = -1;
    std::string partial_;
    std::optional<int> status_;
};

/// A DDS domain id in 1..99 no other `ariadne explore` on this host holds (a lock file per id,
/// released with the object). The loopback tests lease 100..232 the same way.
class DomainReservation {
  public:
    DomainReservation();  ///< throws std::runtime_error when every id is taken
    ~DomainReservation();
    DomainReservation(const DomainReservation&) = delete;
    DomainReservation& operator=(const DomainReservation&) = delete;
    int id() const { return id_; }

  private:
    int fd_ = -1;
    int id_ = -1;
};

}  // namespace ariadne::cli
