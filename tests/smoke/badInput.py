#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Bad input to the froth function object: each dictionary below must stop
interFoam with a FOAM FATAL (IO) ERROR that names the offending keyword,
value, patch or field -- never a crash, a hang, a NaN or a silent run.

A case may also change the case's own files (transportProperties, constant/g,
the mesh, the fields) and run another command (interFoam -postProcess: froth
is constructed before the solver reads its fields). Its error must contain
each of the given texts. Odd but valid cases (RUNS) must run to the end with
every froth.dat row finite and balanced, and print the given texts.

usage: badInput.py CASE_DIR     (a meshed damBreak without a functions entry)
Prints one line per case and "N passed, M failed"; exit status 1 on failure.
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

SIZES = "sizeDistribution { type uniform; uniformDistribution { minValue 1e-3; maxValue 2e-3; } }"
# 100 bubbles against the left wall and the floor of the damBreak slab.
BOX = "(0.0005 0.0005 0.0005) (0.01 0.04 0.0141)"
WALL_FILL = f"fill {{ type boxFill; box {BOX}; number 100; {SIZES} }}"
POINT = f"nozzle {{ type pointSource; position (0.07 0.02 0.0073); rate 100; {SIZES} }}"


def entry(body, injectors=POINT):
    return ("functions { froth { type froth; libs (\"libfroth.so\"); "
            + body + (f" injectors {{ {injectors} }}" if injectors else "") + " } }\n")


def transport(pattern, replacement):
    """Edit constant/transportProperties of the case (a regular expression)."""
    def edit(case):
        tp = case / "constant" / "transportProperties"
        text, n = re.subn(pattern, replacement, tp.read_text(), count=1, flags=re.M | re.S)
        assert n == 1, f"transportProperties: no match for {pattern!r}"
        tp.write_text(text)
    return edit


def remove(relative):
    """Delete a file of the case."""
    def edit(case):
        (case / relative).unlink()
    return edit


class RUNS:
    """The case must run: exit 0, froth.dat finite and balanced every row,
    no bubble left the domain unless allowed, and the log shows texts."""
    def __init__(self, *texts, left=True):
        self.texts = texts
        self.left = left


def foam(*args):
    """Run an OpenFOAM utility in the case (mesh and field edits)."""
    def edit(case):
        subprocess.run(list(args), cwd=case, check=True, capture_output=True)
    return edit


def edits(*fs):
    def edit(case):
        for f in fs:
            f(case)
    return edit


def setTo(relative, key, value):
    return foam("foamDictionary", "-entry", key, "-set", value, relative)


# 0.02 s instead of the table's 0.002 s
END = setTo("system/controlDict", "endTime", "0.02")


def wallsArePatches(case):
    """The mesh's wall patches become plain patches (no wall group)."""
    b = case / "constant" / "polyMesh" / "boundary"
    text = re.sub(r"type\s+wall;", "type patch;", b.read_text())
    b.write_text(re.sub(r"\s*inGroups\s+[^;]*wall[^;]*;", "", text))


def openWalls(case):
    """The former walls open: velocity and pressure of an outlet."""
    for field, bc in (("U", "{ type zeroGradient; }"), ("p_rgh", "{ type fixedValue; value uniform 0; }")):
        for patch in ("leftWall", "rightWall", "lowerWall"):
            subprocess.run(["foamDictionary", "-entry", f"boundaryField.{patch}", "-set", bc, f"0/{field}"],
                           cwd=case, check=True, capture_output=True)


def alphaOnlyAtStart(case):
    """Saved times 0.001 (no alpha.water) and 0.002 (all fields)."""
    for t, keep in (("0.001", lambda n: n.name != "alpha.water"), ("0.002", lambda n: True)):
        d = case / t
        d.mkdir()
        for f in (case / "0").iterdir():
            if f.is_file() and keep(f) and not f.name.endswith(".orig"):
                shutil.copy(f, d / f.name)


WATER = "alpha alpha.water;"
TP = "constant/transportProperties"
# interFoam itself stops without constant/g and divides by a zero density
# before froth is built; with -postProcess froth is built first.
POST = ["interFoam", "-postProcess"]

