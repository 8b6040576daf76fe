#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Check every row of a froth.dat (postProcessing/<name>/<startTime>/froth.dat).

usage: frothdat.py FILE [--no-left] [--min-alive N]
  every row: injected = alive + burst + merged + left + killed, and no NaN or
  Inf in any column; --no-left: no bubble left the domain at any row;
  --min-alive N: at least N bubbles alive in the last row.
Prints "rows R, alive A (last), injected I, burst B, merged M, left L,
killed K, substeps S (max a row)"; exit status 1 on a failed check, with the
first failing row.
"""
import math
import sys


def rows(path):
    header, out = None, []
    for line in open(path):
        if line.startswith("# Time"):
            header = [c.strip("# ").strip() for c in line.rstrip("\n").split("\t")]
        elif line.strip() and not line.startswith("#"):
            out.append([c.strip() for c in line.rstrip("\n").split("\t")])
    return header, out


def main(argv):
    path = argv[1]
    noLeft = "--no-left" in argv
    minAlive = int(argv[argv.index("--min-alive") + 1]) if "--min-alive" in argv else 0
    header, data = rows(path)
    if not header or not data:
        print(f"{path}: no rows")
        return 1
    col = {name: k for k, name in enumerate(header)}
    maxSub = 0
    for r in data:
        values = {}
        for name, k in col.items():
            v = float(r[k])
            if not math.isfinite(v):
                print(f"t = {r[0]}: {name} = {r[k]}")
                return 1
            values[name] = v
        n = {k: int(values[k]) for k in ("alive", "injected", "burst", "merged", "left", "killed")}
        if n["injected"] != n["alive"] + n["burst"] + n["merged"] + n["left"] + n["killed"]:
            print(f"t = {r[0]}: bookkeeping: injected {n['injected']} != alive {n['alive']}"
                  f" + burst {n['burst']} + merged {n['merged']} + left {n['left']} + killed {n['killed']}")
            return 1
        if noLeft and n["left"]:
            print(f"t = {r[0]}: {n['left']} bubbles left the closed domain")
            return 1
        maxSub = max(maxSub, int(values["substeps"]))
    last = {k: int(float(data[-1][col[k]])) for k in ("alive", "injected", "burst", "merged", "left", "killed")}
    if last["alive"] < minAlive:
        print(f"only {last['alive']} bubbles alive at the end")
        return 1
    print(f"rows {len(data)}, alive {last['alive']}, injected {last['injected']}, burst {last['burst']},"
          f" merged {last['merged']}, left {last['left']}, killed {last['killed']}, substeps {maxSub} (max a row)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
