#!/usr/bin/env python3
"""Read OpenFOAM ASCII lagrangian fields of a cloud and compare two clouds.

usage: cloud.py count DIR                      number of bubbles
       cloud.py compare DIR_A DIR_B TOL        same bubbles (by origId), fields within TOL
       cloud.py inside DIR XMIN YMIN ZMIN XMAX YMAX ZMAX [--not-in XMIN .. ZMAX]...
                                                 every bubble in the box, none
                                                 in a --not-in box (an obstacle)
"""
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
    out = {}
    for k, i in enumerate(ids):
        out[i] = {name: vals[k] for name, vals in fields.items()}
    return out


def as_tuple(v):
    return v if isinstance(v, tuple) else (v,)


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
