#!/usr/bin/env bash
# Configures and builds one flavour of Parallax into build/<flavour>.
#   release: RelWithDebInfo, the binary the README runs
#   asan:    Debug with AddressSanitizer + UndefinedBehaviorSanitizer
set -euo pipefail
flavour="${1:-release}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
case "$flavour" in
  release) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo) ;;
  asan)    flags=(-DCMAKE_BUILD_TYPE=Debug -DPARALLAX_SANITIZE=ON) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release or asan)" >&2; exit 2 ;;
esac
cmake -S "$root" -B "$root/build/$flavour" -G Ninja "${flags[@]}" >/dev/null
cmake --build "$root/build/$flavour" -j "$(nproc)"
