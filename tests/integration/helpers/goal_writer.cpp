// ariadne-test-goal-writer: a goal writer the loopback tests can kill. Waits until its writer
// matches the motor, optionally for SIGUSR1 (the test has seen the motor's side match too),
// writes one MotionGoal and then stays alive, asserting liveliness, until it is killed.
//   ariadne-test-goal-writer --goal 10,0,0 --id 1 --domain 7 [--go-signal]
// stdout: MATCHED, then SENT id=<id> wall=<epoch s>.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "SimSetup.hpp"
#include "conversions/DriveConversions.hpp"
#include "dds/DdsOptions.hpp"
#include "dds/Shutdown.hpp"
#include "dds/Writer.hpp"

namespace {
std::atomic<bool> g_go{false};
extern "C" void OnGo(int) { g_go.store(true); }
}  // namespace

int main(int argc, char** argv) {
    namespace dds = ariadne::dds;
    CLI::App app{"test helper: writes one motion goal, then lives until killed"};
    dds::ParticipantConfig config;
    config.name = "ariadne-test-goal-writer";
    dds::AddDdsOptions(app, config);
    std::string goal_text;
    ariadne::control::DriveGoal goal{1, {}, 0.0};
    double stamp_s = 0.0;
    bool go_signal = false;
    app.add_option("--goal", goal_text, "X,Y,YAW_DEG (map frame)")
        ->required()
        ->check(ariadne::components::motor::PoseValidator());
    app.add_option("--id", goal.id, "goal id");
    app.add_option("--speed", goal.max_speed_mps, "speed limit, m/s (0: the robot's)");
    app.add_option("--stamp", stamp_s, "sim time stamp of the goal, s");
    app.add_flag("--go-signal", go_signal, "after matching, write only on SIGUSR1");
    CLI11_PARSE(app, argc, argv);
    goal.T_map_goal = *ariadne::components::motor::ParsePose(goal_text);
    std::signal(SIGUSR1, OnGo);
    try {
        dds::InstallShutdownHandlers();
        dds::Participant participant(config);
        dds::Writer goals(participant, dds::topics::kMotionGoal);
        if (!goals.WaitForMatch(1, std::chrono::seconds(15))) {
            std::fprintf(stderr, "no motor matched within 15 s\n");
            return 1;
        }
        std::printf("MATCHED\n");
        std::fflush(stdout);
        while (go_signal && !g_go.load() && !dds::ShutdownRequested()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        if (!goals.Write(ariadne::conversions::ToIdl(goal, stamp_s))) return 1;
        const double wall =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        std::printf("SENT id=%llu wall=%.6f\n", static_cast<unsigned long long>(goal.id), wall);
        std::fflush(stdout);
        while (!dds::ShutdownRequested()) dds::SleepUnlessShutdown(std::chrono::milliseconds(100));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ariadne-test-goal-writer: %s\n", e.what());
        return 1;
    }
    return 0;
}
