#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the release and the sanitizer
# flavours, and runs every test in both with the Vulkan validation layer on; then builds the
# libFuzzer targets (clang) and runs each for 2000 executions (docs/testing.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
export PARALLAX_VALIDATION=1

bash "$root/scripts/build.sh" release
ctest --test-dir "$root/build/release" -j 2 --output-on-failure --timeout 600

# The sanitizer flavour is built with CMake's default generator (Unix Makefiles), the
# release one with Ninja, so both generators stay working.
bash "$root/scripts/build.sh" asan make
# LeakSanitizer is off: Mesa's LLVM JIT (lavapipe) keeps allocations alive on purpose.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$root/build/asan-make" -j 2 --output-on-failure --timeout 900

bash "$root/scripts/build.sh" fuzz
bash "$root/scripts/fuzz.sh" --ci
