#!/usr/bin/env python3
"""Rewrites the counter limits of a `parallax budget` file from a report of it (docs/budget.md,
"Baselines"): for every case of BUDGET found in REPORT, limits.counters becomes each non-zero
counter the report measured, times (1 + headroom), rounded down but never below the count
itself (so a count of 4 stays 4 at 2 %: small counts get no slack). The other limits stay.

    parallax budget --budget B.json --report R.json
    python3 scripts/refresh_budget_counters.py B.json R.json --headroom 0.02

Look at the diff before committing it: every counter that grew is work a change added."""
import argparse
import json
import math
import sys


def counter_limits(values, headroom):
    limits = {}
    for metric, value in sorted(values.items()):
        if not metric.startswith("counters.") or not value:
            continue
        _, scope, name = metric.split(".", 2)
        limits.setdefault(scope, {})[name] = max(int(value), math.floor(value * (1.0 + headroom)))
    return limits


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("budget")
    parser.add_argument("report")
    parser.add_argument("--headroom", type=float, default=0.0, help="fraction above the measured count (default 0)")
    args = parser.parse_args()
    with open(args.budget) as f:
        budget = json.load(f)
    with open(args.report) as f:
        report = json.load(f)
    measured = {c["name"]: c["values"] for c in report["cases"]}
    missing = [c["name"] for c in budget["cases"] if c["name"] not in measured]
    if missing:
        sys.exit(f"{args.report}: no case {', '.join(missing)} (run parallax budget on {args.budget} first)")
    for case in budget["cases"]:
        case.setdefault("limits", {})["counters"] = counter_limits(measured[case["name"]], args.headroom)
    with open(args.budget, "w") as f:
        json.dump(budget, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main()
