#!/usr/bin/env bash
# iso developer entry point (the README's Quick start calls it).
#   bash cmake/iso.sh demo   install what is missing, build iso_adjust, run it on examples/data/demo
#   bash cmake/iso.sh test   install what is missing, build, run the whole test suite (CTest summary)
#   bash cmake/iso.sh asan   the same tests as C++20 with ASan+UBSan (CI runs it after 'test')
#   bash cmake/iso.sh bench  build and run the micro-benchmarks
# Idempotent: packages already installed are not touched, an up-to-date build does nothing.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# colmap: only its command-line program, for the io tests that let COLMAP 3.8 read iso's models
# (tests/io/colmap_program_test.cpp; skipped without it).
PACKAGES=(build-essential cmake ninja-build libeigen3-dev libgeographiclib-dev libceres-dev
          doctest-dev libbenchmark-dev nlohmann-json3-dev colmap)

ensure_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "iso: installing ${missing[*]}" >&2
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
  fi
}

jobs=$(nproc 2>/dev/null || echo 2)
build() {  # $1 = preset, $2... = targets (default: all)
  if [ ! -f "build/$1/CMakeCache.txt" ]; then
    cmake --preset "$1" >&2
  fi
  local preset="$1"
  shift
  if [ $# -gt 0 ]; then
    cmake --build --preset "$preset" -j "$jobs" --target "$@"
  else
    cmake --build --preset "$preset" -j "$jobs"
  fi
}

cmd="${1:-demo}"
case "$cmd" in
  demo)
    ensure_packages
    build dev iso_adjust >&2
    ./build/dev/examples/adjust/iso_adjust examples/data/demo/project.json
    ;;
  test)
    ensure_packages
    build dev
    ctest --preset dev
    ;;
  asan)
    ensure_packages
    build asan
    ctest --preset asan
    ;;
  bench)
    ensure_packages
    build dev iso_bench
    ./build/dev/bench/iso_bench "${@:2}"
    ;;
  *)
    echo "usage: bash cmake/iso.sh demo|test|asan|bench" >&2
    exit 2
    ;;
esac
