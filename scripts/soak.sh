#!/usr/bin/env bash
# Soak tests (docs/testing.md, "Soak"); not in CI: they take the better part of two hours.
#   scripts/soak.sh [--minutes M] [--out DIR] [--skip-offline] [--skip-realtime]
# 1. Realtime: `parallax replay --realtime` of a synthetic look-around trace for M minutes
#    (default 30) with the validation layer on, VmRSS of the process sampled from
#    /proc/PID/status once a second into DIR/rss.csv. Passes when
#      - RSS growth from the end of the first minute to the end of the run is < 1 %
#        (medians of the 10 samples around each point, so one sample's noise cannot decide;
#        the end point is 10 s before the loop's end, before the report is built),
#      - the run exits 0 (any validation message fails it: require_silent_validation),
#      - every missed frame after the first minute is the governor's: at its lowest
#        quality level (nothing left to drop) or within 90 frames of one of its changes.
# 2. Offline, one hour (skip with --skip-offline): `parallax trace synth --seconds 3600`,
#    then `parallax predict` on its last ten minutes twice: with their absolute t_ns
#    (~3.0e12 ns) and shifted to start at 0. Every model's p99 error at every horizon must be
#    the same in both (relative 1e-9): timestamps kept in float would show here as error
#    growing with t (a float has 24 bits: 0.2 ms resolution after 1 h of ns in s). The first
#    ten minutes are predicted too and printed beside them, for information: they are other
#    motion, so their errors differ by content (IMM's, ~0.001°, by up to 2×), not by drift.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
parallax="${PARALLAX:-$root/build/release/runtime/parallax}"
minutes=30 out="$root/build/soak" offline=1 realtime=1
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --skip-offline) offline=0; shift ;;
    --skip-realtime) realtime=0; shift ;;
    *) echo "soak.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
seconds=$((minutes * 60))
fail=0

if [ "$realtime" = 1 ]; then
echo "soak: realtime replay, $minutes min, into $out"
"$parallax" trace synth --kind look-around --seconds $((seconds + 2)) --rate 120 --seed 11 --out "$out/realtime_trace.csv" >/dev/null
PARALLAX_VALIDATION=1 "$parallax" replay --realtime --trace "$out/realtime_trace.csv" --seconds "$seconds" --quiet \
  --report "$out/replay.json" >"$out/replay.stdout" 2>"$out/replay.stderr" &
pid=$!
echo "t_s,vmrss_kb" >"$out/rss.csv"
start=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  # Wall-clock seconds since the start: a loaded machine stretches the loop past 1 s.
  [ -n "$rss" ] && echo "$(( $(date +%s) - start )),$rss" >>"$out/rss.csv"
  sleep 1
done
rc=0; wait "$pid" || rc=$?
if [ "$rc" -ne 0 ]; then echo "soak: FAIL replay exited $rc: $(tail -1 "$out/replay.stderr")"; fail=1; fi
python3 - "$out" "$seconds" <<'PY' || fail=1
import csv, json, statistics, sys
out = sys.argv[1]
rows = [(int(t), int(kb)) for t, kb in list(csv.reader(open(f"{out}/rss.csv")))[1:]]
def around(t):
    near = [kb for s, kb in rows if abs(s - t) <= 5]
    return statistics.median(near)
# The replay runs `seconds`; after that it builds and writes the report (per-frame JSON), a
# transient that is not growth of the running loop: the end point is 10 s before the loop ends.
end = min(rows[-1][0], int(sys.argv[2]))
base, last = around(60), around(end - 10)
growth = (last - base) / base * 100
report = json.load(open(f"{out}/replay.json"))
frames = report["per_frame"]
changes = [g["frame"] for g in report["governor"]]
lowest = max(f["quality_level"] for f in frames)
first_minute_ns = frames[0]["display_ns"] + 60e9
misses = [f for f in frames if f["missed"] and f["display_ns"] > first_minute_ns]
unexplained = [f for f in misses
               if f["quality_level"] != lowest and not any(0 <= f["index"] - c <= 90 for c in changes)]
print(f"soak: RSS {base/1024:.1f} MiB at 60 s -> {last/1024:.1f} MiB at {end} s: growth {growth:+.2f} % (limit 1 %)")
print(f"soak: {len(frames)} frames, {report['missed_frames']} missed ({report['missed_frame_pct']:.2f} %), "
      f"{len(misses)} after the first minute, {len(unexplained)} not the governor's; "
      f"{len(changes)} governor changes, lowest level {lowest}")
ok = growth < 1.0 and not unexplained
print("soak: realtime", "PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
fi

if [ "$offline" = 1 ]; then
  echo "soak: one-hour synthetic trace, offline prediction"
  "$parallax" trace synth --kind look-around --seconds 3600 --rate 120 --seed 12 --out "$out/hour.csv" >/dev/null
  # The first and the last ten minutes, each with the header and comments.
  awk -F, '/^#/ || /^t_ns/ {print; next} $1 < 600e9' "$out/hour.csv" >"$out/hour_first10.csv"
  awk -F, '/^#/ || /^t_ns/ {print; next} $1 >= 3000e9' "$out/hour.csv" >"$out/hour_last10.csv"
  # The same ten minutes with t_ns − 3000 s (integer arithmetic: awk's %.0f of a double is
  # exact below 2^53 ns, 104 days).
  awk -F, 'BEGIN {OFS=","} /^#/ || /^t_ns/ {print; next} {$1 = sprintf("%.0f", $1 - 3000e9); print}' \
    "$out/hour_last10.csv" >"$out/hour_last10_shifted.csv"
  for part in first10 last10 last10_shifted; do
    "$parallax" predict --trace "$out/hour_$part.csv" --horizon-ms 10,20,50 --report "$out/predict_$part.json" >/dev/null
  done
  python3 - "$out" <<'PY' || fail=1
import json, sys
out = sys.argv[1]
def p99(part):
    r = json.load(open(f"{out}/predict_{part}.json"))
    return {(x["model"], x["horizon_ms"]): (x["angular_deg"]["p99"], x["angular_deg"]["count"]) for x in r["results"]}
first, last, shifted = p99("first10"), p99("last10"), p99("last10_shifted")
ok = True
for key in sorted(last):
    (a, na), (b, nb), (c, nc) = first[key], last[key], shifted[key]
    same = abs(b - c) <= 1e-9 * max(abs(c), 1e-12) and nb == nc and nb > 0
    ok &= same
    print(f"soak: {key[0]:>20} {key[1]:>4} ms: p99 {b:.6f} deg at t ~ 3000 s, {c:.6f} deg shifted to 0 "
          f"({nb} predictions) {'same' if same else 'DRIFT'}; first 10 min (other motion) {a:.4f} deg")
print("soak: offline", "PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
fi
exit "$fail"
