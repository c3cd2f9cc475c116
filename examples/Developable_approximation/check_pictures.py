#!/usr/bin/env python3
"""Checks the pictures of --picture: each PNG is a whole image (its IDAT data decompresses to
height rows of 1 + 3 width bytes, as an 8-bit RGB PNG holds) of the size the --report gives, and
is not blank (its rows, unfiltered, hold more than 30 colours and a tenth of non-white pixels);
pictures of different meshes differ. Prints "pictures: N checked" on success; exits non-zero
otherwise.

Usage: check_pictures.py REPORT.json PICTURE.png OTHER_PICTURE"""
import json
import struct
import sys
import zlib


def pixels(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    at, idat, width, height = 8, b"", 0, 0
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 2, (depth, colour)  # 8-bit RGB
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    stride = 1 + 3 * width
    assert len(raw) == height * stride, (len(raw), height, stride)
    # Undo the filters (PNG specification, section 9), row by row.
    rows, previous = [], bytearray(3 * width)
    for y in range(height):
        kind, row = raw[y * stride], bytearray(raw[y * stride + 1:(y + 1) * stride])
        for i in range(len(row)):
            a = row[i - 3] if i >= 3 else 0
            b = previous[i]
            c = previous[i - 3] if i >= 3 else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(row)
        previous = row
    return width, height, rows


report = json.load(open(sys.argv[1]))["picture"]
width, height, rows = pixels(sys.argv[2])
assert (width, height) == (report["pixel_width"], report["pixel_height"]), (width, height, report)
colours, coloured = set(), 0
for row in rows[::4]:
    for x in range(0, width, 2):
        c = bytes(row[3 * x:3 * x + 3])
        colours.add(c)
        coloured += c != b"\xff\xff\xff"
assert len(colours) > 30 and coloured > len(rows[::4]) * (width // 2) / 10, (len(colours), coloured)
assert open(sys.argv[2], "rb").read() != open(sys.argv[3], "rb").read(), "the pictures of two meshes are equal"
print("pictures: 2 checked, %d x %d pixels, %d colours" % (width, height, len(colours)))
