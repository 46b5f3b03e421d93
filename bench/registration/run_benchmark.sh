#!/usr/bin/env bash
# Runs the registration benchmark: ours (build/bin/bench_registration) and Open3D on the same
# exported inputs, both on one core (Open3D also with 2 threads for reference), then scores both
# results of every real pair with one evaluator (evaluate_registration.py: the error against every
# reference and a reference-free overlap measure on the full-resolution clouds). Prints markdown.
#   bench/registration/run_benchmark.sh [BUILD_DIR] [REPEAT]
set -euo pipefail
build=${1:-build}
repeat=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
export_dir=$(mktemp -d)
trap 'rm -rf "$export_dir"' EXIT
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name:[[:space:]]*//'), $(nproc) cores; $(date -u +%Y-%m-%d)"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/bin/bench_registration" --export "$export_dir" --repeat "$repeat"
OMP_NUM_THREADS=1 /usr/bin/python3 "$here/open3d_icp.py" "$export_dir" --repeat "$repeat" --save
OMP_NUM_THREADS=2 /usr/bin/python3 "$here/open3d_icp.py" "$export_dir" --repeat "$repeat"
/usr/bin/python3 "$here/evaluate_registration.py" "$export_dir"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
