#include "ChildProcess.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>

namespace ariadne::cli {

namespace {

int StatusOf(int raw) {
    if (WIFEXITED(raw)) return WEXITSTATUS(raw);
    if (WIFSIGNALED(raw)) return 128 + WTERMSIG(raw);
    return 1;
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::filesystem::path& executable,
                           const std::vector<std::string>& args, const std::filesystem::path& log,
                           bool pipe_stdout)
    : name_(std::move(name)), log_(log) {
    if (::access(executable.c_str(), X_OK) != 0) {
        throw std::runtime_error(executable.string() + " is missing or not executable (build it: " +
                                 "ninja " + executable.filename().string() + ")");
    }
    int log_fd = -1;
    if (!log.empty()) {
        log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (log_fd < 0) throw std::runtime_error("cannot write " + log.string() + ": " + std::strerror(errno));
    }
    std::vector<std::string> argv_text = {executable.string()};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    int pipe_fds[2] = {-1, -1};
    if (pipe_stdout && ::pipe2(pipe_fds, O_CLOEXEC) != 0) {
        throw std::runtime_error("pipe failed for " + name_ + ": " + std::strerror(errno));
    }
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed for " + name_ + ": " + std::strerror(errno));
    if (pid_ == 0) {
        ::setpgid(0, 0);
        ::prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (::getppid() != parent) ::_exit(127);
        if (log_fd >= 0) {
            ::dup2(log_fd, STDOUT_FILENO);
            ::dup2(log_fd, STDERR_FILENO);
        }
        if (pipe_fds[1] >= 0) ::dup2(pipe_fds[1], STDOUT_FILENO);
        // The parent ignores nothing we need; restore default signal handling for the child.
        ::signal(SIGINT, SIG_DFL);
        ::signal(SIGTERM, SIG_DFL);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::setpgid(pid_, pid_);
    if (log_fd >= 0) ::close(log_fd);
    if (pipe_fds[1] >= 0) {
        ::close(pipe_fds[1]);
        stdout_fd_ = pipe_fds[0];
        ::fcntl(stdout_fd_, F_SETFL, ::fcntl(stdout_fd_, F_GETFL) | O_NONBLOCK);
    }
}

std::vector<std::string> ChildProcess::ReadLines() {
    std::vector<std::string> lines;
    if (stdout_fd_ < 0) return lines;
    char buffer[4096];
    bool ended = false;
    while (true) {
        const ssize_t n = ::read(stdout_fd_, buffer, sizeof(buffer));
        if (n > 0) {
            partial_.append(buffer, static_cast<std::size_t>(n));
            continue;
        }
        ended = n == 0;
        break;
    }
    std::size_t start = 0;
    for (std::size_t nl; (nl = partial_.find('\n', start)) != std::string::npos; start = nl + 1) {
        lines.push_back(partial_.substr(start, nl - start));
    }
    partial_.erase(0, start);
    if (ended && !partial_.empty()) {
        lines.push_back(partial_);
        partial_.clear();
    }
    return lines;
}

ChildProcess::~ChildProcess() {
    if (!status_) Terminate(std::chrono::milliseconds(3000));
    if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

std::optional<int> ChildProcess::Poll() {
    if (status_ || pid_ <= 0) return status_;
    int raw = 0;
    const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
    if (r == pid_) status_ = StatusOf(raw);
    return status_;
}

void ChildProcess::Signal(int signal) {
    if (!Poll()) ::kill(-pid_, signal);
}

int ChildProcess::Terminate(std::chrono::milliseconds grace) {
    if (Poll()) return *status_;
    Signal(SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    while (!Poll() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!Poll()) {
        ::kill(-pid_, SIGKILL);
        int raw = 0;
        if (::waitpid(pid_, &raw, 0) == pid_) status_ = StatusOf(raw);
        if (!status_) status_ = 128 + SIGKILL;
    }
    return *status_;
}

DomainReservation::DomainReservation() {
    constexpr int kFirst = 1, kLast = 99;
    std::random_device seed;
    const int start = static_cast<int>(seed() % (kLast - kFirst + 1));
    for (int k = 0; k <= kLast - kFirst; ++k) {
        const int id = kFirst + (start + k) % (kLast - kFirst + 1);
        const std::string path = "/tmp/ariadne-dds-domain-" + std::to_string(id) + ".lock";
        const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) continue;
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
            fd_ = fd;
            id_ = id;
            return;
        }
        ::close(fd);
    }
    throw std::runtime_error("no free DDS domain id in 1..99 (every lock /tmp/ariadne-dds-domain-*.lock is held)");
}

DomainReservation::~DomainReservation() {
    if (fd_ >= 0) ::close(fd_);
}

}  // namespace ariadne::cli
