#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>

namespace ariadne::dds {

/// Removes the Fast DDS shared-memory files (/dev/shm/fastrtps_*) left by processes that died
/// without tearing down (SIGKILL, crash): a segment or port whose "_el" lock file nobody holds.
/// Files younger than `min_age` are kept (a process may be creating them right now).
/// The same rule as `fastdds shm clean`, without Python. Returns the number of files removed.
std::size_t RemoveZombieSharedMemory(std::chrono::seconds min_age = std::chrono::seconds(2),
                                     const std::filesystem::path& shm_dir = "/dev/shm");

}  // namespace ariadne::dds