# (name, froth entry, text or texts the error must contain[, edit of the case[, command]])
CASES = [
    ("missing alpha", entry("U U;"), "alpha"),
    ("alpha names no field", entry("alpha alpha.oil;"), "alpha.oil"),
    ("U names no field", entry("alpha alpha.water; U Uwater;"), "Uwater"),
    ("unknown keyword", entry("alpha alpha.water; stiffnes 3;"), "stiffnes"),
    ("unknown preset", entry("alpha alpha.water; preset lager;"), "lager"),
    ("unknown force model", entry("alpha alpha.water; forces { dragg {} }"), "dragg"),
    ("wetness above 1", entry("alpha alpha.water; forces { strongInteraction { wetness 1.5; } }"), "wetness"),
    ("unknown force keyword", entry("alpha alpha.water; forces { strongInteraction { stifness 2; } }"), "stifness"),
    ("negative drag coefficient", entry("alpha alpha.water; forces { drag { Cd -1; } }"), "Cd"),
    ("unknown drag law", entry("alpha alpha.water; forces { drag { law stokes; } }"), ("law", "stokes", "tomiyamaPure")),
    ("pinning hysteresis above 2", entry("alpha alpha.water; forces { pinning { hysteresis 2.5; } }"), "hysteresis"),
    ("negative pinning factor", entry("alpha alpha.water; forces { pinning { hysteresis 0.1; factor -1; } }"), "factor"),
    ("zero creep speed", entry("alpha alpha.water; forces { pinning { hysteresis 0.1; creep 0; } }"), "creep"),
    ("unknown pinning keyword", entry("alpha alpha.water; forces { pinning { hysteresis 0.1; angle 30; } }"), "angle"),
    ("negative hanging time", entry("alpha alpha.water; bursting { hangingTime -1; }"), "bursting.hangingTime"),
    ("zero liquid viscosity with a drag law", entry("alpha alpha.water; physicalProperties { muLiquid 0; } forces { drag { law schillerNaumann; } }"), "physicalProperties.muLiquid"),
    ("unknown preconditioner", entry("alpha alpha.water; solver { preconditioner amg; }"), "amg"),
    ("unknown solver keyword", entry("alpha alpha.water; solver { tol 1e-6; }"), "tol"),
    ("unknown bursting law", entry("alpha alpha.water; bursting { law sometimes; }"), "sometimes"),
    ("unknown sphere sampling", entry("alpha alpha.water; classification { sphereSampling plane; }"), "plane"),
    ("dry wetness above 1", entry("alpha alpha.water; forces { strongInteraction { dryWetness 2; drainageHeight 0.01; } }"), "dryWetness"),
    ("negative drainage height", entry("alpha alpha.water; forces { strongInteraction { drainageHeight -0.01; } }"), "drainageHeight"),
    ("negative wall burst factor", entry("alpha alpha.water; bursting { wallFactor -1; }"), "bursting.wallFactor"),
    ("negative wall burst distance", entry("alpha alpha.water; bursting { wallDistance -1; }"), "bursting.wallDistance"),
    ("negative step", entry("alpha alpha.water; maxDeltaT -0.01;"), "maxDeltaT"),
    ("volume passes out of range", entry("alpha alpha.water; volumeCorrection { passes 1000; }"), "volumeCorrection.passes"),
    ("unknown volume correction method", entry("alpha alpha.water; volumeCorrection { method secant; }"), "secant"),
    ("negative film friction", entry("alpha alpha.water; forces { damping { film -1; } }"), "film"),
    ("negative film thickness", entry("alpha alpha.water; physicalProperties { filmThickness -1e-6; }"), "filmThickness"),
    ("negative maxBubbles", entry("alpha alpha.water; maxBubbles -5;"), "maxBubbles"),
    ("unknown injector type", entry("alpha alpha.water;", f"nozzle {{ type pointSauce; {SIZES} }}"), "pointSauce"),
    ("point source without rate", entry("alpha alpha.water;", f"nozzle {{ type pointSource; position (0.07 0.02 0.0073); {SIZES} }}"), "rate"),
    ("negative rate", entry("alpha alpha.water;", f"nozzle {{ type pointSource; position (0.07 0.02 0.0073); rate -3; {SIZES} }}"), "rate"),
    ("source outside the mesh", entry("alpha alpha.water;", f"nozzle {{ type pointSource; position (5 5 5); rate 3; {SIZES} }}"), "position"),
    ("no size distribution", entry("alpha alpha.water;", "nozzle { type pointSource; position (0.07 0.02 0.0073); rate 3; }"), "sizeDistribution"),
    ("unknown distribution", entry("alpha alpha.water;", "nozzle { type pointSource; position (0.07 0.02 0.0073); rate 3; sizeDistribution { type gaussian; } }"), "gaussian"),
    ("non-positive diameters", entry("alpha alpha.water;", "nozzle { type pointSource; position (0.07 0.02 0.0073); rate 3; sizeDistribution { type uniform; uniformDistribution { minValue -1e-3; maxValue 2e-3; } } }"), "sizeDistribution"),
    ("box fill with number and fraction", entry("alpha alpha.water;", f"fill {{ type boxFill; box (0 0 0) (0.1 0.1 0.01); number 10; volumeFraction 0.1; {SIZES} }}"), "number"),
    ("inverted box", entry("alpha alpha.water;", f"fill {{ type boxFill; box (0.1 0.1 0.01) (0 0 0); number 10; {SIZES} }}"), "box"),
    ("no such cellZone", entry("alpha alpha.water;", f"fill {{ type boxFill; cellZone tank; number 10; {SIZES} }}"), "tank"),
    ("no such patch", entry("alpha alpha.water;", f"glass {{ type patchNucleation; patches (glass); siteDensity 1e4; ratePerSite 1; {SIZES} }}"), "patches"),
    ("missing bubble file", entry("alpha alpha.water;", "list { type fromFile; file \"constant/noSuchFile\"; }"), "noSuchFile"),
    ("entrainment range min > max", entry("alpha alpha.water;", f"wave {{ type entrainment; trappedAir (5 1); waveCrest (0.1 1); kineticEnergy (0.1 1); trappedAirRate 1e6; waveCrestRate 1e6; {SIZES} }}"), "trappedAir"),
    ("inverted kill zone", entry("alpha alpha.water; killZones { top { box (1 1 1) (0 0 0); } }"), "box"),
    ("no such solid patch", entry("alpha alpha.water; solidPatches (glass);"), "solidPatches"),
    # Values froth takes from the case's files: the error names the file, the
    # keyword there and the froth keyword that overrides it.
    ("sigma 0 in transportProperties", entry(WATER),
     (TP, "keyword 'sigma'", "physicalProperties { sigma"), transport(r"^sigma\s+[^;]*;", "sigma 0;")),
    ("liquid density 0 in transportProperties", entry(WATER),
     (TP, "keyword 'water.rho'", "physicalProperties { rhoLiquid"),
     transport(r"(^water\s*\{[^}]*?)\brho\s+[^;]*;", r"\1rho 0;"), POST),
    ("liquid density 0 in transportProperties, preset", entry(WATER + " preset soap;"),
     (TP, "keyword 'water.rho'", "physicalProperties { rhoLiquid"),
     transport(r"(^water\s*\{[^}]*?)\brho\s+[^;]*;", r"\1rho 0;"), POST),
    ("negative gas density in transportProperties", entry(WATER),
     (TP, "keyword 'air.rho'", "physicalProperties { rhoGas"),
     transport(r"(^air\s*\{[^}]*?)\brho\s+[^;]*;", r"\1rho -1;")),
    ("negative liquid viscosity in transportProperties", entry(WATER),
     (TP, "keyword 'water.nu'", "physicalProperties { muLiquid"),
     transport(r"(^water\s*\{[^}]*?)\bnu\s+[^;]*;", r"\1nu -1e-06;")),
    ("sigma 0 overridden by a negative physicalProperties.sigma", entry(WATER + " physicalProperties { sigma -1; }"),
     "keyword 'physicalProperties.sigma'", transport(r"^sigma\s+[^;]*;", "sigma 0;")),
    ("no constant/g", entry(WATER), ("constant/g", "physicalProperties { g"), remove("constant/g"), POST),
    ("unknown surfaces format", entry(WATER + " surfaces { write yes; format (obj); }"), ("format", "obj")),
    ("surfaces resolution out of range", entry(WATER + " surfaces { write yes; resolution 9; }"), "resolution"),
    ("unknown surfaces keyword", entry(WATER + " surfaces { writ yes; }"), "writ"),
    # A post-pass over saved times, one of which lacks the alpha field:
    # OpenFOAM stops reading the fields, naming the file.
    ("alpha at the start only (post-pass over a time without it)", entry(WATER),
     ("cannot find file", "0.001/alpha.water"), alphaOnlyAtStart, POST),
    # Odd cases that must run correctly.
    ("no wall patches, closed by the velocity conditions", entry(WATER, WALL_FILL),
     RUNS("treated as walls", left=False), edits(wallsArePatches, END)),
    ("no wall patches and none closed", entry(WATER, WALL_FILL),
     RUNS("nothing holds the bubbles in"), edits(wallsArePatches, openWalls, END)),
    ("all-liquid domain", entry(WATER, WALL_FILL),
     RUNS(left=False), edits(setTo("0/alpha.water", "internalField", "uniform 1"), END)),
    ("all-gas domain", entry(WATER, WALL_FILL),
     RUNS(left=False), edits(setTo("0/alpha.water", "internalField", "uniform 0"), END)),
    # damBreak turned so that its empty direction is x, then y (gravity
    # turned with it, along +z): the bubbles against the walls stay in.
    ("2D, empty in x", entry(WATER, WALL_FILL.replace(BOX, "(0.0005 0.0005 -0.01) (0.0141 0.04 -0.0005)")),
     RUNS(left=False), edits(foam("transformPoints", "-rotate", "((0 0 1) (1 0 0))"), END)),
    ("2D, empty in y, gravity along z", entry(WATER, WALL_FILL.replace(BOX, "(0.0005 0.0005 -0.04) (0.01 0.0141 -0.0005)")),
     RUNS(left=False), edits(foam("transformPoints", "-rotate", "((0 0 1) (0 1 0))"),
                             setTo("constant/g", "value", "(0 0 9.81)"), END)),
]


