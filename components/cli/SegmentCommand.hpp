#pragma once

namespace CLI {
class App;
}

namespace ariadne::components::cli {

/// Adds `ariadne segment SCAN_FILE [--out DIR]`: reads one scan (PLY or 3DTK uos), runs the
/// scan processing chain (lines, surfaces, floor/ceiling/walls, object boxes) and writes
/// DIR/segment.json and DIR/segment.png. Exit code 0 when processed and written, 1 when the
/// input was rejected or the files could not be written, 2 when the file could not be read.
void RegisterSegment(CLI::App& app);

}  // namespace ariadne::components::cli
