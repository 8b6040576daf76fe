#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Check VTK XML PolyData files as froth writes them (inline base64 binary).

usage: vtp.py FILE...   every DataArray decodes to the size its header gives
                        and to the count the Piece implies; prints
                        "N points, M cells; arrays a b c" per file
"""
import base64
import struct
import sys
import xml.etree.ElementTree as ET

SIZE = {"Float32": 4, "Float64": 8, "Int32": 4, "Int64": 8, "UInt8": 1}


def check(path):
    root = ET.parse(path).getroot()
    header = {"UInt64": "<Q", "UInt32": "<I"}[root.get("header_type", "UInt32")]
    piece = root.find("PolyData/Piece")
    nPts = int(piece.get("NumberOfPoints"))
    nCells = int(piece.get("NumberOfVerts") or piece.get("NumberOfPolys") or 0)
    names = []
    for section, n in (("Points", nPts), ("PointData", nPts), ("Verts", nCells),
                       ("Polys", nCells), ("CellData", nCells)):
        for da in piece.findall(section + "/DataArray"):
            name = da.get("Name")
            if da.get("format") != "binary":
                raise ValueError(f"{path}: {name}: format {da.get('format')}, not binary")
            raw = base64.b64decode(da.text.strip())
            hsize = struct.calcsize(header)
            nbytes = struct.unpack(header, raw[:hsize])[0]
            if nbytes != len(raw) - hsize:
                raise ValueError(f"{path}: {name}: header says {nbytes} bytes, data has {len(raw) - hsize}")
            values = nbytes // SIZE[da.get("type")] // int(da.get("NumberOfComponents", 1))
            expect = None if name == "connectivity" else n
            if expect is not None and values != expect:
                raise ValueError(f"{path}: {name}: {values} values, not {expect}")
            names.append(name)
    return f"{nPts} points, {nCells} cells; arrays {' '.join(names)}"


def main():
    for path in sys.argv[1:]:
        try:
            print(f"{path}: {check(path)}")
        except (ValueError, KeyError, AttributeError, ET.ParseError) as e:
            print(f"{path}: {e}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
