#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
"""Check froth's foam surfaces and the pictures made of them (stdlib only).

usage: surfaces.py ply FILE.ply     faces, films and outer faces of a PLY
                                    written by froth (surfaces { format (ply); }):
                                    "N faces: N films, N outer, N bubbles";
                                    fails without films or outer faces
       surfaces.py image FILE.png   a picture that is not blank: the share of
                                    pixels away from the background (the
                                    corner pixel) and the grey-level spread;
                                    fails below 1 % or a spread under 2
"""
import struct
import sys
import zlib
from pathlib import Path


def read_ply(path):
    """(faces, films, outer, bubbles) of a binary little-endian froth PLY."""
    data = Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    if header[1] != "format binary_little_endian 1.0":
        raise SystemExit(f"{path}: not a binary little-endian PLY")
    counts = {l.split()[1]: int(l.split()[2]) for l in header if l.startswith("element ")}
    face_props = header[header.index(f"element face {counts['face']}") + 1:]
    if face_props[:4] != ["property list uchar int vertex_indices", "property int bubble",
                          "property int other", "property uchar film"]:
        raise SystemExit(f"{path}: face properties {face_props[:4]} are not froth's")
    pos = end + 12 * counts["vertex"]
    films = outer = 0
    bubbles = set()
    for _ in range(counts["face"]):
        m = data[pos]
        pos += 1 + 4 * m
        bubble, other, film = struct.unpack_from("<iiB", data, pos)
        pos += 9
        bubbles.add(bubble)
        if film:
            films += 1
            bubbles.add(other)
        else:
            outer += 1
    if pos != len(data):
        raise SystemExit(f"{path}: {len(data) - pos} bytes after the faces")
    return counts["face"], films, outer, len(bubbles)


def read_png(path):
    """(width, height, rows of grey levels) of an 8-bit RGB(A), grey or palette PNG."""
    data = Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, palette = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"PLTE":
            palette = [sum(chunk[3 * k:3 * k + 3]) // 3 for k in range(n // 3)]
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + n
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(colour)
    if colour == 3 and palette is None:
        raise SystemExit(f"{path}: a palette PNG without its palette")
    if depth != 8 or channels is None or interlace:
        raise SystemExit(f"{path}: unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    raw = zlib.decompress(idat)
    stride = w * channels
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        if colour == 3:
            rows.append([palette[line[x]] for x in range(w)])
        else:
            rows.append([sum(line[x * channels:x * channels + min(3, channels)]) // min(3, channels) for x in range(w)])
        prev = line
    return w, h, rows


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("ply", "image"):
        raise SystemExit(__doc__)
    if sys.argv[1] == "ply":
        faces, films, outer, bubbles = read_ply(sys.argv[2])
        print(f"{faces} faces: {films} films, {outer} outer, {bubbles} bubbles")
        return 0 if films > 0 and outer > 0 else 1
    w, h, rows = read_png(sys.argv[2])
    background = rows[0][0]
    values = [v for row in rows for v in row]
    away = sum(abs(v - background) > 8 for v in values) / len(values)
    mean = sum(values) / len(values)
    spread = (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5
    print(f"{w} x {h}: {100 * away:.1f} % of the pixels away from the background, grey-level spread {spread:.1f}")
    return 0 if away > 0.01 and spread > 2 else 1


if __name__ == "__main__":
    sys.exit(main())
