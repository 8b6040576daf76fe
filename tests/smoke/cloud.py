#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Read OpenFOAM ASCII lagrangian fields of a cloud and compare two clouds.

usage: cloud.py count DIR                      number of bubbles
       cloud.py compare DIR_A DIR_B TOL        same bubbles (by origId), fields within TOL
       cloud.py inside DIR XMIN YMIN ZMIN XMAX YMAX ZMAX [--not-in XMIN .. ZMAX]...
                                                 every bubble in the box, none
                                                 in a --not-in box (an obstacle)
       cloud.py stuck DIR XMIN YMIN ZMIN XMAX YMAX ZMAX
                 bubbles that touched a solid and still touch a face of the
                 box (all but its top): "N stuck (N on the floor, N on the sides)"
       cloud.py pinned DIR XMIN YMIN ZMIN XMAX YMAX ZMAX LEVEL SPEED
                 bubbles under the liquid surface at z = LEVEL that touched a
                 solid and still touch a side face of the box, slower than SPEED
                 (held on the glass; a bubble sliding up it moves at its rise
                 speed): "N pinned on the sides of M there"
       cloud.py clusters DIR                   surface bubbles in contact with another
       cloud.py layers DIR LEVEL               layers of foam on a liquid surface at z = LEVEL
       cloud.py dryness DIR LEVEL H            sphere inflation d / d(V0) low in the foam
                 (0 to H/3 above the surface at z = LEVEL) and high (2H/3 to H)
       cloud.py walls CASE XMIN YMIN XMAX YMAX DIST
                 removals (bursts and merges) per bubble and second of the
                 bubbles out of the liquid within DIST of touching a side wall
                 (x, y faces) and of the others, from consecutive write times
