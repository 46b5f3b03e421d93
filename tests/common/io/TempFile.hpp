#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace ariadne::test {

/// A file under the system temp folder, unique per process and call, removed at scope exit.
class TempFile {
  public:
    TempFile(const std::string& name, const std::string& content) {
        static std::atomic<int> counter{0};
        dir_ = std::filesystem::temp_directory_path() /
               ("ariadne_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(dir_);
        path_ = dir_ / name;
        std::ofstream out(path_, std::ios::binary);
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
    }
    ~TempFile() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    const std::filesystem::path& path() const { return path_; }
    /// Writes another file beside this one (e.g. the .pose of a .3d).
    std::filesystem::path Sibling(const std::string& name, const std::string& content) const {
        const auto p = dir_ / name;
        std::ofstream out(p, std::ios::binary);
        out << content;
        return p;
    }

  private:
    std::filesystem::path dir_;
    std::filesystem::path path_;
};

/// Appends the raw bytes of a trivially copyable value (host order, little-endian here).
template <typename T>
void AppendBytes(std::string& s, T value) {
    s.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace ariadne::test
