#pragma once

// Reading what a run wrote: its JSON files and `ariadne evaluate`'s verdict on its folder.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

/// The JSON in `file`; discarded (is_discarded()) when the file is missing or not JSON.
inline nlohmann::json ReadJsonFile(const std::filesystem::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in, nullptr, false);
}

/// What `ariadne evaluate --world <world> --run <run>` printed and how it ended.
struct RunEvaluation {
    std::optional<int> status;  ///< exit status; empty when it did not end within 120 s
    nlohmann::json json;        ///< its stdout parsed; discarded when not JSON
    std::string describe;       ///< the process's Describe() for failure messages
};

/// Runs `ariadne evaluate` on a run folder, logging to `logs`, and waits up to 120 s.
inline RunEvaluation EvaluateRun(const std::string& world, const std::filesystem::path& run,
                                 const std::filesystem::path& logs) {
    Process evaluate(ProcessSpec{"evaluate",
                                 BinaryDir() / "bin" / "ariadne",
                                 {"evaluate", "--world", world, "--run", run.string()},
                                 {},
                                 logs});
    RunEvaluation result;
    result.status = evaluate.WaitForExit(std::chrono::seconds(120));
    result.json = nlohmann::json::parse(evaluate.Stdout(), nullptr, false);
    result.describe = evaluate.Describe();
    return result;
}

}  // namespace ariadne::test
