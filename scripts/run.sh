#!/usr/bin/env bash
# The main job on the embedded defaults (default scene, default trace, default headset):
# installs what is missing, builds, renders one stereo frame, then runs plain `parallax`
# — a 10 s realtime replay through the latency-aware frame loop — and prints where the
# images and reports went.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh" release
cd "$root"
./build/release/runtime/parallax render --out out/render --hdr --report out/render/report.json
./build/release/runtime/parallax
