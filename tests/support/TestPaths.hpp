#pragma once

#include <filesystem>
#include <optional>

namespace ariadne::test {

/// The project's source folder (for deploy/worlds, deploy/dds and test fixtures).
std::filesystem::path SourceDir();

/// The build folder (executables live in BinaryDir()/bin).
std::filesystem::path BinaryDir();

/// ../shared/data/real-scans beside the checkout, or nullopt where the folder is absent.
/// Tests that need it call GTEST_SKIP() with a message that says so.
std::optional<std::filesystem::path> RealScansDir();

}  // namespace ariadne::test

/// Skips the current test, saying why, when ../shared/data/real-scans is absent.
#define ARIADNE_REQUIRE_REAL_SCANS(var)                                                      \
    const auto var##_opt = ::ariadne::test::RealScansDir();                                  \
    if (!var##_opt) {                                                                        \
        GTEST_SKIP() << "skipped: ../shared/data/real-scans is absent beside the checkout"; \
    }                                                                                        \
    const std::filesystem::path var = *var##_opt
