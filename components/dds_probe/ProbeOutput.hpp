#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace ariadne::probe {

/// Prints one line to stdout and flushes (the test harness waits for lines), thread-safe.
template <class... Args>
void Say(fmt::format_string<Args...> format, Args&&... args) {
    static std::mutex mutex;
    const std::string line = fmt::format(format, std::forward<Args>(args)...);
    std::lock_guard lock(mutex);
    std::fputs(line.c_str(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

/// Median, 95th percentile and maximum of a set of latencies, ms (0 when empty).
struct LatencyStats {
    double median_ms = 0.0;
    double p95_ms = 0.0;
    double max_ms = 0.0;
};

inline LatencyStats Summarize(std::vector<double> ms) {
    LatencyStats s;
    if (ms.empty()) return s;
    std::sort(ms.begin(), ms.end());
    const auto at = [&](double q) {
        return ms[std::min(ms.size() - 1,
                           static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1) + 0.5))];
    };
    s.median_ms = at(0.5);
    s.p95_ms = at(0.95);
    s.max_ms = ms.back();
    return s;
}

}  // namespace ariadne::probe
