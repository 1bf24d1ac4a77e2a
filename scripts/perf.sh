#!/usr/bin/env bash
# Regenerates the tables of one docs/performance.md section and prints them as Markdown,
# headed by the tree, date, machine load and the exact commands, so a reader can rerun them:
#   scripts/perf.sh SECTION [--out DIR] > table.md
# SECTION: bench | shadows | spot | tradeoff-shadows | tradeoff-ibl | tradeoff-shading-rate | frame-loop
# Every input is in the repo (replays/scenes/, replays/) except frame-loop's trace, the
# shared real one (../shared/data/traces), as in the section it regenerates. The JSON
# reports (and the tradeoff PNGs) stay in DIR (default build/perf/SECTION).
# A figure for docs must come from a committed tree: the header says "dirty" otherwise.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
parallax="${PARALLAX:-$root/build/release/runtime/parallax}"
section="${1:-}"; shift || true
out="$root/build/perf/$section"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    *) echo "perf.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$parallax" ] || { echo "perf.sh: $parallax not built (scripts/build.sh release)" >&2; exit 2; }
mkdir -p "$out"
S="$root/replays/scenes" P=0,1.6,0,0,0,0,1
commands=()
run() {  # records the command as the reader would type it, then runs it quietly
  commands+=("parallax ${*//$root\//}")
  "$parallax" "$@" >>"$out/stdout.log" 2>>"$out/stderr.log"
}

case "$section" in
  bench)
    for s in 0.25 0.5 1.0; do run bench --frames 30 --scale $s --json "$out/bench_$s.json"; done ;;
  shadows)
    for n in 0 1 2 4; do run bench --scene "$S/s$n.json" --frames 20 --json "$out/s$n.json"; done ;;
  spot)
    for s in spot0 spot spot1024 spotr0; do
      run bench --scene "$S/$s.json" --pose $P --scale 0.5 --frames 30 --json "$out/$s.json"
    done ;;
  tradeoff-shadows)
    run tradeoff --scene "$S/sun_shadows.json" --knob shadows --pose $P --frames 9 --scale 0.5 --json "$out/shadows.json" ;;
  tradeoff-ibl)
    run tradeoff --scene "$S/royal_ibl.json" --knob ibl --pose $P --frames 9 --scale 0.5 --json "$out/ibl.json" ;;
  tradeoff-shading-rate)
    run tradeoff --knob shading_rate --pose $P --frames 11 --scale 0.5 --json "$out/shading_rate.json" ;;
  frame-loop)
    T="$root/../shared/data/traces/optitrack_gameplay_120hz.csv"
    [ -f "$T" ] || { echo "perf.sh: frame-loop needs $T (../shared/data)" >&2; exit 2; }
    for h in dk2-75 vive-90 quest2-90 quest2-120; do
      run replay --realtime --trace "$T" --hmd $h --seconds 20 --quiet --report "$out/$h-gov.json"
      run replay --realtime --trace "$T" --hmd $h --seconds 20 --quiet --no-governor --report "$out/$h-nogov.json"
    done ;;
  *) echo "perf.sh: unknown section '$section' (see the header of scripts/perf.sh)" >&2; exit 2 ;;
esac

tree="$(git -C "$root" rev-parse --short HEAD)"
[ -z "$(git -C "$root" status --porcelain --untracked-files=no)" ] || tree="$tree (dirty: not reproducible)"
echo "Measured $(date -u '+%Y-%m-%d %H:%M') UTC at commit \`$tree\`, RelWithDebInfo, load average" \
     "$(cut -d' ' -f1-3 /proc/loadavg) (\`scripts/perf.sh $section\`):"
echo
echo '```'
printf '%s\n' "${commands[@]}"
echo '```'
echo
python3 - "$section" "$out" <<'PY'
import glob, json, os, sys
section, out = sys.argv[1], sys.argv[2]
def load(name): return json.load(open(os.path.join(out, name)))
def passes(d): return ", ".join(f"{k} {v:.1f}" for k, v in sorted(d.items()))
def row(*cells): print("| " + " | ".join(str(c) for c in cells) + " |")
def header(*cells): row(*cells); row(*["---"] * len(cells))
if section in ("bench", "shadows", "spot"):
    names = {"bench": [f"bench_{s}.json" for s in ("0.25", "0.5", "1.0")],
             "shadows": [f"s{n}.json" for n in (0, 1, 2, 4)],
             "spot": [f"{s}.json" for s in ("spot0", "spot", "spot1024", "spotr0")]}[section]
    header("input", "scale", "render size per eye", "multiview median / p99 ms", "two-pass median / p99 ms",
           "two-pass ÷ multiview", "multiview passes (GPU median ms)", "two-pass passes (GPU median ms)")
    for name in names:
        b = load(name); mv, tp = b["multiview"], b["two_pass"]
        w, h = b["render_resolution"]
        row(b["scene"], b["resolution_scale"], f"{w}×{h}", f"{mv['median_ms']:.1f} / {mv['p99_ms']:.1f}",
            f"{tp['median_ms']:.1f} / {tp['p99_ms']:.1f}", f"{tp['median_ms'] / mv['median_ms']:.3f}",
            passes(mv["pass_gpu_ms"]), passes(tp["pass_gpu_ms"]))
elif section.startswith("tradeoff"):
    name = {"tradeoff-shadows": "shadows.json", "tradeoff-ibl": "ibl.json",
            "tradeoff-shading-rate": "shading_rate.json"}[section]
    t = load(name)
    settings = t["settings"] if isinstance(t, dict) else t
    header("#", "setting", "cost ms", "frame ms", "RMSE", "PSNR dB", "visible %")
    for i, m in enumerate(settings, 1):
        psnr = "∞ (reference)" if m["psnr_db"] is None else f"{m['psnr_db']:.2f}"
        row(i, m["label"], f"{m['cost_ms']:.2f}", f"{m['frame_ms']:.2f}", f"{m['rmse']:.6f}", psnr,
            f"{100 * m['visible_fraction']:.3f}")
    print(f"\nPlot: `{os.path.relpath(os.path.join(out, name[:-5] + '.png'))}`")
elif section == "frame-loop":
    header("headset", "governor", "frames", "missed %", "frame p50 / p99 ms", "MTP p50 / p99 ms",
           "prediction err p50 / p99 °", "display err p50 / p99 °", "fps")
    def pp(s, f="{:.1f}"): return f"{f.format(s['p50'])} / {f.format(s['p99'])}" if s["p50"] is not None else "—"
    for h in ("dk2-75", "vive-90", "quest2-90", "quest2-120"):
        for gov in ("gov", "nogov"):
            r = load(f"{h}-{gov}.json")
            row(h, "on" if gov == "gov" else "off", r["frames"], f"{r['missed_frame_pct']:.1f}", pp(r["frame_time_ms"]),
                pp(r["motion_to_photon_ms"]), pp(r["prediction_error_deg"], "{:.2f}"),
                pp(r["display_error_deg"], "{:.2f}"), f"{r['frames'] / r['duration_s']:.1f}")
PY
