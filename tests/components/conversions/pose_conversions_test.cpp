#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

TEST(PoseConversions, PoseRoundTripIsExact) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1e4, 1e4);
    for (int i = 0; i < 1000; ++i) {
        const geometry::Pose2 p{d(rng), d(rng), d(rng) * 1e-3};
        const geometry::Pose2 back = FromIdl(ToIdl(p));
        EXPECT_EQ(back.x_m, p.x_m);
        EXPECT_EQ(back.y_m, p.y_m);
        EXPECT_EQ(back.yaw_rad, p.yaw_rad);
    }
}

TEST(PoseConversions, TimeRoundTripIsExactAndChecked) {
    for (double t : {0.0, 3.4, 1e-9, 86400.123456789, 1e9}) {
        EXPECT_EQ(FromIdlTime(ToIdlTime(t)), t);
        EXPECT_TRUE(CheckStamp(ToIdlTime(t), "stamp").empty());
    }
    EXPECT_NE(CheckStamp(ToIdlTime(-1.0), "stamp").find("stamp must be"), std::string::npos);
    EXPECT_FALSE(CheckStamp(ToIdlTime(std::nan("")), "stamp").empty());
    EXPECT_FALSE(CheckStamp(ToIdlTime(std::numeric_limits<double>::infinity()), "s").empty());
}

TEST(PoseConversions, NonFinitePoseIsNamed) {
    idl::Pose2D p = ToIdl({1.0, 2.0, 0.5});
    EXPECT_TRUE(CheckFinite(p, "target").empty());
    p.yaw_rad(std::nan(""));
    EXPECT_EQ(CheckFinite(p, "target"), "target is not finite");
}

}  // namespace
}  // namespace ariadne::conversions
