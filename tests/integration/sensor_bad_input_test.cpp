// ariadne-sensor refuses bad options with a clear message and a non-zero exit, before DDS.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

struct Outcome {
    int status;
    std::string err;
};

Outcome RunSensor(std::vector<std::string> args) {
    Process p(ProcessSpec{
        "sensor", BinaryDir() / "bin" / "ariadne-sensor", std::move(args), {}, TestLogDir()});
    const auto status = p.WaitForExit(60s);
    EXPECT_TRUE(status) << p.Describe();
    return {status.value_or(-1), p.Stderr() + p.Stdout()};
}

TEST(SensorBadInput, UnknownBackend) {
    const Outcome o = RunSensor({"--backend", "laser"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--backend"));
    EXPECT_THAT(o.err, HasSubstr("laser"));
    EXPECT_THAT(o.err, HasSubstr("sim"));
}

TEST(SensorBadInput, ReplayWithoutDirOrWithAnEmptyOne) {
    Outcome o = RunSensor({"--backend", "replay"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--backend replay needs --dir DIR"));
    o = RunSensor({"--backend", "replay", "--dir", TestLogDir().string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("no scanNNN.3d files"));
}

TEST(SensorBadInput, UnknownWorldListsTheAvailableOnes) {
    const Outcome o = RunSensor({"--backend", "sim", "--world", "atlantis"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--world: "));
    EXPECT_THAT(o.err, HasSubstr("atlantis"));
    EXPECT_THAT(o.err, HasSubstr("small_room"));
    const Outcome missing = RunSensor({"--backend", "sim"});
    EXPECT_EQ(missing.status, 2);
    EXPECT_THAT(missing.err, HasSubstr("needs --world"));
}

TEST(SensorBadInput, OptionsOfTheOtherBackendAndBadValues) {
    Outcome o = RunSensor({"--backend", "sim", "--world", "small_room", "--dir", "/tmp"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--dir: not an option of --backend sim"));
    o = RunSensor({"--backend", "sim", "--world", "small_room", "--time-scale", "-1"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("time"));
    o = RunSensor({"--backend", "sim", "--world", "small_room", "--config", "/nonexistent.yaml"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--config: "));
    EXPECT_THAT(o.err, HasSubstr("/nonexistent.yaml"));
}

}  // namespace
}  // namespace ariadne::test
