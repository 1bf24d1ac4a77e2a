#!/usr/bin/env bash
# The main job on the embedded defaults: installs what is missing, builds, and renders
# the default scene for the default headset; prints where the images and report went.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh" release
cd "$root"
./build/release/runtime/parallax render --out out/render --hdr --report out/render/report.json
