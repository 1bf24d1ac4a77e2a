#!/usr/bin/env bash
# The peer comparison of docs/performance.md ("The peer comparison, re-measured"): Sascha
# Willems' Vulkan `multiview` sample, fetched and built outside the repo, against one or
# more parallax binaries on the sample's room, alternating round by round (only ratios
# within one round compare):
#   scripts/ab_peer.sh ROUNDS PEER_BIN_DIR ROOM_SCENE BIN... [-- extra bench options]
# A BIN may carry its own bench options, quoted with it: "build/release/runtime/parallax
# --lens-mesh-cells 0".
# PEER_BIN_DIR holds the sample's `multiview`; ROOM_SCENE a Parallax scene file naming its
# sampleroom.gltf. The peer runs its benchmark mode under Xvfb (display :77, started if
# absent) at 1280x720, present included; each binary `parallax bench` at 640x720 per eye
# (replays/hmds/sample_640x720_90.json, or the profile in $HMD), the
# room's pose, 20 frames, no present. Prints one line per run.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 ROUNDS PEER_BIN_DIR ROOM_SCENE BIN... [-- bench options]" >&2; exit 2; }
rounds="$1" peer="$2" room="$3"; shift 3
bins=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do bins+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
pgrep -x Xvfb >/dev/null || { Xvfb :77 -screen 0 1920x1080x24 >/dev/null 2>&1 & sleep 1; }
for r in $(seq 1 "$rounds"); do
  (cd "$peer" && DISPLAY=:77 timeout 120 ./multiview -b -bw 2 -br 10 -bt -bf "$out/peer.txt" -w 1280 -h 720 >/dev/null 2>&1)
  # The benchmark file's second line: ..., total ms, frames, ...
  echo "round $r peer: $(sed -n 2p "$out/peer.txt" | awk -F, '{printf "%.1f ms per frame (%d frames)", $(NF-2)/$(NF-1), $(NF-1)}')"
  for entry in "${bins[@]}"; do
    read -ra bin <<<"$entry"
    "${bin[0]}" bench "${bin[@]:1}" --scene "$room" --hmd "${HMD:-$root/replays/hmds/sample_640x720_90.json}" \
      --pose 7,3.2,0,0,0.7071068,0,0.7071068 --frames 20 --scale 1 "$@" --json "$out/bench.json" >/dev/null 2>&1
    python3 - "$out/bench.json" "$r" "$entry" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
tp = d["two_pass"]
passes = ", ".join(f"{k} {v:.1f}" for k, v in tp["pass_gpu_ms"].items())
print(f"round {sys.argv[2]} {sys.argv[3]}: two-pass median {tp['median_ms']:.1f} ms, multiview "
      f"{d['multiview']['median_ms']:.1f} ms; lens mesh {d.get('lens_mesh_cells', '?')} cells; passes {passes}")
PY
  done
done
