"""Reads a PNG with the standard library alone (zlib, struct; the PNG specification) and prints
JSON: {"width", "height", "plot": [x0, y0, x1, y1], "cells": [[ "#rrggbb", ...], ...]}, where
plot is the map's area found in the pixels (the longest run of non-white pixels through the
middle row, then through the middle column of that run) and cells[r][c] the colour at the centre
of cell (row r from the top, column c from the left) of an NX x NY grid over that area.

With a fourth argument R it also prints "white": white[r][c] is true when a white pixel (every
channel >= 245; viridis has none) lies within R pixels of that cell's centre.

Usage: png_cells.py FILE.png NX NY [R]
"""

import json
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("not a PNG signature")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            raise SystemExit("bad CRC in chunk %r" % kind)
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = ihdr
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        raise SystemExit("unsupported PNG: depth %d colour type %d interlace %d" % (depth, colour, interlace))
    bpp = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        ftype, line = raw[start], bytearray(raw[start + 1 : start + 1 + stride])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    pixel = lambda x, y: tuple(rows[y][x * bpp : x * bpp + 3])
    return width, height, pixel


def longest_run(points):
    """(first, last) index of the longest run of non-white pixels in the sequence."""
    best, start = (0, -1), None
    for k, p in enumerate(points + [(255, 255, 255)]):
        if min(p) < 245:
            start = k if start is None else start
        elif start is not None:
            if k - 1 - start > best[1] - best[0]:
                best = (start, k - 1)
            start = None
    return best


def main():
    path, nx, ny = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    width, height, pixel = read_png(path)
    x0, x1 = longest_run([pixel(x, height // 2) for x in range(width)])
    xm = (x0 + x1) // 2
    y0, y1 = longest_run([pixel(xm, y) for y in range(height)])
    radius = int(sys.argv[4]) if len(sys.argv) > 4 else None
    cells, white = [], []
    for r in range(ny):
        row, white_row = [], []
        for c in range(nx):
            x = int(x0 + (c + 0.5) * (x1 + 1 - x0) / nx)
            y = int(y0 + (r + 0.5) * (y1 + 1 - y0) / ny)
            row.append("#%02x%02x%02x" % pixel(x, y))
            if radius is not None:
                white_row.append(any(min(pixel(i, j)) >= 245
                                     for i in range(max(0, x - radius), min(width, x + radius + 1))
                                     for j in range(max(0, y - radius), min(height, y + radius + 1))))
        cells.append(row)
        white.append(white_row)
    out = {"width": width, "height": height, "plot": [x0, y0, x1, y1], "cells": cells}
    if radius is not None:
        out["white"] = white
    print(json.dumps(out))


main()
