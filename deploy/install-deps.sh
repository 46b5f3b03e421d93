#!/usr/bin/env bash
# Installs every Debian 12 package that Ariadne's build, tests and benchmarks need.
# Idempotent and non-interactive; apt only, nothing else is downloaded.
#   deploy/install-deps.sh            build + tests + benchmarks
#   deploy/install-deps.sh --runtime  only what the built programs need to run (for robot hosts)
set -euo pipefail

runtime_only=0
for arg in "$@"; do
  case "$arg" in
    --runtime) runtime_only=1 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown argument '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

build_pkgs=(
  build-essential cmake pkg-config git ninja-build
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools libtinyxml2-dev
  libeigen3-dev libceres-dev libopencv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev libassimp-dev libyaml-cpp-dev libnanoflann-dev libpolyclipping-dev
  libcli11-dev libspdlog-dev nlohmann-json3-dev
  iproute2 procps
)
bench_pkgs=(python3 python3-numpy python3-open3d valgrind)
runtime_pkgs=(
  libfastrtps2.9 fastdds-tools libtinyxml2-9 libceres3 libopencv-imgcodecs406 libembree3-3 libassimp5
  libyaml-cpp0.7 libpolyclipping22 libspdlog1.10 iproute2
)

if ((runtime_only)); then pkgs=("${runtime_pkgs[@]}"); else pkgs=("${build_pkgs[@]}" "${bench_pkgs[@]}"); fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps.sh: all ${#pkgs[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
echo "install-deps.sh: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
