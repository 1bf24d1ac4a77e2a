#!/usr/bin/env bash
# Configures and builds one flavour of Parallax.
#   build.sh [FLAVOUR] [GENERATOR]
# FLAVOUR:
#   release: RelWithDebInfo, the binary the README runs
#   asan:    Debug with AddressSanitizer + UndefinedBehaviorSanitizer
#   fuzz:    clang, the libFuzzer targets of tests/fuzz only (ASan + UBSan; docs/testing.md)
# GENERATOR:
#   ninja (default): Ninja, into build/<flavour>
#   make:            CMake's default generator (Unix Makefiles), into build/<flavour>-make:
#                    what `cmake -S . -B build && cmake --build build` uses. CI builds the
#                    asan flavour this way so that path stays working (scripts/test.sh).
set -euo pipefail
flavour="${1:-release}"
generator="${2:-ninja}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
case "$flavour" in
  release) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo) ;;
  asan)    flags=(-DCMAKE_BUILD_TYPE=Debug -DPARALLAX_SANITIZE=ON) ;;
  fuzz)    flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARALLAX_FUZZ=ON -DPARALLAX_TESTS=OFF
                 -DPARALLAX_BENCHMARKS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release, asan or fuzz)" >&2; exit 2 ;;
esac
case "$generator" in
  ninja) dir="$root/build/$flavour"; flags+=(-G Ninja) ;;
  make)  dir="$root/build/$flavour-make"; flags+=(-G "Unix Makefiles") ;;
  *) echo "build.sh: unknown generator '$generator' (ninja or make)" >&2; exit 2 ;;
esac
cmake -S "$root" -B "$dir" "${flags[@]}" >/dev/null
if [ "$flavour" = fuzz ]; then
  cmake --build "$dir" -j "$(nproc)" --target parallax_fuzzers
else
  cmake --build "$dir" -j "$(nproc)"
fi
