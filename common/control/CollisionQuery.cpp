#include "control/CollisionQuery.hpp"

namespace ariadne::control {

CollisionQuery MakeBoxListQuery(std::vector<NamedBox> boxes) {
    return [boxes =
                std::move(boxes)](const geometry::OrientedBox& body) -> std::optional<std::string> {
        for (const NamedBox& b : boxes) {
            if (geometry::Intersects(body, b.box)) return b.name;
        }
        return std::nullopt;
    };
}

}  // namespace ariadne::control
