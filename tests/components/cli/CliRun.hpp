#pragma once
// Running the `ariadne` executable from a test, shared by the command tests in this folder.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

/// What one `ariadne` run left: its exit status (-1 when it did not exit in time) and output.
struct CliOutcome {
    int status = -1;
    std::string out;
    std::string err;
};

/// Runs `ariadne args...` from the build's bin/ and waits up to `timeout` for it to exit; a run
/// that does not exit in time fails the test (the process is killed by Process' destructor).
inline CliOutcome RunAriadne(std::vector<std::string> args, std::chrono::seconds timeout) {
    Process p(
        ProcessSpec{"ariadne", BinaryDir() / "bin" / "ariadne", std::move(args), {}, TestLogDir()});
    const auto status = p.WaitForExit(timeout);
    EXPECT_TRUE(status) << p.Describe();
    return {status.value_or(-1), p.Stdout(), p.Stderr()};
}

}  // namespace ariadne::test
