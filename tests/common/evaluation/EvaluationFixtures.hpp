#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::evaluation::test {

/// A closed 10 x 8 m room (walls 0.2 m thick centred on the outline, 3 m high, flat ceiling):
/// its free floor is [0.1, 9.9] x [0.1, 7.9] = 76.44 m^2. East of it, 0.4 m apart, a closed
/// side room without a door: free [10.6, 13.9] x [0.1, 7.9], unreachable from the start (2, 2).
inline std::string TwoRoomWorld(const std::string& extra_objects = "") {
    return "format: ariadne-world/1\n"
           "name: eval_room\n"
           "robot:\n"
           "  start: [2.0, 2.0, 0]\n"
           "ceiling: 3.0\n"
           "objects:\n"
           "  - walls: {name: room, points: [[0, 0], [10, 0], [10, 8], [0, 8]], closed: true,\n"
           "            height: 3.0, thickness: 0.2}\n"
           "  - walls: {name: side_room, points: [[10.5, 0], [14, 0], [14, 8], [10.5, 8]],\n"
           "            closed: true, height: 3.0, thickness: 0.2}\n" +
           extra_objects;
}

inline constexpr double kRoomFreeM2 = 9.8 * 7.8;

/// Loads YAML text (fails the test when it does not load).
inline world::World LoadOrDie(const std::string& yaml) {
    world::WorldLoadResult r = world::LoadWorldText(yaml, ".", "test.yaml");
    EXPECT_TRUE(r.ok()) << r.ErrorText();
    return r.ok() ? *r.world : world::World{};
}

/// An axis-aligned rectangle as a counter-clockwise ring.
inline geometry::Ring2 Rect(double x0, double y0, double x1, double y1) {
    return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// A polygon from an outer ring (CCW) and holes (given CCW, reversed here), all edges seen.
inline geometry::LabeledPolygon Polygon(const geometry::Ring2& outer,
                                        std::vector<geometry::Ring2> holes = {}) {
    geometry::LabeledPolygon p;
    p.outer.vertices = outer;
    p.outer.labels.assign(outer.size(), geometry::EdgeLabel::kSeen);
    for (geometry::Ring2& h : holes) {
        std::reverse(h.begin(), h.end());
        geometry::LabeledRing ring;
        ring.vertices = h;
        ring.labels.assign(h.size(), geometry::EdgeLabel::kSeen);
        p.holes.push_back(ring);
    }
    return p;
}

}  // namespace ariadne::evaluation::test
