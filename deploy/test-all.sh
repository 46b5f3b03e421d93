#!/usr/bin/env bash
# On a fresh Debian 12 machine: installs the dependencies, builds, and runs the whole test suite.
# This is the README's test command and exactly what CI (.ci/run) runs.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${ARIADNE_BUILD_DIR:-$repo/build}
"$repo/deploy/install-deps.sh"
"$repo/deploy/build.sh"
ctest --test-dir "$build" --output-on-failure --parallel "${ARIADNE_JOBS:-$(nproc)}" "$@"