def run(case_dir, name, text, expect, edit=None, command=("interFoam",)):
    work = case_dir.parent / ("bad-" + re.sub(r"[^\w.-]+", "_", name))
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(case_dir, work)
    cd = work / "system" / "controlDict"
    cd.write_text(cd.read_text() + "\n" + text)
    if edit:
        edit(work)
    try:
        p = subprocess.run(list(command), cwd=work, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return False, "hung (no exit within 120 s)"
    out = p.stdout + p.stderr
    if isinstance(expect, RUNS):
        return runs(work, p, out, expect)
    if p.returncode == 0:
        return False, "interFoam ran to the end: the bad input was not caught"
    if p.returncode < 0 or p.returncode > 128:
        return False, f"crashed (exit status {p.returncode})"
    if "FOAM FATAL" not in out:
        return False, "no FOAM FATAL error in the output"
    error = out[out.index("FOAM FATAL"):]
    texts = (expect,) if isinstance(expect, str) else expect
    missing = [t for t in texts if t not in error]
    if missing:
        return False, "the error does not name " + ", ".join(f"'{t}'" for t in missing)
    first = next((l for l in error.splitlines() if texts[0] in l), "").strip()
    return True, first[:110]


def runs(work, p, out, expect):
    if p.returncode != 0:
        fatal = out[out.index("FOAM FATAL"):] if "FOAM FATAL" in out else out[-400:]
        return False, f"exit status {p.returncode}: " + " ".join(fatal.split())[:200]
    missing = [t for t in expect.texts if t not in out]
    if missing:
        return False, "the log does not show " + ", ".join(f"'{t}'" for t in missing)
    dat = sorted(work.glob("postProcessing/froth/*/froth.dat"))
    if not dat:
        return False, "no froth.dat"
    check = [sys.executable, str(Path(__file__).with_name("frothdat.py")), str(dat[-1])]
    if not expect.left:
        check.append("--no-left")
    c = subprocess.run(check, capture_output=True, text=True)
    if c.returncode != 0:
        return False, "froth.dat: " + c.stdout.strip()
    return True, "ran: " + c.stdout.strip()[:110]


def main():
    case_dir = Path(sys.argv[1]).resolve()
    passed = failed = 0
    for name, text, expect, *how in CASES:
        ok, why = run(case_dir, name, text, expect, *how)
        print(("PASS" if ok else "FAIL") + f" bad input: {name}: {why}")
        passed += ok
        failed += not ok
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
