#!/usr/bin/env bash
# Times the forward pass of two or more parallax binaries against its roofline bound,
# alternating round by round (machines are noisy: only ratios within one round compare):
#   scripts/ab_forward.sh ROUNDS SCALE BIN... [-- extra bench options]
# Per binary and round: parallax bench --roofline --frames ${FRAMES:-8} --scale SCALE
# (the embedded default scene and headset unless the extra options say otherwise), then one
# line with forward's GPU ms two-pass and multiview, its bound and both ratios
# (docs/performance.md, "The forward pass's data and branches").
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 ROUNDS SCALE BIN... [-- bench options]" >&2; exit 2; }
rounds="$1" scale="$2"; shift 2
bins=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do bins+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  for i in "${!bins[@]}"; do
    json="$out/bench_$i.json"
    "${bins[$i]}" bench --roofline --frames "${FRAMES:-8}" --scale "$scale" "$@" --json "$json" >/dev/null
    python3 - "$json" "$r" "${bins[$i]}" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
f = d["roofline"]["passes"]["forward"]
print(f"round {sys.argv[2]} {sys.argv[3]}: forward two-pass {d['two_pass']['pass_gpu_ms']['forward']:.1f} ms, "
      f"multiview {d['multiview']['pass_gpu_ms']['forward']:.1f} ms, bound {f['bound_ms']:.1f} ms, "
      f"ratio two-pass {f['ratio_two_pass']:.2f}, multiview {f['ratio']:.2f}")
PY
  done
done
