#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Every documented keyword is read by the code, every read keyword is
documented: the Usage tables in the function object's headers against the
keywords its sources read.

usage: keywords.py SRC_DIR    (src/functionObjects/froth)
"""
import re
import sys
from pathlib import Path

# Read by OpenFOAM itself (function object selection and time controls): the
# keywords frothIO.C's checkKeywords lists under its "inherited" comment.
INHERITED_BLOCK = re.compile(r'//\s*inherited from[^\n]*\n(.*?)//', re.S)


def inherited(src):
    m = INHERITED_BLOCK.search((src / "frothIO.C").read_text())
    if not m:
        sys.exit("keywords.py: no 'inherited from' keyword list in frothIO.C")
    return set(re.findall(r'"(\w+)"', m.group(1)))

READ = re.compile(r'(\w+)(?:\(\))?(?:->|\.)(?:get|getOrDefault|readEntry|readIfPresent|found|isDict|subDict|findDict)'
                  r'(?:<[^()]*>)?\s*\(\s*"(\w+)"|(readRange)\(\s*"(\w+)"')
# Not user dictionaries: restart state, interFoam's transportProperties.
NOT_USER = {"props", "state", "tp", "liquid", "gas"}
ENUM = re.compile(r'\.getOrDefault\(\s*"(\w+)"')
LISTS = re.compile(r'checkKeywords\s*\(\s*(?:\w+\s*,\s*)?(?:wordList\s*)?\(?\{([^}]*)\}')


def documented(header):
    """First-column keywords of the \\table blocks (Property | ...)."""
    text = header.read_text()
    words = set()
    for block in re.findall(r"\\table(.*?)\\endtable", text, re.S):
        rows = [r for r in block.splitlines() if "|" in r]
        if not rows or not rows[0].split("|")[0].strip() in ("Property", "Model"):
            continue
        for row in rows[1:]:
            cells = [c.strip() for c in row.split("|")]
            first = cells[0]
            if rows[0].split("|")[0].strip() == "Model":
                words.add(cells[1])     # frothForce: Model | Keyword | ...
                continue
            for w in re.split(r"[,\s]+", first):
                if w:
                    words.add(w)
    return words


def read(sources):
    words = set()
    for src in sources:
        text = src.read_text()
        for recv, key, rr, rkey in READ.findall(text):
            if rr:
                words.add(rkey)
            elif recv not in NOT_USER:
                words.add(key)
        words |= set(ENUM.findall(text))
        for lst in LISTS.findall(text):
            words |= set(re.findall(r'"(\w+)"', lst))
        # The core's force table: strength("kw", ...), number("kw", ...), choice("kw", ...)
        words |= set(re.findall(r'\b(?:strength|number|choice)\(\s*"(\w+)"', text))
    return words


def main():
    src = Path(sys.argv[1])
    INHERITED = inherited(src)
    groups = {
        "froth": (src / "froth.H", sorted(src.glob("froth*.C"))),
        # The force models' keywords live in the core's table (froth/ForceTable.h).
        "forces": (src / "forces/frothForce.H", [src.parent.parent / "dynamics/src/forces/ForceTable.cpp"]),
    }
    for h in sorted((src / "injectors").glob("*.H")):
        if h.stem == "bubbleInjector":
            continue
        groups["injector " + h.stem] = (h, [h.with_suffix(".C"), src / "injectors/bubbleInjector.C"])
    failed = 0
    for name, (header, sources) in groups.items():
        doc = documented(header)
        # Sub-dictionary rows are written "sub.keyword": both parts count.
        flat = set()
        for d in doc:
            flat |= {p for p in d.split(".") if "<" not in p}
        code = read(sources)
        if name == "froth":
            code -= INHERITED
            flat -= INHERITED
        elif name.startswith("injector"):
            flat.discard("type")
            code.discard("type")
            flat.discard("start"); flat.discard("end")
            code.discard("start"); code.discard("end")
            if "fromFile" not in name:
                flat.discard("sizeDistribution")
            code.discard("sizeDistribution")
            flat.discard("sizeDistribution")
        undocumented = sorted(code - flat)
        unread = sorted(flat - code)
        ok = not undocumented and not unread
        failed += not ok
        print(("PASS" if ok else "FAIL") + f" keywords {name}: {len(code)} read"
              + (f"; read but not documented: {undocumented}" if undocumented else "")
              + (f"; documented but not read: {unread}" if unread else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
