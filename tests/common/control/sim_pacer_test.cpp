#include <gtest/gtest.h>

#include <cmath>

#include "control/SimPacer.hpp"
#include "control/Watchdog.hpp"

namespace ariadne::control {
namespace {

TEST(SimPacer, ScalesSimulatedTimeAgainstTheWallClock) {
    SimPacer ten(10.0);
    ten.Anchor(100.0, 5.0);
    EXPECT_DOUBLE_EQ(ten.WallTimeFor(110.0), 6.0);  // 10 s of sim time in 1 s of wall time
    EXPECT_DOUBLE_EQ(ten.SleepFor(110.0, 5.5), 0.5);
    EXPECT_DOUBLE_EQ(ten.SleepFor(110.0, 7.0), 0.0);  // late: no sleep, catch up
    SimPacer real(1.0);
    real.Anchor(0.0, 0.0);
    EXPECT_DOUBLE_EQ(real.SleepFor(0.02, 0.0), 0.02);
    SimPacer fast(0.0);
    fast.Anchor(0.0, 3.0);
    EXPECT_DOUBLE_EQ(fast.SleepFor(1e6, 3.0), 0.0);
}

TEST(SimPacer, TimeScaleValidation) {
    EXPECT_TRUE(ValidateTimeScale(0.0).empty());
    EXPECT_TRUE(ValidateTimeScale(20.0).empty());
    EXPECT_FALSE(ValidateTimeScale(-1.0).empty());
    EXPECT_FALSE(ValidateTimeScale(std::nan("")).empty());
}

TEST(Watchdog, ExpiresOnlyWhenArmedAndSilent) {
    Watchdog w(0.15);
    EXPECT_FALSE(w.Expired(100.0));  // not armed
    w.Arm(1.0);
    EXPECT_FALSE(w.Expired(1.15));
    EXPECT_TRUE(w.Expired(1.151));
    w.Kick(1.1);
    EXPECT_FALSE(w.Expired(1.2));
    w.Kick(0.5);  // a stale sign of life does not move the deadline back
    EXPECT_TRUE(w.Expired(1.26));
    w.Disarm();
    EXPECT_FALSE(w.Expired(10.0));
}

}  // namespace
}  // namespace ariadne::control
