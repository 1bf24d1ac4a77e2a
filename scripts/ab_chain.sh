#!/usr/bin/env bash
# Times the HDR chain (issue 10's budget) of one or more parallax binaries, alternating round
# by round (only ratios within one round compare):
#   scripts/ab_chain.sh ROUNDS SCALE BIN...
# Per binary and round: parallax bench --frames ${FRAMES:-12} --scale SCALE at the front pose
# of replays/scenes/bloom_flare.json (tonemap + bloom + flare) and of no_effects.json (the
# same scene, the composite only encoding the display), then per stereo mode one line: the
# chain's passes (luminance, exposure, bloom_bright, bloom_blur_x, bloom_blur_y, flare,
# composite) over forward, and the chain's cost to the frame (its passes less the
# no-effects composite) over forward (docs/performance.md, "HDR chain: the budget").
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 ROUNDS SCALE BIN..." >&2; exit 2; }
rounds="$1" scale="$2"; shift 2
scenes="$(cd "$(dirname "$0")/../replays/scenes" && pwd)"
pose=0,1.6,0,0,0,0,1
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  for bin in "$@"; do
    for scene in bloom_flare no_effects; do
      "$bin" bench --scene "$scenes/$scene.json" --pose "$pose" --frames "${FRAMES:-12}" --scale "$scale" \
        --json "$out/$scene.json" >/dev/null 2>&1
    done
    python3 - "$out" "$r" "$bin" <<'PY'
import json, sys
on = json.load(open(sys.argv[1] + "/bloom_flare.json"))
off = json.load(open(sys.argv[1] + "/no_effects.json"))
chain = ["luminance", "exposure", "bloom_bright", "bloom_blur_x", "bloom_blur_y", "flare", "composite"]
for mode in ["two_pass", "multiview"]:
    p = on[mode]["pass_gpu_ms"]
    total = sum(p.get(k, 0.0) for k in chain)
    base = off[mode]["pass_gpu_ms"]["composite"]
    print(f"round {sys.argv[2]} {sys.argv[3]} {mode}: chain {total:.2f} ms / forward {p['forward']:.2f} = "
          f"{total / p['forward']:.3f}; less the no-effects composite {base:.2f}: {(total - base) / p['forward']:.3f} | "
          + " ".join(f"{k} {p[k]:.2f}" for k in chain if k in p))
PY
  done
done
