#include "dds/SharedMemory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <regex>
#include <string>
#include <vector>

namespace ariadne::dds {
namespace {

// True when some live process holds the lock (Fast DDS keeps it flock-ed while in use).
bool IsLocked(const std::filesystem::path& lock_file) {
    const int fd = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return true;  // cannot tell: keep it
    const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
    if (!locked) ::flock(fd, LOCK_UN);
    ::close(fd);
    return locked;
}

bool OldEnough(const std::filesystem::path& file, std::chrono::seconds min_age) {
    std::error_code ec;
    const auto written = std::filesystem::last_write_time(file, ec);
    if (ec) return false;
    return std::filesystem::file_time_type::clock::now() - written >= min_age;
}

}  // namespace

std::size_t RemoveZombieSharedMemory(std::chrono::seconds min_age,
                                     const std::filesystem::path& shm_dir) {
    // Segments: fastrtps_<16 hex>, lock fastrtps_<16 hex>_el. Ports: fastrtps_port<N>, lock
    // fastrtps_port<N>_el, mutex sem.fastrtps_port<N>_mutex.
    static const std::regex kLock(R"(^fastrtps_([0-9a-f]{16}|port\d{1,5})_el$)");
    std::error_code ec;
    std::vector<std::filesystem::path> locks;
    for (const auto& entry : std::filesystem::directory_iterator(shm_dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (std::regex_match(name, kLock)) locks.push_back(entry.path());
    }
    std::size_t removed = 0;
    for (const auto& lock : locks) {
        if (!OldEnough(lock, min_age) || IsLocked(lock)) continue;
        const std::string base =
            lock.filename().string().substr(0, lock.filename().string().size() - 3);
        for (const auto& file : {lock, shm_dir / base, shm_dir / ("sem." + base + "_mutex")}) {
            if (std::filesystem::remove(file, ec)) ++removed;
        }
    }
    return removed;
}

}  // namespace ariadne::dds
