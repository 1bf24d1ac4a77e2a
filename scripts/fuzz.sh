#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (docs/testing.md), built by `scripts/build.sh fuzz`.
#   scripts/fuzz.sh [--ci | --long | --runs N] [target...]
#     --ci    (default) 2000 executions per target from a fresh corpus, fixed seed: what CI runs
#     --long  1,000,000 executions per target, one target at a time, at nice 19, corpus kept
#             in build/fuzz/corpus/<target>; logs in build/fuzz/logs/<target>.log
# Seeds: the hand-written files in tests/fuzz/seeds/<target>/, the repo's own inputs
# (replays/, replays/scenes/) and ../shared/data when present (read in place, never copied).
# Every run is capped: one input may take at most 20 s, allocate at most 1024 MiB in one
# malloc (-malloc_limit_mb) and the process at most 2560 MiB resident (-rss_limit_mb).
# Exit status: 0 when every target finished its executions without a crash, leak, timeout
# or allocation over the cap; otherwise the first failing target's status. A crash leaves
# its input as build/fuzz/artifacts/<target>/crash-*: make it a regression (tests/fuzz/regressions).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="$root/../shared/data"
bin="$root/build/fuzz/tests/fuzz"
mode=ci runs=2000
while [ $# -gt 0 ]; do
  case "$1" in
    --ci) mode=ci runs=2000; shift ;;
    --long) mode=long runs=1000000; shift ;;
    --runs) mode=long runs="$2"; shift 2 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) break ;;
  esac
done
all=(fuzz_rift_report fuzz_trace fuzz_hmd_profile fuzz_scene_file fuzz_texture fuzz_hdr_image fuzz_gltf)
targets=("${@:-${all[@]}}")

# Seed files of one target, one per line (files that exist only).
seeds() {
  local own="$root/tests/fuzz/seeds/${1#fuzz_}"
  {
    [ -d "$own" ] && find "$own" -type f
    case "$1" in
      fuzz_gltf) find "$root/replays/scenes" -name '*.glb'
                 [ -d "$shared/gltf" ] && find "$shared/gltf" -type f \( -name '*.glb' -o -name '*.gltf' \) -size -256k ;;
      fuzz_scene_file) find "$root/replays/scenes" -name '*.json' ;;
      fuzz_trace) find "$root/replays" -maxdepth 1 -name '*.csv'
                  [ -d "$shared/traces" ] && find "$shared/traces" -name '*.csv' ;;
      fuzz_hdr_image) find "$root/replays/scenes" -name '*.hdr'
                      [ -d "$shared/hdr" ] && find "$shared/hdr" -type f \( -name '*.exr' -o -name '*.hdr' -o -path '*Damaged*' \) ! -name '*.rst' -size -160k ;;
      fuzz_texture) [ -d "$shared/gltf" ] && find "$shared/gltf" -type f \( -name '*.png' -o -name '*.jpg' \) ;;
    esac
  } | sort
}

# Longest input per target: seeds longer than this are fuzzed truncated (their prefix).
max_len() {
  case "$1" in
    fuzz_rift_report) echo 128 ;;
    fuzz_trace|fuzz_hmd_profile|fuzz_scene_file) echo 4096 ;;
    fuzz_texture|fuzz_hdr_image) echo 16384 ;;
    fuzz_gltf) echo 65536 ;;
  esac
}

status=0
for t in "${targets[@]}"; do
  [ -x "$bin/$t" ] || { echo "fuzz.sh: $bin/$t not built (scripts/build.sh fuzz)" >&2; exit 2; }
  list="$root/build/fuzz/seeds-$t.txt"
  seeds "$t" | paste -sd, - >"$list"
  artifacts="$root/build/fuzz/artifacts/$t/"
  mkdir -p "$artifacts" "$root/build/fuzz/logs"
  flags=(-runs="$runs" -max_len="$(max_len "$t")" -timeout=20 -rss_limit_mb=2560 -malloc_limit_mb=1024
         -seed_inputs=@"$list" -artifact_prefix="$artifacts" -print_final_stats=1)
  export ASAN_OPTIONS="abort_on_error=0:detect_leaks=1:allocator_may_return_null=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0"
  log="$root/build/fuzz/logs/$t.log"
  start=$(date +%s)
  if [ "$mode" = ci ]; then
    corpus="$root/build/fuzz/corpus-ci/$t"
    rm -rf "$corpus" && mkdir -p "$corpus"
    rc=0; "$bin/$t" "${flags[@]}" -seed=1 "$corpus" >"$log" 2>&1 || rc=$?
  else
    corpus="$root/build/fuzz/corpus/$t"
    mkdir -p "$corpus"
    rc=0; nice -n 19 "$bin/$t" "${flags[@]}" "$corpus" >"$log" 2>&1 || rc=$?
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  peak=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  printf '%-18s rc=%-3s executions=%-8s seconds=%-6s peak_rss_mb=%-5s seeds=%s\n' \
    "$t" "$rc" "${execs:-0}" "$(( $(date +%s) - start ))" "$peak" "$(seeds "$t" | wc -l)"
  if [ "$rc" -ne 0 ]; then
    tail -40 "$log" >&2
    [ "$status" -ne 0 ] || status=$rc
  fi
done
exit "$status"
