#!/usr/bin/env bash
# Configures and builds Ariadne into ./build (or $ARIADNE_BUILD_DIR). Warnings are errors.
#   deploy/build.sh [extra cmake -D options]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${ARIADNE_BUILD_DIR:-$repo/build}
jobs=${ARIADNE_JOBS:-$(nproc)}
generator=()
command -v ninja >/dev/null && [ ! -f "$build/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S "$repo" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DARIADNE_WERROR=ON "$@"
cmake --build "$build" --parallel "$jobs"
