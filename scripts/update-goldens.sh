#!/usr/bin/env bash
# Rewrites the golden images in tests/golden/ from a fresh release build. This is not a
# test and never reports one: render_golden_test only compares against these files.
# After running it, look at every image it lists (and `git diff --stat tests/golden`),
# then commit them with a message that says why they changed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/build.sh" release >/dev/null
"$root/build/release/tests/render/render_golden_update"
git -C "$root" status --short -- tests/golden
