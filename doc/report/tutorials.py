#!/usr/bin/env python3
"""froth's share of each tutorial's interFoam run, from its log.interFoam.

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
            row["complete"] = row.get("execution_s") is not None and "cpu_share" in row
        rows.append(row)
    json.dump(rows, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
