#!/usr/bin/env python3
"""Reruns the Kalman predictors' parameter search over every shared trace and writes the
result into tracking/predictor_params.cpp (between BEGIN/END TUNED PARAMETERS).

    scripts/tune_predictors.py [--binary build/release/runtime/parallax] [--dry-run]

The search itself is `parallax predict --tune` (tracking/predictor_tuning.hpp says what it
minimises and how); this script only picks the traces (../shared/data/traces/*.csv, sorted,
plus two synthetic fast-turns traces it generates) and copies the chosen values into the
source, keeping each parameter's range and comment.
Rebuild afterwards; docs/tracking.md ("Choosing the parameters") has the last run.
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
PARAMS = ROOT / "tracking" / "predictor_params.cpp"
FUNCTIONS = {"kalman-cv": "cv_params", "kalman-ca": "ca_params", "imm": "imm_params"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--binary", default=str(ROOT / "build" / "release" / "runtime" / "parallax"))
    ap.add_argument("--report", default=str(ROOT / "build" / "predictor_tuning.json"))
    ap.add_argument("--dry-run", action="store_true", help="search and print, leave the source alone")
    ap.add_argument("--from-report", action="store_true", help="no search: apply the values already in --report")
    args = ap.parse_args()
    traces = sorted((ROOT.parent / "shared" / "data" / "traces").glob("*.csv"))
    if not traces:
        print("tune_predictors.py: no traces in ../shared/data/traces", file=sys.stderr)
        return 2
    if args.from_report:
        return apply(args)
    # The shared traces never turn faster than ~210 deg/s; the search also sees synthetic
    # traces of 200-600 deg/s minimum-jerk turns (deterministic), so that the chosen
    # models stay sound at the extremes (docs/tracking.md).
    # Two of them: clean (seed 3), and with a headset's noise and a host clock's jitter
    # (seed 4: 0.1 deg, 0.5 mm, 3 ms), since a filter that tracks fast turns on a clean
    # clock may extrapolate jitter on a noisy one.
    synthetic = [("tune_fast_turns_120hz.csv", ["--seed", "3"]),
                 ("tune_fast_turns_noisy_120hz.csv",
                  ["--seed", "4", "--noise-deg", "0.1", "--noise-mm", "0.5", "--jitter-ms", "3"])]
    for name, extra in synthetic:
        path = ROOT / "build" / name
        path.parent.mkdir(exist_ok=True)
        subprocess.run([args.binary, "trace", "synth", "--kind", "fast-turns", "--seconds", "30", "--rate", "120",
                        "--out", str(path)] + extra, check=True, stdout=subprocess.DEVNULL)
        traces.append(path)
    cmd = [args.binary, "predict", "--tune", "--trace", ",".join(str(t) for t in traces), "--report", args.report]
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)
    return 0 if args.dry_run else apply(args)


def apply(args):
    tuned = json.loads(pathlib.Path(args.report).read_text())["tuned"]
    source = PARAMS.read_text()
    for entry in tuned:
        fn = FUNCTIONS[entry["model"]]
        body = re.search(r"ParamList %s\(\) \{.*?\n\}" % fn, source, re.S)
        text = body.group(0)
        for name, value in entry["params"].items():
            text, n = re.subn(r'(\{"%s", )[^,]+(,)' % re.escape(name), r"\g<1>%.6g\g<2>" % value, text)
            if n != 1:
                print("tune_predictors.py: parameter %s of %s not found once" % (name, fn), file=sys.stderr)
                return 1
        source = source[: body.start()] + text + source[body.end():]
    PARAMS.write_text(source)
    print("wrote", PARAMS.relative_to(ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
