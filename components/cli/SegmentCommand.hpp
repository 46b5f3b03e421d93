#pragma once

namespace CLI {
class App;
}

namespace ariadne::components::cli {

/// Adds `ariadne segment SCAN_FILE [--out DIR] [--grid WxH]`: reads one scan, runs the scan
/// processing chain (lines, surfaces, floor/ceiling/walls, object boxes) and writes
/// DIR/segment.json and DIR/segment.png. Inputs: a uos `.3d` file with its `.pose` as Ariadne
/// writes it (`ariadne scan --uos`, a run's scans/: a "W x H" header, one line per cell with the
/// points in the robot frame and invalid cells at (0, 0, 0); the cells of Ariadne's scanner,
/// whose geometry --config may give); a uos file without header (a 3DTK recording: the grid is
/// --grid's or inferred, the rays start at the recording origin, --origin-height above the
/// floor); or a PLY cloud of one scan (robot frame, or world frame with --pose). --grid is
/// checked against the header and the point count. Exit code 0 when processed and written, 1
/// when the scan was rejected or the files could not be written, 2 when the input could not be
/// read or an option is wrong.
void RegisterSegment(CLI::App& app);

}  // namespace ariadne::components::cli
