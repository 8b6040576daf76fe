#!/usr/bin/env python3
"""Writes doc/speed-vs-error.md and its plots from the data of doc/report/Allrun.

Usage: make_report.py --data DIR --images DIR --template FILE --out FILE

Every number in the report comes from DIR (the programs' JSON output and
the .meta.json of each section); the template holds the prose and $names
for the generated parts.  Missing data is said so in the report, never
invented.
"""
import argparse
import json
import math
import os
import re
import string
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper (§6: soap foam 4K, coke foam 16K and 100K): seconds per rendered 30 Hz frame
# (their hardware, not ours).
PAPER_FRAME = {4000: (0.6, 2.0), 16000: (0.5, 2.8), 100000: (13.0, 17.0)}
TARGET_GEOMETRY_RATIO = 2.0   # issue 3: at 100K and 1M
TARGET_STEP_RATIO = 2.5
TARGET_BYTES = 1500           # geometry, at 1M
TARGET_FLUID_SHARE = 0.25     # froth's CPU time against interFoam's own
FLAGSHIP = "risingBubbles"    # the tutorial that budget is set for

TUTORIAL_TARGETS = []

STYLE = {
    ("implicitEuler", "jacobi"): dict(color="C0", marker="o", label="implicit, Jacobi"),
    ("implicitEuler", "blockJacobi"): dict(color="C1", marker="s", label="implicit, block-Jacobi"),
    ("implicitEuler", "incompleteCholesky"): dict(color="C2", marker="^", label="implicit, incomplete Cholesky"),
    ("symplecticEuler", None): dict(color="C3", marker="x", label="symplectic Euler (explicit)"),
}


def style(row):
    if row["integrator"] == "symplecticEuler":
        return STYLE[("symplecticEuler", None)]
    return STYLE[(row["integrator"], row["preconditioner"])]


def read_jsonl(path):
    rows = []
    if not os.path.exists(path):
        return rows
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("{"):
                try:
                    rows.append(json.loads(line))
                except json.JSONDecodeError:
                    pass
    return rows


def read_meta(data, name):
    p = os.path.join(data, name + ".meta.json")
    return json.load(open(p)) if os.path.exists(p) else None


def caption(meta, what):
    if not meta:
        return "*No data: section not run.*"
    quick = " **Quick run (`--quick`): small sizes, not the report's numbers.**" if meta.get("quick") else ""
    return (f"*{what} Made by `{meta['command']}` on {meta['cpu']} ({meta['nproc']} cores), load average "
            f"{meta['load_start']} at the start, {meta['load_end']} at the end, {meta['date']}, commit "
            f"{meta['commit']}, {meta['seconds']} s.*{quick}")


