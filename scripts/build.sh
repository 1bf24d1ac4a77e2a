#!/usr/bin/env bash
# Configures and builds one flavour of Parallax into build/<flavour>.
#   release: RelWithDebInfo, the binary the README runs
#   asan:    Debug with AddressSanitizer + UndefinedBehaviorSanitizer
#   fuzz:    clang, the libFuzzer targets of tests/fuzz only (ASan + UBSan; docs/fuzzing.md)
set -euo pipefail
flavour="${1:-release}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
case "$flavour" in
  release) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo) ;;
  asan)    flags=(-DCMAKE_BUILD_TYPE=Debug -DPARALLAX_SANITIZE=ON) ;;
  fuzz)    flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARALLAX_FUZZ=ON -DPARALLAX_TESTS=OFF
                 -DPARALLAX_BENCHMARKS=OFF -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release, asan or fuzz)" >&2; exit 2 ;;
esac
cmake -S "$root" -B "$root/build/$flavour" -G Ninja "${flags[@]}" >/dev/null
if [ "$flavour" = fuzz ]; then
  cmake --build "$root/build/$flavour" -j "$(nproc)" --target parallax_fuzzers
else
  cmake --build "$root/build/$flavour" -j "$(nproc)"
fi
