#pragma once

#include <gtest/gtest.h>

#include <string>

#include "world/WorldLoader.hpp"

namespace ariadne::laser_sim::test {

/// Loads a world from YAML text; fails the test (and returns an empty world) when it is refused.
inline world::World LoadWorld(const std::string& yaml) {
    const world::WorldLoadResult result = world::LoadWorldText(yaml, ".", "test.yaml");
    EXPECT_TRUE(result.ok()) << result.ErrorText();
    return result.ok() ? *result.world : world::World{};
}

/// A closed box room: inner faces at x = 0.1 and x = sx - 0.1, y = 0.1 and y = sy - 0.1
/// (walls 0.2 m thick centred on the rectangle), floor z = 0, ceiling z = height.
inline std::string BoxRoom(double sx, double sy, double height, const std::string& start,
                           const std::string& extra = "") {
    const std::string x = std::to_string(sx), y = std::to_string(sy), h = std::to_string(height);
    return "format: ariadne-world/1\nname: box_room\nrobot: {start: " + start + "}\nceiling: " + h +
           "\nobjects:\n  - walls: {points: [[0, 0], [" + x + ", 0], [" + x + ", " + y + "], [0, " +
           y + "]], closed: true, height: " + h + ", thickness: 0.2, name: walls}\n" + extra;
}

}  // namespace ariadne::laser_sim::test
