#include "support/Process.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "dds/SharedMemory.hpp"
#include "support/TestPaths.hpp"

extern char** environ;

namespace ariadne::test {
namespace {

using Clock = std::chrono::steady_clock;

std::string ReadFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string Tail(const std::string& text, std::size_t lines) {
    if (text.empty()) return text;  // (substr(1) below would throw)
    std::size_t pos = text.size();
    for (std::size_t n = 0; n <= lines && pos > 0; ++n) {
        pos = text.rfind('\n', pos - 1);
        if (pos == std::string::npos) return text;
    }
    return text.substr(pos + 1);
}

// The environment of the child: ours, with spec.env added or replaced.
std::vector<std::string> ChildEnvironment(const ProcessSpec& spec) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        bool replaced = false;
        for (const auto& [key, value] : spec.env) replaced |= entry.rfind(key + "=", 0) == 0;
        if (!replaced) env.push_back(entry);
    }
    for (const auto& [key, value] : spec.env) env.push_back(key + "=" + value);
    return env;
}

}  // namespace

Process::Process(ProcessSpec spec) : spec_(std::move(spec)) {
    std::filesystem::create_directories(spec_.log_dir);
    out_path_ = spec_.log_dir / (spec_.name + ".out");
    err_path_ = spec_.log_dir / (spec_.name + ".err");
    // Everything the child needs is prepared before fork(): after it only async-signal-safe calls.
    std::vector<std::string> args{spec_.executable.string()};
    args.insert(args.end(), spec_.args.begin(), spec_.args.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env = ChildEnvironment(spec_);
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out < 0 || err < 0 || null < 0)
        throw std::runtime_error("cannot open logs in " + spec_.log_dir.string());
    const pid_t parent = ::getpid();
    started_ = Clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
        ::setpgid(0, 0);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
        ::dup2(null, STDIN_FILENO);
        ::dup2(out, STDOUT_FILENO);
        ::dup2(err, STDERR_FILENO);
        ::execve(argv[0], argv.data(), envp.data());
        const char msg[] = "exec failed\n";
        (void)!::write(STDERR_FILENO, msg, sizeof(msg) - 1);
        ::_exit(127);
    }
    ::close(out);
    ::close(err);
    ::close(null);
    if (pid_ < 0)
        throw std::runtime_error("fork failed for " + spec_.name + ": " + std::strerror(errno));
    ::setpgid(pid_, pid_);  // also here: no race with the first Signal()
}

Process::~Process() { Stop(); }

void Process::Reap(bool block) {
    if (exit_status_ || pid_ <= 0) return;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, block ? 0 : WNOHANG);
    if (r != pid_) return;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    killed_ |= WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

bool Process::Running() {
    Reap(false);
    return !exit_status_;
}

void Process::Signal(int signal) {
    if (Running()) ::kill(-pid_, signal);
}

void Process::Kill() {
    if (Running()) ::kill(-pid_, SIGKILL);
    Reap(true);
    // Anything left in the group (grandchildren) goes too.
    ::kill(-pid_, SIGKILL);
    killed_ = true;
}

void Process::Stop() {
    if (pid_ <= 0) return;
    if (Running()) {
        ::kill(-pid_, SIGTERM);
        if (!WaitForExit(std::chrono::milliseconds(3000))) Kill();
    }
    ::kill(-pid_, SIGKILL);  // stray members of the group, if any
    if (killed_) {
        // RemoveZombieSharedMemory spares lock files younger than kMinAge (a live process may be
        // creating them): let the killed process's own files reach that age first.
        constexpr auto kMinAge = std::chrono::seconds(1);
        const auto age = Clock::now() - started_;
        if (age < kMinAge + std::chrono::milliseconds(100)) {
            std::this_thread::sleep_for(kMinAge + std::chrono::milliseconds(100) - age);
        }
        dds::RemoveZombieSharedMemory(kMinAge);
    }
}

std::optional<int> Process::WaitForExit(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Running()) {
        if (Clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return exit_status_;
}

std::optional<std::string> Process::WaitForLine(const std::string& text,
                                                std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (true) {
        const bool running = Running();  // before reading: a last line printed at exit counts
        const std::string out = Stdout();
        if (const auto at = out.find(text); at != std::string::npos) {
            const auto begin = out.rfind('\n', at);
            const auto end = out.find('\n', at);
            return out.substr(begin == std::string::npos ? 0 : begin + 1,
                              end == std::string::npos
                                  ? std::string::npos
                                  : end - (begin == std::string::npos ? 0 : begin + 1));
        }
        if (!running || Clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

std::string Process::Stdout() const { return ReadFile(out_path_); }
std::string Process::Stderr() const { return ReadFile(err_path_); }

std::string Process::Describe() const {
    std::ostringstream s;
    s << "\n--- process '" << spec_.name << "' (pid " << pid_ << "): " << spec_.executable.string();
    for (const auto& a : spec_.args) s << ' ' << a;
    s << "\n    state: "
      << (exit_status_ ? "exited with status " + std::to_string(*exit_status_) : "running")
      << "\n--- stdout (tail of " << out_path_.string() << "):\n"
      << Tail(Stdout(), 30) << "\n--- stderr (tail of " << err_path_.string() << "):\n"
      << Tail(Stderr(), 30) << "\n";
    return s.str();
}

std::map<std::string, std::string> ParseFields(const std::string& line) {
    std::map<std::string, std::string> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        const auto eq = line.find('=', i);
        const auto space = line.find(' ', i);
        if (eq == std::string::npos || (space != std::string::npos && space < eq)) {
            i = space == std::string::npos ? line.size() : space;  // a word without '='
            continue;
        }
        const std::string key = line.substr(i, eq - i);
        std::size_t end;
        if (eq + 1 < line.size() && line[eq + 1] == '"') {
            end = line.find('"', eq + 2);
            if (end == std::string::npos) end = line.size();
            fields[key] = line.substr(eq + 2, end - eq - 2);
            ++end;
        } else {
            end = line.find(' ', eq);
            if (end == std::string::npos) end = line.size();
            fields[key] = line.substr(eq + 1, end - eq - 1);
        }
        i = end;
    }
    return fields;
}

DomainLease::DomainLease(const std::string& test_name) {
    constexpr int kFirst = 100, kLast = 232;
    const int span = kLast - kFirst + 1;
    const int start =
        static_cast<int>(std::hash<std::string>{}(test_name) % static_cast<std::size_t>(span));
    for (int k = 0; k < span; ++k) {
        const int id = kFirst + (start + k) % span;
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
    throw std::runtime_error("no free DDS domain id in 100..232 for " + test_name);
}

DomainLease::~DomainLease() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

std::string CurrentTestName() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (info == nullptr) return "no-test";
    return std::string(info->test_suite_name()) + "." + info->name();
}

std::filesystem::path TestDataDir(const std::string& name, bool create) {
    auto dir = BinaryDir() / "test-data" / CurrentTestName();
    if (!name.empty()) dir /= name;
    std::filesystem::remove_all(dir);
    if (create) std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path TestLogDir() {
    const auto dir = BinaryDir() / "test-logs" / CurrentTestName();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace ariadne::test
