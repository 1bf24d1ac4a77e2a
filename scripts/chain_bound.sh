#!/usr/bin/env bash
# The HDR chain's roofline bound against forward (issue 10's budget), one binary:
#   scripts/chain_bound.sh ROUNDS BIN
# Per round and scale (0.5, 0.25): parallax bench --roofline --frames 12 at the front pose of
# replays/scenes/bloom_flare.json, then per stereo mode one line: the chain's measured ms,
# the sum of the bounds of luminance, bloom_bright, bloom_blur_x, bloom_blur_y and composite
# (exposure and flare have no bound construction), forward's ms and bound, and the ratios
# (docs/performance.md, "Why the 0.33× budget cannot be met here").
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 ROUNDS BIN" >&2; exit 2; }
rounds="$1" bin="$2"
scene="$(cd "$(dirname "$0")/../replays/scenes" && pwd)/bloom_flare.json"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  for s in 0.5 0.25; do
    "$bin" bench --roofline --scene "$scene" --pose 0,1.6,0,0,0,0,1 --frames 12 --scale "$s" \
      --json "$out/bench.json" >/dev/null 2>&1
    python3 - "$out/bench.json" "$r" "$s" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
bounds = d["roofline"]["passes"]
bounded = ["luminance", "bloom_bright", "bloom_blur_x", "bloom_blur_y", "composite"]
for mode in ["two_pass", "multiview"]:
    p = d[mode]["pass_gpu_ms"]
    chain = sum(p[k] for k in bounded + ["exposure", "flare"])
    bound = sum(bounds[k]["bound_ms"] for k in bounded)
    forward, forward_bound = p["forward"], bounds["forward"]["bound_ms"]
    print(f"round {sys.argv[2]} scale {sys.argv[3]} {mode}: chain {chain:.2f} ms, bounds {bound:.2f} "
          f"(composite {bounds['composite']['bound_ms']:.2f}), forward {forward:.2f} (bound {forward_bound:.2f}) | "
          f"chain/forward {chain / forward:.3f}, bounds/forward {bound / forward:.3f}, "
          f"bounds/forward's bound {bound / forward_bound:.3f}")
PY
  done
done
