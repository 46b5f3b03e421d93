#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"

namespace ariadne::control {

/// Asks the world whether the robot's true body (a box in the world frame, z from the floor to
/// the robot's height) touches an object; returns the name of one object it touches, or nothing.
/// The world module provides the real one; the simulator only calls it.
using CollisionQuery =
    std::function<std::optional<std::string>(const geometry::OrientedBox& footprint_true)>;

/// An object of a test or hand-made world: its name and its box (world frame).
struct NamedBox {
    std::string name;
    geometry::OrientedBox box;
};

/// A query over a list of boxes (copied in): the first box that intersects the body in 3D,
/// z ranges included, so a box entirely above the robot does not collide.
CollisionQuery MakeBoxListQuery(std::vector<NamedBox> boxes);

}  // namespace ariadne::control
