#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs the dependencies, builds, and runs the main job,
# `ariadne explore` on the built-in default world (castle_hall). Extra arguments go to explore.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${ARIADNE_BUILD_DIR:-$repo/build}
"$repo/deploy/install-deps.sh"
"$repo/deploy/build.sh"
exec "$build/bin/ariadne" explore "$@"
