#!/usr/bin/env python3
"""froth's share of each tutorial's interFoam run, from its log.interFoam,
and its sub-steps per fluid step, from its froth.dat.

Usage: tutorials.py TUTORIALS_DIR  > tutorials.json

Every tutorial (a directory with an Allrun) is listed; one without a
log.interFoam (anywhere below it) is listed as not run.  The share is the
function object's last report line,
  froth NAME: t = T, bubbles N (...), ..., S s (P% of the run's CPU time, Q% of the fluid's)
(older logs: "(P% of the run)"), and interFoam's last ExecutionTime line.
"""
import glob
import json
import os
import re
import sys
import time

FROTH = re.compile(
    r"^froth \S+: t = (\S+), bubbles (\d+).*? ([0-9.eE+-]+) s "
    r"\(([0-9.eE+-]+)% of the run(?:'s CPU time)?(?:, ([0-9.eE+-]+)% of the fluid's)?\)")
EXEC = re.compile(r"^ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s")


def parse(log):
    last = None
    execution = clock = None
    steps = 0
    with open(log, errors="replace") as f:
        for line in f:
            m = FROTH.match(line)
            if m:
                last = m
                steps += 1
                continue
            m = EXEC.match(line)
            if m:
                execution, clock = float(m.group(1)), float(m.group(2))
    out = {"execution_s": execution, "clock_s": clock, "froth_lines": steps}
    if last:
        out.update({
            "time": float(last.group(1)),
            "bubbles": int(last.group(2)),
            "cpu_share": float(last.group(4)) / 100,
            "cpu_ratio_to_fluid": float(last.group(5)) / 100 if last.group(5) else None,
        })
    return out


def substeps(case_dir):
    """Sub-steps per foam advance (one per fluid step) from the newest froth.dat."""
    dats = sorted(glob.glob(os.path.join(case_dir, "postProcessing", "*", "*", "froth.dat")), key=os.path.getmtime)
    if not dats:
        return {}
    cols, values = None, []
    with open(dats[-1]) as f:
        for line in f:
            if line.startswith("# Time"):
                cols = line[1:].split()
            elif not line.startswith("#") and cols and "substeps" in cols:
                parts = line.split()
                if len(parts) == len(cols):
                    values.append(float(parts[cols.index("substeps")]))
    if not values:
        return {}
    v = sorted(values)
    pick = lambda q: v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]
    return {"fluid_steps": len(v), "substeps_median": pick(0.5), "substeps_p90": pick(0.9), "substeps_max": v[-1],
            "substeps_mean": sum(v) / len(v)}


def main():
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit("usage: tutorials.py TUTORIALS_DIR")
    top = sys.argv[1]
    rows = []
    for d in sorted(glob.glob(os.path.join(top, "*", ""))):
        name = os.path.basename(os.path.dirname(d))
        if not os.path.isfile(os.path.join(d, "Allrun")):
            continue
        logs = sorted(glob.glob(os.path.join(d, "**", "log.interFoam"), recursive=True))
        row = {"tutorial": name, "run": bool(logs)}
        if logs:
            log = max(logs, key=os.path.getmtime)
            row["log"] = os.path.relpath(log, os.path.dirname(os.path.abspath(top)))
            row["log_date"] = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(os.path.getmtime(log)))
            row.update(parse(log))
            row.update(substeps(os.path.dirname(log)))
            row["complete"] = row.get("execution_s") is not None and "cpu_share" in row
        rows.append(row)
    json.dump(rows, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