def g(x, digits=3):
    """A number for prose and tables."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    if x == 0:
        return "0"
    a = abs(x)
    if 10 ** digits <= a < 1e5:
        return str(int(round(x)))
    if a >= 1e5 or a < 1e-3:
        m, e = f"{x:.{digits - 1}e}".split("e")
        return f"{m}e{int(e)}"
    return f"{x:.{digits}g}"


def bubbles(n):
    return f"{n // 1000000}M" if n >= 1000000 and n % 1000000 == 0 else f"{n // 1000}K" if n >= 1000 and n % 1000 == 0 else str(n)


def slope(xs, ys):
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y and y > 0]
    if len(pts) < 2:
        return None
    X = np.array([p[0] for p in pts])
    Y = np.array([p[1] for p in pts])
    return float(np.polyfit(X, Y, 1)[0])


def save(fig, images, name):
    path = os.path.join(images, name)
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return "images/report/" + name


# --- verification ------------------------------------------------------------

def verify_table(rows):
    if not rows:
        return "*No verification data.*"
    out = ["| case | metric | value | target | pass |", "|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['case']} | {r['metric']} | {g(r['value'])} | {r['target']} | "
                   f"{'yes' if r['pass'] else '**no**'} |")
    return "\n".join(out)


# --- drag laws against measured rise velocities -------------------------------

DRAG_STYLE = {
    "constant": dict(color="0.5", linestyle=":", label="constant C_D = 0.5"),
    "schillerNaumann": dict(color="C1", linestyle="--", label="Schiller-Naumann (rigid sphere)"),
    "meiKlausnerLawrence": dict(color="C0", linestyle="--", label="Mei-Klausner-Lawrence (clean sphere)"),
    "tomiyamaPure": dict(color="C0", linestyle="-", label="Tomiyama, pure"),
    "tomiyamaContaminated": dict(color="C1", linestyle="-", label="Tomiyama, contaminated"),
}


def read_rise_velocities(path):
    rows = []
    if os.path.exists(path):
        for line in open(path):
            line = line.strip()
            if line and not line.startswith("#"):
                d, pure, dirty = (float(x) for x in line.split(","))
                rows.append((d, pure, dirty))
    return rows


def drag_laws(verify_rows, measured, meta, images):
    """froth's terminal velocity of one bubble against its diameter, each law,
    and the measured curves; a table of the errors."""
    row = next((r for r in verify_rows if r.get("case") == "drag_laws"), None)
    if not row or "curves" not in row:
        return {"fig": "*No data: frothVerify --case drag_laws not run.*", "table": "", "facts": ""}
    curves = row["curves"]
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for name, pts in curves.items():
        st = DRAG_STYLE.get(name, dict(label=name))
        ax.semilogx([p[0] * 1e3 for p in pts], [p[1] for p in pts], **st)
    if measured:
        ax.semilogx([m[0] for m in measured], [m[1] for m in measured], "o", color="C0", fillstyle="none",
                    label="pure water (Clift, Grace & Weber 1978)")
        ax.semilogx([m[0] for m in measured], [m[2] for m in measured], "s", color="C1", fillstyle="none",
                    label="contaminated water (same)")
    ax.set_xlabel("volume-equivalent diameter d [mm]")
    ax.set_ylabel("terminal rise velocity [m/s]")
    ax.set_ylim(0, 0.5)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("One air bubble rising in still water (froth)", fontsize=11)
    fig.tight_layout()
    figure = f"![terminal velocity against diameter]({save(fig, images, 'drag-laws.png')})\n\n" + caption(
        meta, "frothVerify --case drag_laws; measured values in doc/report/rise-velocities.csv.")

    def at(pts, d):
        # log-linear interpolation of froth's curve at diameter d [m]
        xs = [math.log(p[0]) for p in pts]
        x = math.log(d)
        for k in range(len(pts) - 1):
            if xs[k] <= x <= xs[k + 1]:
                t = (x - xs[k]) / (xs[k + 1] - xs[k])
                return pts[k][1] * (1 - t) + pts[k + 1][1] * t
        return None

    names = [n for n in DRAG_STYLE if n in curves]
    head = "| d mm | pure | contaminated | " + " | ".join(DRAG_STYLE[n]["label"] for n in names) + " |"
    out = [head, "|" + "---|" * (3 + len(names))]
    # Each law against the curve it is meant for (the constant: contaminated,
    # the common case), below 2 mm (spherical bubbles) and over the range.
    meant = {"constant": 2, "schillerNaumann": 2, "meiKlausnerLawrence": 1, "tomiyamaPure": 1,
             "tomiyamaContaminated": 2}
    err = {n: ([], []) for n in names}
    for m in measured:
        d = m[0]
        cells = []
        for n in names:
            v = at(curves[n], d * 1e-3)
            cells.append(g(v))
            if v is not None:
                ref = m[meant.get(n, 2)]
                e = abs(v - ref) / ref
                err[n][1].append(e)
                if d <= 2:
                    err[n][0].append(e)
        out.append(f"| {g(d)} | {g(m[1])} | {g(m[2])} | " + " | ".join(cells) + " |")

    def mean(xs):
        return 100 * sum(xs) / len(xs) if xs else float("nan")

    out += ["", "Mean relative deviation from the curve each law is meant for [%]:", "",
            "| law | curve | d <= 2 mm | all d |", "|---|---|---|---|"]
    for n in names:
        out.append(f"| {DRAG_STYLE[n]['label']} | {'pure' if meant.get(n, 2) == 1 else 'contaminated'} | "
                   f"{g(mean(err[n][0]), 2)} | {g(mean(err[n][1]), 2)} |")
    facts = (f"Every law's simulated rise settles on its analytic terminal velocity "
             f"(froth::terminalVelocity) to {g(row['value'])} relative (target {row['target']}).")
    return {"fig": figure, "table": "\n".join(out), "facts": facts}


def groups(rows):
    """Rows by (integrator, preconditioner) (one group for the explicit step)."""
    out = {}
    for r in rows:
        key = (r["integrator"], None if r["integrator"] == "symplecticEuler" else r["preconditioner"])
        out.setdefault(key, []).append(r)
    return out


def error_figure(rows, title, ylabel, images, name):
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for key, rs in groups(rows).items():
        rs = [r for r in rs if r.get("error") is not None]
        if not rs:
            continue
        st = style(rs[0])
        rs.sort(key=lambda r: r["h"])
        floor = 1e-16
        ax[0].loglog([r["h"] for r in rs], [max(r["error"], floor) for r in rs], linestyle="-", markersize=5,
                     fillstyle="none", **st)
        rw = sorted(rs, key=lambda r: r["wall_s"])
        ax[1].loglog([r["wall_s"] for r in rw], [max(r["error"], floor) for r in rw], linestyle="-", markersize=5,
                     fillstyle="none", **st)
    ax[0].set_xlabel("requested step h [s]")
    ax[1].set_xlabel("wall time of the run [s]")
    for a in ax:
        a.set_ylabel(ylabel)
        a.grid(True, which="major", alpha=0.3)
    ax[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return save(fig, images, name)


def trajectory_case(sweep, case, meta, images, title, ylabel):
    rows = [r for r in sweep if r["sweep"] == case]
    if not rows:
        return {"fig": f"*No sweep data for {case}.*", "facts": ""}
    path = error_figure(rows, title, ylabel, images, f"sweep-{case}.png")
    facts = []
    for key, rs in groups(rows).items():
        rs = sorted([r for r in rs if r.get("error") is not None], key=lambda r: r["h"])
        if not rs:
            continue
        label = style(rs[0])["label"]
        # Observed order over the finest half of the steps it took as asked
        # (an explicit step held at its limit has no order to show).
        free = [r for r in rs if r["h_mean"] >= 0.999 * r["h"]]
        fine = free[:max(2, len(free) // 2 + 1)]
        p = slope([r["h_mean"] for r in fine], [r["error"] for r in fine]) if len(fine) >= 2 else None
        capped = [r for r in rs if r["h_mean"] < 0.999 * r["h"]]
        worst = max(rs, key=lambda r: r["h"])
        best = min(rs, key=lambda r: r["h"])
        order = (f"observed order {g(p, 2)} (h = {g(fine[0]['h'])} to {g(fine[-1]['h'])} s)" if p is not None
                 else "no observed order (held at its stability limit at nearly every requested h)")
        s = (f"{label}: {order}; error {g(worst['error'])} in {g(worst['wall_s'])} s at the largest h = "
             f"{g(worst['h'])} s, {g(best['error'])} in {g(best['wall_s'])} s at the smallest, h = {g(best['h'])} s")
        if capped:
            c = max(capped, key=lambda r: r["h"])
            s += (f"; sub-stepped to its stability limit for h >= {g(min(r['h'] for r in capped))} s "
                  f"(at h = {g(c['h'])} s the mean sub-step was {g(c['h_mean'])} s, {c['substeps']} sub-steps)")
        failed = [r for r in rows if r.get("failed") and style(r)["label"] == label]
        if failed:
            s += f"; {len(failed)} configuration(s) failed: {failed[0]['failed']}"
        facts.append("- " + s + ".")
    fig = f"![{title}]({path})\n\n" + caption(meta, title + ": error against step (left) and wall time (right).")
    return {"fig": fig, "facts": "\n".join(facts)}


def per_substep(r):
    return r["wall_s"] / max(r["substeps"], 1)


def config_key(r):
    return (r["integrator"], None if r["integrator"] == "symplecticEuler" else r["preconditioner"])


def volume_case(sweep, meta, images):
    allrows = [r for r in sweep if r["sweep"] == "volume_squeezed_cluster"]
    if not allrows:
        return {"fig": "*No sweep data for the squeezed cluster.*", "facts": "", "table": "", "short": ""}
    frames = max(r["frames"] for r in allrows)
    rows = [r for r in allrows if r["frames"] == frames]
    short = [r for r in allrows if r["frames"] < frames]
    hs = sorted({r["h"] for r in rows})
    h0 = hs[len(hs) // 2] if len(hs) > 1 else hs[0]
    byp = [r for r in rows if r["h"] == h0]
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for key, rs in groups(byp).items():
        rs = sorted([r for r in rs if r.get("error") is not None], key=lambda r: r["passes"])
        if not rs:
            continue
        st = style(rs[0])
        ax[0].semilogy([r["passes"] for r in rs], [r["error"] for r in rs], linestyle="-", fillstyle="none", **st)
        ax[2].loglog([r["wall_s"] for r in rs], [r["error"] for r in rs], linestyle="none", fillstyle="none", **st)
        for r in rs:
            ax[2].annotate(str(r["passes"]), (r["wall_s"], r["error"]), fontsize=7, xytext=(3, 3),
                           textcoords="offset points")
    for a in ax:
        a.axhline(0.75, color="k", linestyle="--", linewidth=0.8)
        a.axhline(0.25, color="k", linestyle=":", linewidth=0.8)
        a.grid(True, alpha=0.3)
        a.set_ylabel("max relative volume error")
    ax[0].text(0.02, 0.75, "paper, uncorrected 0.75", fontsize=7, va="bottom", transform=ax[0].get_yaxis_transform())
    ax[0].text(0.02, 0.25, "paper, corrected 0.25", fontsize=7, va="bottom", transform=ax[0].get_yaxis_transform())
    ax[0].set_xlabel(f"correction passes per step (0: none), h = {g(h0)} s")
    ax[0].set_xticks(sorted({r["passes"] for r in byp}))
    ax[2].set_xlabel("wall time of the run [s] (labels: passes)")
    two = [r for r in rows if r["passes"] == 2 and r.get("error") is not None]
    for key, rs in groups(two).items():
        rs = sorted(rs, key=lambda r: r["h_mean"])
        ax[1].loglog([r["h_mean"] for r in rs], [r["error"] for r in rs], linestyle="-", fillstyle="none", **style(rs[0]))
        for r in rs:
            ax[1].annotate(f"h={g(r['h'], 2)}", (r["h_mean"], r["error"]), fontsize=7, xytext=(3, 3),
                           textcoords="offset points")
    ax[1].set_xlabel("mean sub-step taken [s] (2 passes; labels: requested h)")
    ax[0].legend(fontsize=7)
    n = rows[0].get("bubbles")
    fig.suptitle(f"Squeezed cluster ({n} bubbles, {frames} frames at 30 Hz): volume error", fontsize=11)
    fig.tight_layout()
    path = save(fig, images, "sweep-volume.png")

    def cell(rs, p):
        r = [x for x in rs if x["passes"] == p]
        if not r:
            return "–"
        r = r[0]
        if r.get("error") is None:
            return "failed: " + r.get("failed", "?")
        return f"{g(r['error'])} ({g(r['wall_s'])} s, {r['substeps']} sub-steps)"

    passes = sorted({r["passes"] for r in byp})
    head = ["| configuration | " + " | ".join(("no correction" if p == 0 else f"{p} pass" + ("es" if p > 1 else ""))
                                            for p in passes) + " |", "|---|" + "---|" * len(passes)]
    t = list(head)
    for k in sorted(groups(byp).keys(), key=lambda k: list(STYLE).index(k)):
        t.append(f"| {STYLE[k]['label']} | " + " | ".join(cell([x for x in byp if config_key(x) == k], p) for p in passes) + " |")
    st = ""
    if short:
        sf = short[0]["frames"]
        sp = sorted({r["passes"] for r in short})
        st = [f"The explicit step over the first {sf} frames only (its full run takes many minutes), next to the "
              "default implicit solver over the same frames:", "",
              "| configuration | " + " | ".join(("no correction" if p == 0 else f"{p} passes") for p in sp) + " |",
              "|---|" + "---|" * len(sp)]
        for k in sorted(groups(short).keys(), key=lambda k: list(STYLE).index(k)):
            st.append(f"| {STYLE[k]['label']} | " + " | ".join(cell([x for x in short if config_key(x) == k], p) for p in sp) + " |")
        ex = [r for r in short if r["integrator"] == "symplecticEuler" and r.get("error") is not None]
        im = [r for r in short if r["integrator"] == "implicitEuler" and r.get("error") is not None]
        pairs = [(e, i) for e in ex for i in im if e["passes"] == i["passes"] and i["wall_s"] > 0]
        if pairs:
            st += ["", "Explicit against implicit over the same frames: " + "; ".join(
                f"{'no correction' if e['passes'] == 0 else str(e['passes']) + ' passes'}: "
                f"{g(e['substeps'] / max(i['substeps'], 1), 2)}x the sub-steps, {g(e['wall_s'] / i['wall_s'], 2)}x the time, "
                f"error {g(e['error'])} against {g(i['error'])}" for e, i in pairs) + "."]
        st = "\n".join(st)
    ref = [r for r in byp if config_key(r) == ("implicitEuler", "blockJacobi")]
    facts = []
    if ref:
        e = {r["passes"]: r for r in ref if r.get("error") is not None}
        if 0 in e:
            facts.append(f"- Without correction the worst bubble's volume is off by {g(e[0]['error'])} "
                         f"(mean {g(e[0].get('mean'))}; the paper reports 0.75 for its scenes).")
        corr = [p for p in sorted(e) if p]
        if corr:
            facts.append("- With correction (block-Jacobi): " + ", ".join(
                f"{p} pass{'es' if p > 1 else ''} {g(e[p]['error'])} at {g(per_substep(e[p]), 2)} s per sub-step"
                for p in corr) + (f", against {g(per_substep(e[0]), 2)} s without" if 0 in e else "")
                + " (the paper reports 0.25 with its one pass).")
        subs = [r["substeps"] for r in byp if r["integrator"] == "implicitEuler"]
        if subs:
            facts.append(f"- The number of sub-steps a run needs (the displacement limit shortens steps where bubbles "
                         f"would move too far) varies from {min(subs)} to {max(subs)} between these runs, so their run "
                         "times say less than the time per sub-step.")
        pcs = {r["preconditioner"]: r for r in byp if r["integrator"] == "implicitEuler" and r["passes"] == 2}
        if len(pcs) > 1:
            fastest = min(pcs.values(), key=per_substep)
            facts.append("- Preconditioners at 2 passes: " + ", ".join(
                f"{k} {g(per_substep(v), 2)} s per sub-step ({g(v['pcg_iterations'] / max(v['substeps'], 1), 2)} PCG "
                f"iterations per sub-step; {g(v['wall_s'])} s for the run)" for k, v in pcs.items())
                + f"; cheapest per sub-step: {fastest['preconditioner']}.")
    fig = f"![volume error]({path})\n\n" + caption(
        meta, "Squeezed cluster: maximum volume error against correction passes (left), step (middle) and "
              "wall time (right); dashed 0.75 and dotted 0.25 are the paper's maxima without and with correction.")
    return {"fig": fig, "facts": "\n".join(facts), "table": "\n".join(t), "short": st}


def burst_case(sweep, meta, images):
    rows = [r for r in sweep if r["sweep"] == "burst_lifetime_dt"]
    if not rows:
        return {"fig": "*No sweep data for the burst lifetimes.*", "facts": ""}
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    facts = []
    for metric, label, c in (("median_lifetime_error_hazard_law", "hazard law (default)", "C0"),
                             ("median_lifetime_error_paper_law", "paper's per-step law", "C3")):
        rs = sorted([r for r in rows if r["metric"] == metric and r.get("error") is not None], key=lambda r: r["h"])
        if not rs:
            continue
        ax[0].semilogx([r["h"] for r in rs], [r["median_s"] for r in rs], "o-", color=c, label=label)
        ax[1].loglog([r["wall_s"] for r in rs], [max(r["error"], 1e-4) for r in rs], "o-", color=c, label=label)
        facts.append(f"- {label}: median lifetime " + ", ".join(f"{g(r['median_s'])} s" for r in rs)
                     + " at h = " + ", ".join(g(r["h"]) for r in rs) + f" s (analytic {g(rs[0]['analytic_median_s'])} s, "
                     f"largest error {g(max(r['error'] for r in rs))}).")
    ax[0].axhline(rows[0]["analytic_median_s"], color="k", linestyle="--", linewidth=0.8, label="analytic (hazard)")
    ax[0].set_xlabel("step h [s]")
    ax[0].set_ylabel("median lifetime [s]")
    ax[1].set_xlabel("wall time of the run [s]")
    ax[1].set_ylabel("relative error of the median")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(f"Burst lifetimes ({rows[0].get('bubbles')} floating bubbles)", fontsize=11)
    fig.tight_layout()
    path = save(fig, images, "sweep-burst.png")
    return {"fig": f"![burst lifetimes]({path})\n\n" + caption(
        meta, "Median burst lifetime against step (left) and its error against wall time (right; errors below 1e-4, "
              "where the median falls on the analytic one, are drawn at 1e-4)."),
        "facts": "\n".join(facts)}


# --- performance -------------------------------------------------------------

PHASES = ["geometry", "sampling", "classification", "forces", "assembly", "solve", "walls", "volume", "topology"]


def read_bench(data):
    """{kind: {N: summary}} and {(kind, N): meta} from data/bench/KIND-N.json."""
    runs, metas = {"geometry": {}, "step": {}, "frame": {}, "pc": {}}, {}
    d = os.path.join(data, "bench")
    if not os.path.isdir(d):
        return runs, metas
    for f in sorted(os.listdir(d)):
        m = re.match(r"^(geometry|step|frame)-(\d+)\.json$", f)
        p = re.match(r"^pc-(\w+)-(\d+)\.json$", f)
        if not m and not p:
            continue
        rows = read_jsonl(os.path.join(d, f))
        if not rows:
            continue
        if p:
            runs["pc"][p.group(1)] = rows[-1]
            metas[("pc", int(p.group(2)), p.group(1))] = read_meta(d, f[:-5])
            continue
        kind, n = m.group(1), int(m.group(2))
        runs[kind][n] = rows[-1]
        metas[(kind, n)] = read_meta(d, f[:-5])
    return runs, metas


def bench_caption(metas, kinds, what):
    ms = {k: m for k, m in metas.items() if m and k[0] in kinds}
    if not ms:
        return "*No data.*"
    first = next(iter(ms.values()))
    by = {}
    for key, m in sorted(ms.items(), key=lambda kv: (kv[0][1], kv[0][0], kv[0][2:])):
        kind, n = key[0], key[1]
        label = f"{bubbles(n)} {kind}" + (f" {key[2]}" if len(key) > 2 else "")
        by.setdefault((m["command"], m["commit"], m.get("quick")), []).append(
            f"{label} {m['date'][11:]} (load {m['load_start'].split()[0]} to {m['load_end'].split()[0]}, {m['seconds']} s)")
    parts = [f"`{c}` at commit {commit}, {first['date'][:10]}: " + ", ".join(v) + ("; **quick run**" if q else "")
             for (c, commit, q), v in by.items()]
    return f"*{what} Made on {first['cpu']} ({first['nproc']} cores) by " + "; ".join(parts) + ".*"


def bench(data, images):
    runs, metas = read_bench(data)
    geo, step, frame, pcs = runs["geometry"], runs["step"], runs["frame"], runs["pc"]
    out = {}
    if pcs:
        t = ["| preconditioner | bubbles | step s | solve s | PCG iterations per step | sub-steps per advance | step / floor |",
             "|---|---|---|---|---|---|---|"]
        for k in ("jacobi", "blockJacobi", "incompleteCholesky"):
            if k in pcs:
                r = pcs[k]
                t.append(f"| {k} | {bubbles(r['bubbles'])} | {g(r['step_s'])} | {g(r['solve_s'])} | "
                         f"{g(r['pcg_iterations'])} | {g(r['substeps'])} | {g(r['ratio'])} |")
        best = min(pcs.values(), key=lambda r: r["ratio"])
        out["pc_table"] = ("\n".join(t) + f"\n\nLowest step / floor: {best['preconditioner']}.\n\n"
                           + bench_caption(metas, ("pc",), "The step benchmark with each preconditioner "
                                           "(same foam, warm-up and repeats)."))
    else:
        out["pc_table"] = "*No preconditioner data.*"
    if not step and not geo:
        for k in ("bench_fig", "bench_table", "bench_facts", "frame_fig", "frame_table", "memory_table", "pc_table"):
            out[k] = "*No benchmark data.*"
        return out, metas
    ns = sorted(set(step) | set(geo))
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.6), gridspec_kw={"width_ratios": [1.5, 1]})
    sn = sorted(step)
    markers = "osv^<>ph*"
    if sn:
        ax[0].loglog(sn, [step[n]["step_s"] for n in sn], "k-o", linewidth=2.5, label="step (all phases)")
        ax[0].loglog(sn, [step[n]["floor_s"] for n in sn], "k--", linewidth=2.5, label="floor: bare CGAL triangulation")
        for i, ph in enumerate(PHASES):
            ys = [step[n].get(ph + "_s", 0) for n in sn]
            if max(ys) > 0:
                ax[0].loglog(sn, [max(y, 1e-5) for y in ys], marker=markers[i], markersize=4, linewidth=1,
                             color=f"C{i}", label=f"phase: {ph}")
    gn = sorted(geo)
    if gn:
        ax[0].loglog(gn, [geo[n]["geometry_s"] for n in gn], ":", color="grey", marker="d", linewidth=2,
                     label="geometry benchmark\n(triangulation + contacts + volumes)")
    ax[0].set_xlabel("bubbles N")
    ax[0].set_ylabel("seconds per step (median; phases below 1e-5 s drawn at 1e-5)")
    ax[0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax[0].grid(True, which="major", alpha=0.3)
    if sn:
        ax[1].semilogx(sn, [step[n]["ratio"] for n in sn], "k-o", label="step / floor")
    if gn:
        ax[1].semilogx(gn, [geo[n]["ratio_paired"] for n in gn], "-d", color="grey", label="geometry / floor (paired)")
    ax[1].axhline(TARGET_STEP_RATIO, color="k", linestyle="--", linewidth=0.8, label=f"step target {TARGET_STEP_RATIO}")
    ax[1].axhline(TARGET_GEOMETRY_RATIO, color="grey", linestyle=":", linewidth=0.8,
                  label=f"geometry target {TARGET_GEOMETRY_RATIO}")
    ax[1].set_xlabel("bubbles N")
    ax[1].set_ylabel("time / floor (same run)")
    ax[1].set_ylim(bottom=0)
    ax[1].legend(fontsize=7)
    ax[1].grid(True, alpha=0.3)
    fig.suptitle("frothBench: time per step and per phase, against the bare CGAL triangulation of the same bubbles",
                 fontsize=10)
    fig.tight_layout()
    path = save(fig, images, "bench-scaling.png")
    out["bench_fig"] = f"![scaling]({path})\n\n" + bench_caption(
        metas, ("geometry", "step"), "Left: median time per step of the step benchmark, its phases, and the floor, against N (log-log). "
              "Right: the same run's ratio to the floor, and the geometry benchmark's paired ratio.")
    t = ["| N | repeats | floor s | step s | step/floor | geometry s | sampling+classification s | forces+assembly s | "
         "solve s (PCG it.) | volume s | advance s (sub-steps) | geometry bench: geometry/floor (paired) |", "|---" * 12 + "|"]
    for n in ns:
        s = step.get(n)
        gg = geo.get(n)
        if s:
            t.append(f"| {bubbles(n)} | {s['repeat']} | {g(s['floor_s'])} | {g(s['step_s'])} | {g(s['ratio'])} | "
                     f"{g(s['geometry_s'])} | {g(s['sampling_s'] + s['classification_s'])} | "
                     f"{g(s['forces_s'] + s['assembly_s'])} | {g(s['solve_s'])} ({g(s['pcg_iterations'])}) | "
                     f"{g(s['volume_s'])} | {g(s['advance_s'])} ({g(s['substeps'])}) | {g(gg['ratio_paired']) if gg else '–'} |")
        else:
            t.append(f"| {bubbles(n)} | – | – | – | – | – | – | – | – | – | – | {g(gg['ratio_paired'])} |")
    out["bench_table"] = "\n".join(t)
    facts = []
    for n in (100000, 1000000):
        if n in geo:
            r = geo[n]["ratio_paired"]
            facts.append(f"- Geometry at {bubbles(n)}: {g(r)}x the bare triangulation (target <= {TARGET_GEOMETRY_RATIO}: "
                         f"{'met' if r <= TARGET_GEOMETRY_RATIO else '**missed**'}).")
        else:
            facts.append(f"- Geometry at {bubbles(n)}: not measured in this run.")
        if n in step:
            r = step[n]["ratio"]
            facts.append(f"- Step at {bubbles(n)}: {g(r)}x the bare triangulation (target <= {TARGET_STEP_RATIO}: "
                         f"{'met' if r <= TARGET_STEP_RATIO else '**missed**'}); {g(step[n]['substeps'])} sub-step(s) "
                         f"per advance of h = {g(step[n]['h'])} s, {g(step[n]['pcg_iterations'])} PCG iterations per step.")
        else:
            facts.append(f"- Step at {bubbles(n)}: not measured in this run.")
    if sn:
        big = sn[-1]
        s = step[big]
        top = sorted(PHASES, key=lambda ph: -s.get(ph + "_s", 0))[:3]
        facts.append(f"- Where the time goes at {bubbles(big)}: " + ", ".join(
            f"{ph} {g(100 * s[ph + '_s'] / s['step_s'], 2)} %" for ph in top) + " of the step.")
    out["bench_facts"] = "\n".join(facts)
    targets = []
    for n in (100000, 1000000):
        r = geo.get(n, {}).get("ratio_paired")
        targets.append((f"geometry / bare triangulation at {bubbles(n)}", f"<= {TARGET_GEOMETRY_RATIO}", r,
                        None if r is None else r <= TARGET_GEOMETRY_RATIO))
    for n in (100000, 1000000):
        r = step.get(n, {}).get("ratio")
        targets.append((f"step / bare triangulation at {bubbles(n)}", f"<= {TARGET_STEP_RATIO}", r,
                        None if r is None else r <= TARGET_STEP_RATIO))
    b = geo.get(1000000, {}).get("bytes_per_bubble")
    targets.append(("geometry bytes per bubble at 1M", f"<= {TARGET_BYTES}", b, None if b is None else b <= TARGET_BYTES))
    out["_targets"] = targets

    # 30 Hz frames against the paper.
    if frame:
        fn = sorted(frame)
        fig, ax = plt.subplots(figsize=(6.5, 3.8))
        xs = np.arange(len(fn))
        w = 0.27
        ax.bar(xs - w, [frame[n]["advance_s"] for n in fn], width=w, color="C0", label="froth (this machine)")
        ax.bar(xs, [2 * frame[n]["step_s"] for n in fn], width=w, color="C0", alpha=0.4, hatch="//",
               label="froth at the minimum 2 sub-steps")
        for i, n in enumerate(fn):
            if n in PAPER_FRAME:
                lo, hi = PAPER_FRAME[n]
                ax.bar(i + w, hi - lo, bottom=lo, width=w, color="C7", alpha=0.7,
                       label="paper (its hardware)" if i == 0 else None)
        ax.set_yscale("log")
        ax.set_xticks(xs)
        ax.set_xticklabels([bubbles(n) for n in fn])
        ax.set_xlabel("bubbles")
        ax.set_ylabel("seconds per 30 Hz frame")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = save(fig, images, "bench-frame.png")
        out["frame_fig"] = f"![frames]({path})\n\n" + bench_caption(
            metas, ("frame",), "Time to advance the foam by 1/30 s (median; sub-steps of at most 0.02 s), the same at "
                  "the minimum 2 sub-steps (hatched), and the paper's reported range on its hardware (grey).")
        t = ["| scene | froth s/frame | sub-steps per frame | s per sub-step | at the minimum 2 sub-steps, s/frame | "
             "PCG iterations per sub-step | paper s/frame (its hardware) | froth / paper (midpoint) |",
             "|---|---|---|---|---|---|---|---|"]
        for n in fn:
            lo, hi = PAPER_FRAME.get(n, (None, None))
            r = frame[n]["advance_s"]
            t.append(f"| {bubbles(n)} | {g(r)} | {g(frame[n]['substeps'])} | {g(frame[n]['step_s'])} | "
                     f"{g(2 * frame[n]['step_s'])} | {g(frame[n]['pcg_iterations'])} | "
                     f"{g(lo)}–{g(hi)} | {g(r / (0.5 * (lo + hi))) if lo else '–'} |")
        where = []
        for n in fn:
            if n in PAPER_FRAME:
                lo, hi = PAPER_FRAME[n]
                m = 2 * frame[n]["step_s"]
                where.append(f"{bubbles(n)} {g(m)} s ({'inside' if lo <= m <= hi else 'below' if m < lo else 'above'} "
                             f"the paper's {g(lo)}–{g(hi)} s)")
        if where:
            close = all(0.5 * PAPER_FRAME[n][0] <= 2 * frame[n]["step_s"] <= 2 * PAPER_FRAME[n][1]
                        for n in fn if n in PAPER_FRAME)
            t += ["", "At the minimum 2 sub-steps a frame would take " + ", ".join(where)
                  + (": within 2x of the paper's range at every size, so what multiplies the cost here is the number "
                     "of sub-steps the benchmark foam's relaxation forces." if close else ".")]
        out["frame_table"] = "\n".join(t)
    else:
        out["frame_fig"] = out["frame_table"] = "*No frame data.*"

    t = ["| N | geometry: bytes per bubble (peak RSS of the power diagram) | step: peak bytes per bubble (foam, geometry, system, solver) |",
         "|---|---|---|"]
    for n in ns:
        t.append(f"| {bubbles(n)} | {g(geo[n]['bytes_per_bubble'], 4) if n in geo else '–'} | "
                 f"{g(step[n].get('peak_bytes_per_bubble'), 4) if n in step else '–'} |")
    out["memory_table"] = "\n".join(t)
    if 1000000 in geo:
        b = geo[1000000]["bytes_per_bubble"]
        out["memory_table"] += (f"\n\nGeometry at 1M: {g(b, 4)} bytes per bubble (target <= {TARGET_BYTES}: "
                                f"{'met' if b <= TARGET_BYTES else '**missed**'}).")
    return out, metas


# --- stability and tutorials -------------------------------------------------

def stability(data, meta):
    p = os.path.join(data, "stability.log")
    if not os.path.exists(p):
        return "*No stability data.*"
    lines = open(p, errors="replace").read().splitlines()
    rows = []
    on = False
    for line in lines:
        if line.startswith("case ") and "bubbles" in line:
            on = True
            continue
        if on:
            if not line.strip() or line.startswith("["):
                break
            m = re.match(r"^(.*?)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)$", line)
            if m:
                rows.append(m.groups())
    tests = re.findall(r"^\[\s+(OK|FAILED)\s+\] (Stability\.\w+)", "\n".join(lines), re.M)
    failed = [t for s, t in tests if s == "FAILED"]
    out = ["| case | bubbles | steps | max PCG iterations | max dV/V | max speed m/s | time s |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append("| " + " | ".join(r) + " |")
    verdict = (f"{len([t for s, t in tests if s == 'OK'])} of {len(tests)} stability tests passed"
               + (": **failed " + ", ".join(failed) + "**" if failed else "") + ".")
    return "\n".join(out) + "\n\n" + verdict + "\n\n" + caption(meta, "The hard-case suite (tests/dynamics/testStability.cpp).")


def tutorials(data, meta):
    p = os.path.join(data, "tutorials.json")
    if not os.path.exists(p):
        return "*No tutorial data.*"
    rows = json.load(open(p))
    before = {}
    pb = os.path.join(data, "tutorials_before.json")
    if os.path.exists(pb):
        before = {r["tutorial"]: r for r in json.load(open(pb))}
    out = ["| tutorial | run | end time s | bubbles at the end | froth share of the run's CPU (before) | froth / interFoam's own | "
           "sub-steps per fluid step: median, p90, max (before) | interFoam ExecutionTime s | log date |",
           "|---|---|---|---|---|---|---|---|---|"]
    missing = []
    for r in rows:
        if not r["run"]:
            missing.append(r["tutorial"])
            out.append(f"| {r['tutorial']} | not run (no log.interFoam) | | | | | | | |")
            continue
        ratio = r.get("cpu_ratio_to_fluid")
        share = r.get("cpu_share")
        # The 25 % budget is the flagship's (issue: "on the flagship
        # tutorial"); the other scenes are foams on small meshes.
        flagship = r["tutorial"] == FLAGSHIP
        if flagship:
            TUTORIAL_TARGETS.append((f"froth / interFoam's own CPU time, {r['tutorial']}", "<= 25 %",
                                     None if ratio is None else f"{g(100 * ratio, 3)} %",
                                     None if ratio is None else ratio <= TARGET_FLUID_SHARE))
        verdict = "" if ratio is None or not flagship else (
            " (target <= 25 %: met)" if ratio <= TARGET_FLUID_SHARE else " (target <= 25 %: **missed**)")
        b0 = before.get(r["tutorial"], {})
        was = f" ({g(100 * b0['cpu_share'], 3)} %)" if b0.get("cpu_share") is not None else ""
        sub = (f"{g(r['substeps_median'])}, {g(r['substeps_p90'])}, {g(r['substeps_max'])}" if "substeps_median" in r else "–")
        if b0.get("substeps_median") is not None:
            sub += f" ({g(b0['substeps_median'])}, {g(b0['substeps_p90'])}, {g(b0['substeps_max'])})"
        out.append(f"| {r['tutorial']} | {'yes' if r.get('complete') else 'incomplete'} | {g(r.get('time'))} | "
                   f"{r.get('bubbles', '–')} | {g(100 * share, 3) + ' %' if share is not None else '–'}{was} | "
                   f"{g(100 * ratio, 3) + ' %' + verdict if ratio is not None else '–'} | {sub} | {g(r.get('execution_s'))} | "
                   f"{r.get('log_date', '')} |")
    s = "\n".join(out)
    if missing:
        s += "\n\nNot run: " + ", ".join(missing) + " (run `doc/report/Allrun --run-tutorials`, or the tutorial's Allrun, first)."
    if before:
        s += ("\n\n(before): the same tutorials at commit " + next(iter(before.values())).get("commit", "?") +
              ", before the foam was made to come to rest (data/tutorials_before.json).")
    return s + "\n\n" + caption(meta, "froth's CPU share from the last report line of each tutorial's log.interFoam; "
                                        "sub-steps from its froth.dat.")


# The paper's timing scenes (frothBench --scene), beside the paper's own
# seconds per frame (2011, one core of an i5) and the targets.
PAPER_SCENES = [("soap4k", "4K soap pile", "0.6–2.0", 0.1), ("coke16k", "16K coke bubbles", "0.5–2.8", 0.3),
                ("coke16k_md1", "16K coke bubbles, maxDisplacement 1, one volume pass", "0.5–2.8", 0.3),
                ("coke16k_md05", "16K coke bubbles, maxDisplacement 0.5, one volume pass (the other presets')", "0.5–2.8", 0.3),
                ("coke100k", "100K coke bubbles", "13–17", 2.0)]


def scene_summary(path):
    rows = [r for r in read_jsonl(path) if r.get("summary")]
    return rows[-1] if rows else None


def slip(x):
    """The slip ratio, '–' for a run from before it was measured."""
    return "–" if x is None or x < 0 else g(x)


def scenes(data):
    # The machine's floor when a scene ran (its meta's, else the scenes'):
    # seconds a frame over it compare runs of days whose speed differs.
    fp = os.path.join(data, "scenes", "floor.json")
    floor0 = json.load(open(fp))["floor_s"] if os.path.exists(fp) else None
    out = ["| scene | bubbles (alive at the end) | CPU s/frame median (max) | floors a frame | paper s/frame | target | "
           "sub-steps/frame median, after 1 s, max, first | speed / v_t own size, cluster, slip | restless at the end | "
           "volume error p50, p99, max at the end (max in the run) | below half, hidden | layers | kept (rest) |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    metas = {}
    for name, what, paper, target in PAPER_SCENES:
        p = os.path.join(data, "scenes", name + ".jsonl")
        r = scene_summary(p) if os.path.exists(p) else None
        if r is None:
            frames = [f for f in read_jsonl(p) if "frame" in f] if os.path.exists(p) else []
            if not frames:
                out.append(f"| {what} | not run | | | {paper} | <= {target} | | | | | | | |")
                continue
            # A run stopped early: its frames so far (the entry phase only).
            metas[name] = read_meta(data, "scenes/" + name)
            secs = sorted(f.get("cpu_s", f["seconds"]) for f in frames)
            subs = [f["substeps"] for f in frames]
            out.append(f"| {what}, first {len(frames)} frames only | {frames[-1]['alive']} | {g(secs[len(secs) // 2])} "
                       f"({g(secs[-1])}) | – | {paper} | <= {target}: **missed** | –, –, {max(subs)}, {subs[0]} | "
                       f"{g(max(f['speed_ratio'] for f in frames))}, {g(max(f.get('speed_ratio_cluster', 0) for f in frames))}, "
                       f"{slip(max(f.get('slip_ratio', -1) for f in frames))} | "
                       f"{g(100 * frames[-1]['restless'])} % | – | – | {g(frames[-1]['layers'])} | – |")
            continue
        metas[name] = read_meta(data, "scenes/" + name)
        # One core's time: the process's CPU seconds where the run has them
        # (wall time on this shared machine counts the other jobs too).
        med, top = r.get("cpu_median", r["seconds_median"]), r.get("cpu_max", r["seconds_max"])
        ok = "met" if med <= target else "**missed**"
        # A shortened run (under the scene's 4 s): its first frames only.
        if r["frames"] < 120:
            what = f"{what}, first {r['frames']} frames only"
            r = dict(r, substeps_median_after_1s=None)
        floor = metas[name].get("floor_s", floor0) if metas[name] else floor0
        out.append(f"| {what} | {r['bubbles']} ({r['alive_end']}) | {g(med)} ({g(top)}) | {g(med / floor) if floor else '–'} | "
                   f"{paper} | <= {target}: {ok} | {g(r['substeps_median'])}, {g(r['substeps_median_after_1s'])}, "
                   f"{g(r['substeps_max'])}, {g(r['substeps_first'])} | {g(r['speed_ratio_max'])}, "
                   f"{g(r.get('speed_ratio_cluster_max'))}, {slip(r.get('slip_ratio_max', -1))} | {g(100 * r['restless_end'])} % | "
                   f"{g(r['vol_p50_end'])}, {g(r['vol_p99_end'])}, {g(r['vol_max_end'])} ({g(r['vol_max_run'])}) | "
                   f"{r['below_half_end']}, {r['hidden_end']} | {g(r['layers_end'])} | {g(r['kept_rest'])} |")
    s = "\n".join(out)
    for name, m in metas.items():
        s += "\n\n" + caption(m, f"Scene {name}.")
        if m and m.get("floor_s"):
            s += (f" *A bare CGAL triangulation of 100,000 bubbles took {g(m['floor_s'])} s on the machine that day "
                  f"(`frothBench --phase geometry --bubbles 100000 --repeat 3`): the floors column divides by it.*")
    # How fast the machine was when the scenes ran: its floor then (the
    # seconds above are one core's of a shared machine whose speed varies
    # from day to day) against section 2's.
    p = os.path.join(data, "scenes", "floor.json")
    if os.path.exists(p):
        f = json.load(open(p))
        bench = os.path.join(data, "bench", "geometry-100000.json")
        then = ""
        if os.path.exists(bench):
            b = read_jsonl(bench)
            if b and b[-1].get("floor_s"):
                then = f"; in section 2's run, {g(b[-1]['floor_s'])} s"
        s += (f"\n\nThe machine's speed when the scenes ran: a bare CGAL triangulation of {f['bubbles']:,} "
              f"bubbles took {g(f['floor_s'])} s (`{f['command']}`, {f['date']}{then}); the floors column divides "
              f"by it, or by a scene's own where its caption gives one.")
    return s


def scene_facts(data):
    """The scenes' numbers that the text quotes: the coke 16K speed ratios,
    the soap and 100K slips, the 100K scene's first-frame sub-steps, the
    soap scene's and the verification foam head's restless shares."""
    def summary_of(name):
        p = os.path.join(data, "scenes", name + ".jsonl")
        return scene_summary(p) if os.path.exists(p) else None
    c16k, soap, k100 = summary_of("coke16k"), summary_of("soap4k"), summary_of("coke100k")
    def get(r, key):
        return g(r[key]) if r and r.get(key) is not None else "(not run)"
    head = [r for r in (read_jsonl(os.path.join(data, "verify.jsonl")) if os.path.exists(os.path.join(data, "verify.jsonl")) else [])
            if r.get("case") == "foam_head" and r.get("metric") == "restless_share_after_2s_alone"]
    def fast(name):
        """A scene's fast regions: per region, its bubbles, the neighbours
        moved with them and its own steps; the share of sub-steps with one."""
        p = os.path.join(data, "scenes", name + ".jsonl")
        frames = [f for f in read_jsonl(p) if "frame" in f and "fast_regions" in f] if os.path.exists(p) else []
        regions = sum(f["fast_regions"] for f in frames)
        if not regions:
            return {k: "(not run)" for k in ("bubbles", "neighbours", "steps", "share")}
        per = lambda key: g(sum(f[key] for f in frames) / regions)
        return {"bubbles": per("fast_bubbles"), "neighbours": per("fast_neighbours"), "steps": per("fast_steps"),
                "share": g(100 * regions / sum(f["substeps"] for f in frames))}
    f16, f100 = fast("coke16k"), fast("coke100k")
    def phase_median(name, phase):
        """A scene's median CPU seconds a frame over the frames of one phase."""
        p = os.path.join(data, "scenes", name + ".jsonl")
        secs = sorted(f.get("cpu_s", f["seconds"]) for f in (read_jsonl(p) if os.path.exists(p) else [])
                      if "frame" in f and f.get("phase") == phase)
        if not secs:
            return "(not run)"
        n = len(secs)
        return g(secs[n // 2] if n % 2 else 0.5 * (secs[n // 2 - 1] + secs[n // 2]))
    return {"c16k_own": get(c16k, "speed_ratio_max"), "c16k_cluster": get(c16k, "speed_ratio_cluster_max"),
            "c16k_slip": get(c16k, "slip_ratio_max"), "soap_slip": get(soap, "slip_ratio_max"),
            "k100_slip": get(k100, "slip_ratio_max"), "k100_first": get(k100, "substeps_first"),
            "soap_restless": g(100 * soap["restless_end"]) if soap else "(not run)",
            "soap_layers": get(soap, "layers_end"),
            "head_restless": g(100 * head[0]["value"]) if head else "(not run)",
            "c16k_cpu": get(c16k, "cpu_median"), "k100_cpu": get(k100, "cpu_median"), "c16k_p99": get(c16k, "vol_p99_end"),
            "c16k_volrun": get(c16k, "vol_max_run"),
            "c16k_restless": g(100 * c16k["restless_end"]) if c16k else "(not run)",
            "k100_substeps": get(k100, "substeps_median"), "k100_substeps_later": get(k100, "substeps_median_after_1s"),
            "k100_entry_cpu": phase_median("coke100k", "entry"), "k100_rest_cpu": phase_median("coke100k", "rest"),
            "k100_below": get(k100, "below_half_end"), "k100_hidden": get(k100, "hidden_end"),
            "k100_p99": get(k100, "vol_p99_end"), "k100_p50": get(k100, "vol_p50_end"),
            "k100_alive": get(k100, "alive_end"), "k100_kept": get(k100, "kept_rest"),
            **{f"c16k_fast_{k}": v for k, v in f16.items()}, **{f"k100_fast_{k}": v for k, v in f100.items()}}


def scene_changes(data, name="soap2k_changes.jsonl"):
    p = os.path.join(data, "scenes", name)
    if not os.path.exists(p):
        return "*No data.*"
    out = ["| change (cumulative) | commit | s/frame median (CPU where measured) | sub-steps/frame median, after 1 s, max | speed / v_t max | "
           "restless at the end | volume error p99, max at the end (max in the run) | below half at the end |",
           "|---|---|---|---|---|---|---|---|"]
    for r in read_jsonl(p):
        out.append(f"| {r['change']} | {r['commit']} | {g(r.get('cpu_median', r['seconds_median']))} | {g(r['substeps_median'])}, "
                   f"{g(r['substeps_median_after_1s'])}, {g(r['substeps_max'])} | {g(r['speed_ratio_max'])} | "
                   f"{g(100 * r['restless_end'])} % | {g(r['vol_p99_end'])}, {g(r['vol_max_end'])} ({g(r['vol_max_run'])}) | "
                   f"{r['below_half_end']} |")
    return "\n".join(out)


# The geometry fuzzer (frothFuzz): one object per category and a summary.
FUZZ_WHAT = {
    "random": "dense overlapping balls, radii over a 5x range, scales 1e-3 to 1e3",
    "coincident": "centres repeated exactly, equal or other radii",
    "nearCoincident": "centres repeated 1e-16 to 1e-6 radii apart",
    "coplanar": "on z = const or a tilted plane (flat up to round-off), sometimes one ball off it",
    "collinear": "on an axis or a tilted line, sometimes one ball off it",
    "radiusSpread": "radii over up to 1e6, small balls on the big ones' spheres",
    "huge": "scaled by up to 1e150 and/or moved by up to 1e300",
    "tiny": "scaled by down to 1e-300",
    "nested": "balls inside balls: concentric, internally tangent, chains",
    "lattice": "cubic and square lattices, touching or overlapping",
    "zeroRadius": "some or all radii 0",
    "nonFinite": "NaN, +-Inf or a negative radius in build() or update(): must be refused",
    "ballGeometry": "the orthoscheme closed forms on random legs (0, tiny, huge, infinite)",
}


def fuzz(data):
    p = os.path.join(data, "fuzz.jsonl")
    rows = read_jsonl(p)
    cats = [r for r in rows if "category" in r]
    summ = [r for r in rows if r.get("summary")]
    if not cats or not summ:
        return "*No data: section not run.*"
    out = ["| category | what | cases | refused (InvalidInput) | pairs compared | ambiguous pairs | Monte Carlo samples | failed |",
           "|---|---|---|---|---|---|---|---|"]
    for r in cats:
        fails = ", ".join(f"{k} {v}" for k, v in r["kinds"].items())
        out.append(f"| {r['category']} | {FUZZ_WHAT.get(r['category'], '')} | {r['cases']} | {r['rejected']} | "
                   f"{r['pairs']} | {r['ambiguous']} | {r['samples']} | {r['failed']}{' (' + fails + ')' if fails else ''} |")
    s = summ[-1]
    out.append(f"| **all** | | {s['cases']} | {s['rejected']} | {s['pairs']} | {s['ambiguous']} | {s['samples']} | "
               f"{s['failed']} ({s['crashes']} crashes, {s['hangs']} hangs) |")
    firsts = [f for r in cats for f in r.get("first", [])]
    text = "\n".join(out)
    if firsts:
        text += "\n\nFirst failures (replay with `frothFuzz --replay CATEGORY SEED`):\n\n" + "\n".join(
            f"- `{f}`" for f in firsts[:12])
    return text + "\n\n" + caption(read_meta(data, "fuzz"),
                                    f"frothFuzz, {g(s['seconds'])} s from seed {s['seed']}, up to {s['max_bubbles']} balls a set.")


def soak(data):
    """One row per soak run (data/soak*.jsonl); a run stopped early shows its last progress line."""
    import glob
    out = ["| bubbles | sub-steps (advances) | foam time [s] | injected | burst | merged | killed | alive at the end | "
           "resident after warm-up, at the end [MB] | growth | min, max after warm-up [MB] | bookkeeping errors | "
           "non-finite | s per sub-step | |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    caps = []
    for p in sorted(glob.glob(os.path.join(data, "soak*.jsonl"))):
        rows = read_jsonl(p)
        summ = [r for r in rows if r.get("summary")]
        prog = [r for r in rows if r.get("soak") and not r.get("summary")]
        name = os.path.basename(p)[:-len(".jsonl")]
        meta = read_meta(data, name)
        if summ:
            r = summ[-1]
            out.append(f"| {r['bubbles']} | {r['substeps']} ({r['advances']}) | {g(r['t'])} | {r['injected']} | "
                       f"{r['burst']} | {r['merged']} | {r['killed']} | {r['alive']} | {g(r['rss_warm_mb'])}, "
                       f"{g(r['rss_end_mb'])} | {g(100 * r['rss_growth'])} % | {g(r['rss_min_mb'])}, {g(r['rss_max_mb'])} | "
                       f"{r['bookkeeping_errors']} | {r['non_finite']} | {g(r['seconds_per_substep'])} | "
                       f"{'pass' if r['pass'] else '**fail**'} |")
            caps.append(caption(meta, f"frothBench --soak, {r['bubbles']} bubbles, warm-up {r['warmup_substeps']} sub-steps."))
        elif prog:
            r = prog[-1]
            out.append(f"| {r['alive']} alive, **stopped early** | {r['substeps']} ({r['advance']}) | {g(r['t'])} | "
                       f"{r['injected']} | {r['burst']} | {r['merged']} | {r['killed']} | {r['alive']} | "
                       f"–, {g(r['rss_mb'])} (min, max of the run {g(min(q['rss_mb'] for q in prog))}, "
                       f"{g(max(q['rss_mb'] for q in prog))}) | – | – | balanced at every advance: "
                       f"{all(q['balanced'] for q in prog)} | – | {g(r['seconds'] / max(r['substeps'], 1))} | |")
            caps.append(caption(meta, "frothBench --soak, stopped before the end (the progress lines so far)."))
    if len(out) == 2:
        return "*No data: section not run.*"
    return "\n".join(out) + "\n\n" + "\n\n".join(caps)


def targets_table(rows):
    out = ["| target | goal | measured | |", "|---|---|---|---|"]
    for name, goal, value, ok in rows:
        out.append(f"| {name} | {goal} | {value if isinstance(value, str) else g(value)} | "
                   f"{'not measured' if ok is None else 'met' if ok else '**missed**'} |")
    return "\n".join(out)


def run_info(metas):
    ms = [m for m in metas.values() if m]
    if not ms:
        return "*No data.*"
    first = min(ms, key=lambda m: m["date"])
    last = max(ms, key=lambda m: m["date"])
    quick = any(m.get("quick") for m in ms)
    commits = sorted({m["commit"] for m in ms})
    commands = sorted({m["command"] for m in ms})
    s = (f"Data of {first['date']}"
         + (f" to {last['date']}" if last is not first and last["date"] != first["date"] else "")
         + f", {first['cpu']}, {first['nproc']} cores shared with other work (load averages are in each caption), "
           f"commit{'s' if len(commits) > 1 else ''} {', '.join(commits)}; "
           f"{sum(m['seconds'] for m in ms)} s of runs, by " + ", ".join(f"`{c}`" for c in commands) + ".")
    clean = [c.split("+")[0] for c in commits]
    if len(set(clean)) > 1:
        # Several commits: say whether what was measured (src/, tests/) differs.
        try:
            import subprocess
            top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
            measured = ["src", "tests/dynamics/testStability.cpp"]
            same = all(subprocess.run(["git", "-C", top, "diff", "--quiet", clean[0], c, "--"] + measured,
                                      capture_output=True).returncode == 0 for c in clean[1:])
            s += (" The measured code (src/ and the stability suite) is the same at all these commits." if same else
                  " **The measured code (src/, the stability suite) differs between these commits**: sections "
                  "may have measured different code.")
        except (OSError, ValueError):
            pass
    if any("+modified" in c for c in commits):
        s += " **Some data came from a working tree with uncommitted changes in src/ or tests/.**"
    if quick:
        s += " **This is a quick run (`--quick`): sizes and grids are reduced; do not quote its numbers.**"
    return s


def summary(sweep, bench_out):
    """The few numbers that say what each option costs and buys."""
    out = []
    vol = [r for r in sweep if r["sweep"] == "volume_squeezed_cluster" and r.get("error") is not None]
    if vol:
        frames = max(r["frames"] for r in vol)
        full = [r for r in vol if r["frames"] == frames]
        hs = sorted({r["h"] for r in full})
        h0 = hs[len(hs) // 2]
        bj = {r["passes"]: r for r in full if r["h"] == h0 and config_key(r) == ("implicitEuler", "blockJacobi")}
        if 0 in bj and len(bj) > 1:
            out.append("- **Volume correction passes** (squeezed cluster; single runs, see section 1): "
                       "the worst volume error goes from "
                       + f"{g(bj[0]['error'])} without correction to "
                       + ", ".join(f"{g(bj[p]['error'])} with {p}" for p in sorted(bj) if p)
                       + " passes, at " + ", ".join(f"{g(per_substep(bj[p]) / per_substep(bj[0]), 2)}x" for p in sorted(bj) if p)
                       + " the time per sub-step. The core's default is 1 pass; the verification uses 2.")
        pcs = {r["preconditioner"]: r for r in full
               if r["h"] == h0 and r["integrator"] == "implicitEuler" and r["passes"] == 2}
        if len(pcs) > 1:
            base = pcs.get("blockJacobi")
            errs = [v["error"] for v in pcs.values()]
            same = max(errs) <= 1.01 * min(errs)
            out.append("- **Preconditioner** (same cluster, 2 passes; single runs, see section 1): "
                       + ("the same error for all three (each solve converges to the same tolerance)" if same else
                          "errors " + ", ".join(f"{k} {g(v['error'])}" for k, v in pcs.items()))
                       + "; time per sub-step " + ", ".join(
                           f"{k} {g(per_substep(v), 2)} s" + (f" ({g(per_substep(v) / per_substep(base), 2)}x block-Jacobi)" if base and k != "blockJacobi" else "")
                           for k, v in pcs.items()) + ". At large N see the preconditioner table of section 2.")
        short = [r for r in vol if r["frames"] < frames]
        ex = [r for r in short if r["integrator"] == "symplecticEuler"]
        im = [r for r in short if r["integrator"] == "implicitEuler"]
        pairs = [(e, i) for e in ex for i in im if e["passes"] == i["passes"] == 2]
        if pairs:
            e, i = pairs[0]
            out.append(f"- **Explicit instead of implicit** (same cluster, first {e['frames']} frames, 2 passes): "
                       f"{g(e['substeps'] / max(i['substeps'], 1), 2)}x the sub-steps and {g(e['wall_s'] / i['wall_s'], 2)}x "
                       f"the run time, for a volume error of {g(e['error'])} against {g(i['error'])}; on a single bubble "
                       "(terminal velocity) the two cost and score the same. The implicit step buys stability at any "
                       "step the displacement limit allows.")
    tv = [r for r in sweep if r["sweep"] == "terminal_velocity" and r.get("error") is not None
          and r["integrator"] == "implicitEuler"]
    if len(tv) > 2:
        rs = sorted(tv, key=lambda r: r["h"])
        p = slope([r["h"] for r in rs[:len(rs) // 2 + 1]], [r["error"] for r in rs[:len(rs) // 2 + 1]])
        out.append(f"- **Step size** (implicit): terminal velocity error {g(rs[-1]['error'])} at h = {g(rs[-1]['h'])} s, "
                   f"{g(rs[0]['error'])} at h = {g(rs[0]['h'])} s (observed order {g(p, 2)}); a fixed simulated time "
                   "costs in proportion to the number of steps. The other cases' orders are listed in section 1.")
    bu = [r for r in sweep if r["sweep"] == "burst_lifetime_dt" and r.get("error") is not None]
    if bu:
        hz = max((r["error"] for r in bu if "hazard" in r["metric"]), default=None)
        pp = max((r["error"] for r in bu if "paper" in r["metric"]), default=None)
        out.append(f"- **Burst law**: the default hazard law's median lifetime is within {g(100 * hz, 2)} % of the "
                   f"analytic one at every step tried; the paper's per-step law is off by up to {g(100 * pp, 2)} %. Same cost.")
    return "\n".join(out) if out else "*No sweep data.*"


def tolerance_case(sweep, meta):
    """The PCG tolerance on the squeezed cluster (sweep pcg_tolerance): a table and a summary line."""
    rows = [r for r in sweep if r["sweep"] == "pcg_tolerance"]
    if not rows:
        return "*No sweep data for the PCG tolerance.*", ""
    first = {r["tolerance"]: r for r in rows if r["metric"] == "first_frame_centre_error_in_r"}
    full = {r["tolerance"]: r for r in rows if r["metric"] == "mean_height_error_in_r"}
    tols = sorted(set(first) | set(full))
    t = ["| PCG tolerance | PCG iterations per sub-step | time per sub-step s | centres after 1 frame, off by (r) | "
         "mean height after the run, off by (r) | max relative volume error |", "|---" * 6 + "|"]
    for tol in tols:
        f, u = first.get(tol), full.get(tol)
        if u and u.get("error") is None:
            t.append(f"| {g(tol)} | failed: {u.get('failed', '?')} | | | | |")
            continue
        t.append(f"| {g(tol)} | {g(u['pcg_iterations'] / max(u['substeps'], 1), 3) if u else '–'} | "
                 f"{g(per_substep(u), 2) if u else '–'} | {g(f['error']) if f and f.get('error') is not None else '–'} | "
                 f"{g(u['error']) if u else '–'} | {g(u.get('max_relative_volume_error')) if u else '–'} |")
    r0 = next(iter(full.values()), None) or next(iter(first.values()))
    ref = r0.get("reference_max_relative_volume_error")
    table = "\n".join(t) + "\n\n" + caption(
        meta, f"Squeezed cluster ({r0.get('bubbles')} bubbles, fixed sub-steps of {g(r0['h'])} s, 2 passes, "
              f"{r0.get('frames', '?')} frames) against runs solved to 1e-11 (whose max volume error is {g(ref)}).")
    line = ""
    if 1e-4 in full and 1e-6 in full and 1e-8 in full:
        a, b, c = full[1e-4], full[1e-6], full[1e-8]
        line = (f"- **PCG tolerance** (same cluster, fixed sub-steps; see section 1): 1e-4, the default, takes "
                f"{g(a['pcg_iterations'] / max(a['substeps'], 1), 2)} iterations per sub-step against "
                f"{g(b['pcg_iterations'] / max(b['substeps'], 1), 2)} at 1e-6 and "
                f"{g(c['pcg_iterations'] / max(c['substeps'], 1), 2)} at 1e-8, for the same volume error "
                f"({g(a.get('max_relative_volume_error'))}, {g(b.get('max_relative_volume_error'))} and "
                f"{g(c.get('max_relative_volume_error'))}); "
                "the centres of any two tolerances differ by what the cluster's discrete events (contacts and "
                "walls switching on) make of a small difference, not by the tolerance.")
    return table, line


def keep_table(data):
    """The geometry benchmark's update after steps of J radii (data/keep/jitter-J.json)."""
    d = os.path.join(data, "keep")
    rows, metas = [], {}
    if os.path.isdir(d):
        for f in sorted(os.listdir(d)):
            if f.startswith("jitter-") and f.endswith(".json") and not f.endswith(".meta.json"):
                r = read_jsonl(os.path.join(d, f))
                if r:
                    rows.append(r[-1])
                    metas["keep/" + f[:-5]] = read_meta(data, "keep/" + f[:-5])
    if not rows:
        return "*No data on keeping the triangulation.*", metas
    rows.sort(key=lambda r: r["jitter"])
    t = ["| step (radii) | bubbles | floor s | rebuild: triangulation s | update s | kept | vertices reinserted | "
         "contacts + volumes s | geometry / floor, rebuilt | geometry / floor, updated |", "|---" * 10 + "|"]
    for r in rows:
        rebuilt = (r["triangulation_s"] + r["contacts_volumes_s"]) / r["floor_s"]
        t.append(f"| {g(r['jitter'])} | {bubbles(r['bubbles'])} | {g(r['floor_s'])} | {g(r['triangulation_s'])} | "
                 f"{g(r['update_s'])} | {'yes' if r['update_kept'] >= 0.5 else 'no (rebuilt)'} | "
                 f"{r.get('update_repairs', 0)} | {g(r['contacts_volumes_s'])} | {g(rebuilt)} | {g(r['update_ratio'])} |")
    ms = [m for m in metas.values() if m]
    cap = ""
    if ms:
        m = ms[0]
        cap = (f"*`frothBench --phase geometry --jitter J`, medians of {rows[0]['repeat']} repetitions; "
               f"{m['date']}, commit {m['commit']}, load {m['load_start']} at the start.*")
    return "\n".join(t) + "\n\n" + cap, metas


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--images", required=True)
    ap.add_argument("--template", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.images, exist_ok=True)
    metas = {k: read_meta(a.data, k) for k in ("verify", "sweep", "stability", "tutorials", "fuzz", "soak", "soak100k")}
    sweep = read_jsonl(os.path.join(a.data, "sweep.jsonl"))
    sweep = [r for r in sweep if "sweep" in r]
    v = {}
    verify_rows = read_jsonl(os.path.join(a.data, "verify.jsonl"))
    v["verify_table"] = verify_table(verify_rows) + "\n\n" + caption(
        metas["verify"], "frothVerify, as ./Alltest runs it.")
    dl = drag_laws(verify_rows, read_rise_velocities(os.path.join(os.path.dirname(a.template), "rise-velocities.csv")),
                   metas["verify"], a.images)
    v["drag_fig"], v["drag_table"], v["drag_facts"] = dl["fig"], dl["table"], dl["facts"]
    tv = trajectory_case(sweep, "terminal_velocity", metas["sweep"], a.images,
                         "Terminal velocity (quadratic drag from rest)", "|v(2 tau) - v_exact| / v_exact")
    tb = trajectory_case(sweep, "two_bubble_plateau", metas["sweep"], a.images,
                         "Two bubbles, spring and damping", "separation error at 2 ms / l12")
    se = trajectory_case(sweep, "surface_equilibrium", metas["sweep"], a.images,
                         "Bubble rising to its float position", "phi error at 20 ms / r")
    for k, d in (("terminal", tv), ("two_bubble", tb), ("surface", se)):
        v[k + "_fig"] = d["fig"]
        v[k + "_facts"] = d["facts"]
    vol = volume_case(sweep, metas["sweep"], a.images)
    v["volume_fig"], v["volume_facts"], v["volume_table"], v["volume_short"] = vol["fig"], vol["facts"], vol["table"], vol["short"]
    v["tolerance_table"], tolerance_line = tolerance_case(sweep, metas["sweep"])
    bu = burst_case(sweep, metas["sweep"], a.images)
    v["burst_fig"], v["burst_facts"] = bu["fig"], bu["facts"]
    b, bmetas = bench(a.data, a.images)
    v.update(b)
    v["keep_table"], kmetas = keep_table(a.data)
    v["run_info"] = run_info({**metas, **kmetas, **{"bench/" + "-".join(map(str, key)): m for key, m in bmetas.items()}})
    v["stability_table"] = stability(a.data, metas["stability"])
    v["tutorials_table"] = tutorials(a.data, metas["tutorials"])
    v["scenes_table"] = scenes(a.data)
    v.update(scene_facts(a.data))
    v["scene_changes_table"] = scene_changes(a.data)
    v["coke_changes_table"] = scene_changes(a.data, "coke4k_changes.jsonl")
    v["fuzz_table"] = fuzz(a.data)
    v["soak_table"] = soak(a.data)
    v["targets_table"] = targets_table(b.pop("_targets", []) + TUTORIAL_TARGETS)
    v["summary"] = summary(sweep, b) + ("\n" + tolerance_line if tolerance_line else "")
    text = string.Template(open(a.template).read()).substitute(v)
    open(a.out, "w").write(text)


if __name__ == "__main__":
    sys.exit(main())
