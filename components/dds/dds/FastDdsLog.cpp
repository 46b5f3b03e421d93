#include "dds/FastDdsLog.hpp"

#include <spdlog/spdlog.h>

#include <deque>
#include <fastdds/dds/log/Log.hpp>
#include <memory>
#include <mutex>

namespace ariadne::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

std::mutex g_mutex;
std::deque<std::string> g_errors;  // the latest ones, bounded

class SpdlogConsumer : public fdds::LogConsumer {
  public:
    void Consume(const fdds::Log::Entry& entry) override {
        const char* category = entry.context.category ? entry.context.category : "fastdds";
        if (entry.kind == fdds::Log::Kind::Error) {
            spdlog::error("[Fast DDS {}] {}", category, entry.message);
            std::lock_guard lock(g_mutex);
            g_errors.push_back(std::string(category) + ": " + entry.message);
            if (g_errors.size() > 32) g_errors.pop_front();
        } else if (entry.kind == fdds::Log::Kind::Warning) {
            spdlog::warn("[Fast DDS {}] {}", category, entry.message);
        } else {
            spdlog::debug("[Fast DDS {}] {}", category, entry.message);
        }
    }
};

}  // namespace

void RouteFastDdsLog() {
    static std::once_flag once;
    std::call_once(once, [] {
        fdds::Log::ClearConsumers();
        fdds::Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
        fdds::Log::SetVerbosity(fdds::Log::Kind::Warning);
    });
}

std::vector<std::string> TakeFastDdsErrors() {
    fdds::Log::Flush();
    std::lock_guard lock(g_mutex);
    std::vector<std::string> errors(g_errors.begin(), g_errors.end());
    g_errors.clear();
    return errors;
}

}  // namespace ariadne::dds
