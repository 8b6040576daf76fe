#!/usr/bin/env python3
"""Plot froth.dat: bubbles by class and the cumulative counts against time.

usage: plot.py FROTH_DAT OUTPUT.png
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    names, rows = None, []
    for line in open(path):
        if line.startswith("# Time"):
            names = [c.strip("# ").strip() for c in line.rstrip("\n").split("\t")]
        elif not line.startswith("#") and line.strip():
            rows.append([float(v) for v in line.split()])
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


d = read(sys.argv[1])
t = d["Time"]
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
for name, colour in (("liquid", "tab:blue"), ("surface", "tab:orange"), ("air", "tab:gray"), ("alive", "k")):
    a.plot(t, d[name], label=name, color=colour)
a.set_xlabel("t [s]"); a.set_ylabel("bubbles"); a.legend(); a.set_title("bubbles by class")
for name in ("injected", "burst", "merged", "left", "killed"):
    b.plot(t, d[name], label=name)
b.set_xlabel("t [s]"); b.set_ylabel("cumulative count"); b.legend(); b.set_title("bookkeeping")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
print("plotted", sys.argv[2])
