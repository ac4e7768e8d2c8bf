#!/usr/bin/env bash
# Installs every Debian 12 package skidloc needs to build, run and test.
# Idempotent: when every package is already installed nothing is updated or installed, and
# `apt-get update` only runs when something is missing. Works as root or through sudo.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git
  # MRPT 2.5: the modules skidloc links, its command-line tools and its datasets
  libmrpt-obs-dev libmrpt-maps-dev libmrpt-poses-dev libmrpt-system-dev
  libmrpt-containers-dev libmrpt-rtti-dev libmrpt-io-dev libmrpt-serialization-dev
  libmrpt-math-dev libmrpt-config-dev libmrpt-random-dev
  mrpt-apps mrpt-common
  # math, maps, middleware
  libeigen3-dev liboctomap-dev octomap-tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # recordings of real robots (`skidloc import`): ROS 2 bags (sqlite3), ROS 1 bags
  libsqlite3-dev librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libtf2-msgs-dev
  # CLI, JSON, tests, benchmarks, plots
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
  # loopback-only network namespaces for DDS tests
  iproute2 util-linux
  # peak-memory measurement in scripts/bench_replay_memory.sh
  time
  # JSON in scripts/results.sh and scripts/velocity_error_check.sh
  jq
  # run-by-run statistics in scripts/compare_variants.sh
  python3
  # libFuzzer with ASan/UBSan: scripts/fuzz.sh (CI runs its bounded mode)
  clang libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup.sh: all ${#PACKAGES[@]} required Debian packages are installed; nothing to do."
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
  else
    echo "setup.sh: missing packages (${missing[*]}) and not root, and sudo is not available" >&2
    exit 1
  fi
fi

echo "setup.sh: installing ${#missing[@]} missing package(s): ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup.sh: done."