"""
import math
import re
import sys
from pathlib import Path


def read_field(path):
    """Values of an OpenFOAM ASCII list file: floats, or tuples of floats."""
    text = Path(path).read_text()
    body = text[text.index("FoamFile"):]
    body = body[body.index("}") + 1:]
    body = re.sub(r"//.*", "", body)
    u = re.match(r"\s*(\d+)\s*\{([^}]*)\}", body)   # uniform list n{value}
    if u:
        v = u.group(2).strip()
        val = tuple(float(x) for x in v.strip("()").split()) if v.startswith("(") else float(v)
        return [val] * int(u.group(1))
    m = re.search(r"(\d+)\s*\(", body)
    if not m:
        if body.strip().startswith("0"):
            return []
        raise ValueError(f"{path}: no list")
    n = int(m.group(1))
    inner = body[m.end():body.rindex(")")]
    if "(" in inner:
        items = re.findall(r"\(([^()]*)\)", inner)
        vals = [tuple(float(x) for x in it.split()) for it in items]
    else:
        vals = [float(x) for x in inner.split()]
    if len(vals) != n:
        raise ValueError(f"{path}: {len(vals)} values, header says {n}")
    return vals


def read_positions(path):
    """positions file: '(x y z) celli' per line."""
    text = Path(path).read_text()
    return [tuple(float(v) for v in m.group(1).split())
            for m in re.finditer(r"^\(([^()]*)\)\s+-?\d+", text, re.M)]


def cloud(d):
    d = Path(d)
    if not (d / "origId").exists():
        return {}
    ids = [int(v) for v in read_field(d / "origId")]
    fields = {"position": read_positions(d / "positions")}
    for name in ("d", "U", "age", "V0", "type"):
        fields[name] = read_field(d / name)
    for name in ("nContacts", "touchedSolid"):   # written since the contacts/solid flags
        if (d / name).exists():
            fields[name] = read_field(d / name)
    out = {}
    for k, i in enumerate(ids):
        out[i] = {name: vals[k] for name, vals in fields.items()}
    return out


def as_tuple(v):
    return v if isinstance(v, tuple) else (v,)


def layers(c, level):
    """Foam thickness over mean (volume-equivalent) diameter, of the bubbles at or above a
    liquid surface at z = level: from the bottom of the floating layer
    (level - mean radius) to the highest bubble top. Spheres stacked so
    that they just touch give the number of layers; a dry foam packs its
    layers closer, so this is a lower bound."""
    foam = [b for b in c.values() if b["position"][2] + b["d"] / 2 > level]
    if not foam:
        print("0 layers (no bubble above the surface)")
        return 0
    # The bubble's size is its gas volume's (d is the sphere of the
    # space-filling diagram, larger than that in a dry foam).
    dm = sum((6 * b["V0"] / math.pi) ** (1 / 3) for b in foam) / len(foam)
    top = max(b["position"][2] + b["d"] / 2 for b in foam)
    n = (top - (level - dm / 2)) / dm
    print(f"{n:.1f} layers: {len(foam)} bubbles at or above the surface, "
          f"mean diameter {dm * 1e3:.2f} mm (of V0), foam {1e3 * (top - level + dm / 2):.1f} mm thick")
    return 0


def dryness(c, level, h):
    """A drier contact has a shorter rest length: its bubbles are pulled
    closer and their spheres grow to keep their volume, so d / d(V0) rises
    where the foam is drier."""
    low, high = [], []
    for b in c.values():
        z = b["position"][2] - level
        ratio = b["d"] / (6 * b["V0"] / math.pi) ** (1 / 3)
        if 0 <= z < h / 3:
            low.append(ratio)
        elif 2 * h / 3 <= z < h:
            high.append(ratio)
    if not low or not high:
        print("no foam in one of the bands")
        return 1
    print(f"{sum(low) / len(low):.3f} {sum(high) / len(high):.3f}: d / d(V0) low in the foam "
          f"({len(low)} bubbles), high ({len(high)} bubbles)")
    return 0


def walls(case, box, dist):
    """Removal rates near the side walls and away from them."""
    times = []
    for t in case.iterdir():
        try:
            if (t / "lagrangian" / "froth" / "origId").exists():
                times.append((float(t.name), t))
        except ValueError:
            pass
    times.sort()
    exposure = {"wall": 0.0, "open": 0.0}
    removed = {"wall": 0, "open": 0}
    for (t0, d0), (t1, d1) in zip(times, times[1:]):
        a, b = cloud(d0 / "lagrangian" / "froth"), cloud(d1 / "lagrangian" / "froth")
        for i, bub in a.items():
            if int(bub["type"]) == 0:
                continue
            x, r = bub["position"], bub["d"] / 2
            gap = min(x[0] - box[0], box[2] - x[0], x[1] - box[1], box[3] - x[1]) - r
            k = "wall" if gap < dist else "open"
            exposure[k] += t1 - t0
            removed[k] += i not in b
    for k in ("wall", "open"):
        rate = removed[k] / exposure[k] if exposure[k] else 0
        print(f"{k}: {removed[k]} removed over {exposure[k]:.1f} bubble-seconds, {rate:.4f} per bubble-second")
    return 0


def main(argv):
    if argv[1] == "count":
        print(len(cloud(argv[2])))
        return 0
    if argv[1] == "inside":
        lo = [float(x) for x in argv[3:6]]
        hi = [float(x) for x in argv[6:9]]
        holes = []
        rest = argv[9:]
        while rest:
            if rest[0] != "--not-in" or len(rest) < 7:
                print(__doc__)
                return 2
            holes.append(([float(x) for x in rest[1:4]], [float(x) for x in rest[4:7]]))
            rest = rest[7:]

        def within(x, a, b):
            return all(a[k] <= x[k] <= b[k] for k in range(3))

        def strictly(x, a, b):
            return all(a[k] < x[k] < b[k] for k in range(3))

        bubbles = cloud(argv[2])
        bad = [i for i, b in bubbles.items()
               if not within(b["position"], lo, hi)
               or any(strictly(b["position"], a, c) for a, c in holes)]
        print(f"{len(bad)} of {len(bubbles)} bubbles outside")
        return 1 if bad else 0
    if argv[1] == "stuck":
        lo = [float(x) for x in argv[3:6]]
        hi = [float(x) for x in argv[6:9]]
        floor = sides = 0
        for b in cloud(argv[2]).values():
            if not b.get("touchedSolid"):
                continue
            x, r = b["position"], b["d"] / 2
            gap = 0.5 * r   # touching, with slack for the contact springs
            if x[2] - lo[2] < r + gap:
                floor += 1
            elif min(x[0] - lo[0], hi[0] - x[0], x[1] - lo[1], hi[1] - x[1]) < r + gap:
                sides += 1
        print(f"{floor + sides} stuck ({floor} on the floor, {sides} on the sides)")
        return 0
    if argv[1] == "pinned":
        lo = [float(x) for x in argv[3:6]]
        hi = [float(x) for x in argv[6:9]]
        level, speed = float(argv[9]), float(argv[10])
        there = pinned = 0
        for b in cloud(argv[2]).values():
            x, r = b["position"], b["d"] / 2
            if not b.get("touchedSolid") or x[2] - lo[2] < 1.5 * r or x[2] > level - r:
                continue
            if min(x[0] - lo[0], hi[0] - x[0], x[1] - lo[1], hi[1] - x[1]) < 1.5 * r:
                there += 1
                pinned += math.sqrt(sum(u * u for u in b["U"])) < speed
        print(f"{pinned} pinned on the sides of {there} there")
        return 0
    if argv[1] == "clusters":
        c = cloud(argv[2])
        n = sum(1 for b in c.values() if int(b["type"]) == 1 and b.get("nContacts", 0) > 0)
        print(f"{n} surface bubbles in contact")
        return 0
    if argv[1] == "layers":
        return layers(cloud(argv[2]), float(argv[3]))
    if argv[1] == "dryness":
        return dryness(cloud(argv[2]), float(argv[3]), float(argv[4]))
    if argv[1] == "walls":
        return walls(Path(argv[2]), [float(x) for x in argv[3:7]], float(argv[7]))
    if argv[1] == "compare":
        a, b, tol = cloud(argv[2]), cloud(argv[3]), float(argv[4])
        if set(a) != set(b):
            print(f"different bubbles: {len(a)} vs {len(b)}, "
                  f"{len(set(a) ^ set(b))} ids differ")
            return 1
        worst = 0.0
        for i in a:
            for name in a[i]:
                for x, y in zip(as_tuple(a[i][name]), as_tuple(b[i][name])):
                    scale = max(abs(x), abs(y), 1e-3 if name == "position" else 1e-6)
                    worst = max(worst, abs(x - y) / scale)
        print(f"{len(a)} bubbles, largest relative difference {worst:.3g} (tolerance {tol:g})")
        return 0 if worst <= tol else 1
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
