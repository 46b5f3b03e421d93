#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>

#include "dds/SharedMemory.hpp"
#include "support/Process.hpp"

namespace ariadne::dds {
namespace {

void Touch(const std::filesystem::path& p) { std::ofstream(p) << "x"; }

TEST(SharedMemory, RemovesOnlyUnlockedFastDdsFiles) {
    const auto dir = test::TestLogDir();
    const std::string dead = "fastrtps_0123456789abcdef", live = "fastrtps_fedcba9876543210";
    for (const auto& f :
         {dead, dead + "_el", live, live + "_el", std::string("fastrtps_port7411"),
          std::string("fastrtps_port7411_el"), std::string("sem.fastrtps_port7411_mutex"),
          std::string("unrelated_el")}) {
        Touch(dir / f);
    }
    // A live process holds its lock (as Fast DDS does while the segment is in use).
    const int fd = ::open((dir / (live + "_el")).c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_SH), 0);
    EXPECT_EQ(RemoveZombieSharedMemory(std::chrono::seconds(0), dir), 5u);
    EXPECT_FALSE(std::filesystem::exists(dir / dead));
    EXPECT_FALSE(std::filesystem::exists(dir / (dead + "_el")));
    EXPECT_FALSE(std::filesystem::exists(dir / "fastrtps_port7411"));
    EXPECT_FALSE(std::filesystem::exists(dir / "sem.fastrtps_port7411_mutex"));
    EXPECT_TRUE(std::filesystem::exists(dir / live));
    EXPECT_TRUE(std::filesystem::exists(dir / (live + "_el")));
    EXPECT_TRUE(std::filesystem::exists(dir / "unrelated_el"));
    ::close(fd);
}

TEST(SharedMemory, KeepsFilesYoungerThanTheMinimumAge) {
    const auto dir = test::TestLogDir();
    Touch(dir / "fastrtps_0123456789abcdef");
    Touch(dir / "fastrtps_0123456789abcdef_el");
    EXPECT_EQ(RemoveZombieSharedMemory(std::chrono::seconds(60), dir), 0u);
    EXPECT_TRUE(std::filesystem::exists(dir / "fastrtps_0123456789abcdef"));
}

}  // namespace
}  // namespace ariadne::dds
