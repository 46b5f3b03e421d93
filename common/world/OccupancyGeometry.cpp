#include "world/OccupancyGeometry.hpp"

#include <map>

#include "geometry/Angles.hpp"

namespace ariadne::world {
namespace {

// Maps pixel-corner coordinates (x to the right, y up from the map's lower-left corner, in
// pixels) to the world frame.
struct MapFrame {
    Eigen::Vector2d origin;
    double c, s, res;
    Eigen::Vector2d operator()(double x_px, double y_px) const {
        const double x = x_px * res;
        const double y = y_px * res;
        return origin + Eigen::Vector2d(c * x - s * y, s * x + c * y);
    }
};

MapFrame MakeFrame(const OccupancyMapSpec& spec) {
    const double yaw = geometry::DegToRad(spec.origin.z());
    return {spec.origin.head<2>(), std::cos(yaw), std::sin(yaw), spec.resolution_m};
}

PrismSolid Piece(const MapFrame& f, std::initializer_list<Eigen::Vector2d> corners_px, double h) {
    PrismSolid prism;
    for (const auto& c : corners_px) prism.outline.push_back(f(c.x(), c.y()));
    prism.z_min_m = 0.0;
    prism.z_max_m = h;
    return prism;
}

// Rectangles of occupied pixels: each row's runs, merged downwards with identical runs.
void AppendRectangles(const OccupancyMapSpec& spec, const MapFrame& f,
                      std::vector<PrismSolid>& out) {
    struct Open {
        int first_row;
        int last_row;
    };
    std::map<std::pair<int, int>, Open> open;  // run [c0, c1) -> rows it spans so far
    const auto flush = [&](const std::pair<int, int>& run, const Open& rows) {
        const double x0 = run.first, x1 = run.second;
        const double y_top = spec.height_px - rows.first_row;
        const double y_bottom = spec.height_px - rows.last_row - 1;
        out.push_back(
            Piece(f, {{x0, y_bottom}, {x1, y_bottom}, {x1, y_top}, {x0, y_top}}, spec.height_m));
    };
    for (int row = 0; row <= spec.height_px; ++row) {
        std::map<std::pair<int, int>, Open> next;
        for (int col = 0; row < spec.height_px && col < spec.width;) {
            if (!spec.occupied[static_cast<std::size_t>(row * spec.width + col)]) {
                ++col;
                continue;
            }
            const int c0 = col;
            while (col < spec.width &&
                   spec.occupied[static_cast<std::size_t>(row * spec.width + col)])
                ++col;
            const auto run = std::make_pair(c0, col);
            const auto it = open.find(run);
            if (it != open.end()) {
                next[run] = {it->second.first_row, row};
                open.erase(it);
            } else {
                next[run] = {row, row};
            }
        }
        for (const auto& [run, rows] : open) flush(run, rows);
        open = std::move(next);
    }
}

void AppendBridges(const OccupancyMapSpec& spec, const MapFrame& f, std::vector<PrismSolid>& out) {
    const auto occ = [&](int col, int row) {
        return spec.occupied[static_cast<std::size_t>(row * spec.width + col)] != 0;
    };
    const double h = 0.25;  // leg of the joining triangles, pixels
    for (int row = 0; row + 1 < spec.height_px; ++row) {
        for (int col = 0; col + 1 < spec.width; ++col) {
            const bool a = occ(col, row), b = occ(col + 1, row);
            const bool c = occ(col, row + 1), d = occ(col + 1, row + 1);
            const double X = col + 1.0;
            const double Y = spec.height_px - row - 1.0;  // shared corner, y up
            if (a && d && !b && !c) {                     // upper-left and lower-right occupied
                out.push_back(Piece(f, {{X, Y}, {X + h, Y}, {X, Y + h}}, spec.height_m));
                out.push_back(Piece(f, {{X, Y}, {X - h, Y}, {X, Y - h}}, spec.height_m));
            } else if (b && c && !a && !d) {  // upper-right and lower-left occupied
                out.push_back(Piece(f, {{X, Y}, {X, Y + h}, {X - h, Y}}, spec.height_m));
                out.push_back(Piece(f, {{X, Y}, {X, Y - h}, {X + h, Y}}, spec.height_m));
            }
        }
    }
}

}  // namespace

std::vector<PrismSolid> OccupancyPieces(const OccupancyMapSpec& spec) {
    std::vector<PrismSolid> pieces;
    const MapFrame f = MakeFrame(spec);
    AppendRectangles(spec, f, pieces);
    AppendBridges(spec, f, pieces);
    return pieces;
}

geometry::Ring2 OccupancyExtent(const OccupancyMapSpec& spec) {
    const MapFrame f = MakeFrame(spec);
    const double w = spec.width, h = spec.height_px;
    return {f(0, 0), f(w, 0), f(w, h), f(0, h)};
}

}  // namespace ariadne::world
