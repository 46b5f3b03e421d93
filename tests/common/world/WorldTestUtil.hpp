#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "world/WorldLoader.hpp"

namespace ariadne::world::test {

/// A fresh folder under the system temp dir for one test, removed at destruction.
class TempDir {
  public:
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        const std::string name = std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                                 std::to_string(std::random_device{}());
        path_ = std::filesystem::temp_directory_path() / ("ariadne_world_" + name);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    /// Writes text to a file in the folder and returns its path.
    std::filesystem::path Write(const std::string& name, const std::string& text) const {
        const auto file = path_ / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

  private:
    std::filesystem::path path_;
};

/// A closed 10 x 8 m room, 3 m high, starting the robot at (2, 2) facing east.
inline std::string RoomHeader(const std::string& extra_objects = "") {
    return "format: ariadne-world/1\n"
           "name: test_room\n"
           "robot:\n"
           "  start: [2.0, 2.0, 0]\n"
           "ceiling: 3.0\n"
           "objects:\n"
           "  - walls:\n"
           "      points: [[0, 0], [10, 0], [10, 8], [0, 8]]\n"
           "      closed: true\n"
           "      height: 3.0\n"
           "      thickness: 0.2\n" +
           extra_objects;
}

/// Loads YAML text as file "test.yaml" in dir.
inline WorldLoadResult Load(const std::string& yaml, const std::filesystem::path& dir = ".") {
    return LoadWorldText(yaml, dir, "test.yaml");
}

}  // namespace ariadne::world::test
