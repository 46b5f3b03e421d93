#include "support/TestPaths.hpp"

#include <cstdlib>

namespace ariadne::test {

std::filesystem::path SourceDir() { return ARIADNE_SOURCE_DIR; }

std::filesystem::path BinaryDir() { return ARIADNE_BINARY_DIR; }

std::optional<std::filesystem::path> RealScansDir() {
    std::filesystem::path dir = ARIADNE_SHARED_DIR;
    if (const char* env = std::getenv("ARIADNE_SHARED_DIR")) dir = env;
    dir /= "data/real-scans";
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
    return std::filesystem::weakly_canonical(dir, ec);
}

}  // namespace ariadne::test
