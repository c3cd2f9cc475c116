#!/usr/bin/env python3
"""Reads a cut pattern written as SVG, the way a user's tools would, and prints what it holds as
JSON: the document unit, the closed outlines of the CUT layer with their areas (in the document's
view-box unit, which is the pattern's unit), the open polylines of the MOUNTAIN and VALLEY layers
(how many, their segments, their total length), the texts of LABEL, and whether rsvg-convert (librsvg, the renderer of
GNOME and of many converters) renders it to a PNG that is not blank.

Usage: read_svg_pattern.py FILE.svg [RENDERED.png]
Exit status: non-zero if the file cannot be parsed or rendered."""
import json
import re
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zlib

SVG = "{http://www.w3.org/2000/svg}"


def shoelace(points):
    return 0.5 * sum(points[i][0] * points[(i + 1) % len(points)][1] -
                     points[(i + 1) % len(points)][0] * points[i][1] for i in range(len(points)))


def path_points(d):
    # The writer's paths are "M x,y L x,y ... Z": absolute moves and lines only.
    tokens = re.findall(r"[MLZ]|-?[0-9.]+(?:e[-+]?[0-9]+)?,-?[0-9.]+(?:e[-+]?[0-9]+)?", d)
    if not tokens or tokens[0] != "M" or tokens[-1] != "Z":
        raise ValueError("not a closed path: " + d[:60])
    return [tuple(map(float, t.split(","))) for t in tokens if t not in ("M", "L", "Z")]


def png_is_blank(png):
    """Decodes the PNG's RGBA pixels (no imaging library needed): blank means one colour only."""
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("rsvg-convert did not write a PNG")
    pos, data, width, channels = 8, b"", 0, 4
    while pos < len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        chunk = png[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width = struct.unpack(">I", chunk[:4])[0]
            channels = {6: 4, 2: 3, 4: 2, 0: 1}[chunk[9]]
        elif kind == b"IDAT":
            data += chunk
        pos += 12 + length
    raw, bpp = zlib.decompress(data), channels
    stride = channels * width
    previous, colours = bytearray(stride), set()
    for row in range(len(raw) // (stride + 1)):
        kind, line = raw[row * (stride + 1)], bytearray(raw[row * (stride + 1) + 1:(row + 1) * (stride + 1)])
        for i in range(stride):  # undo the row filter (PNG specification, section 9)
            left = line[i - bpp] if i >= bpp else 0
            up, corner = previous[i], previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        colours.update(bytes(line[i:i + channels]) for i in range(0, stride, channels))
        if len(colours) > 1:
            return False
        previous = line
    return True


def main():
    path = sys.argv[1]
    root = ET.parse(path).getroot()
    unit = re.sub(r"[-0-9.e]", "", root.get("width"))
    outlines, fold_lines, labels = [], 0, []
    folds = {kind: {"lines": 0, "segments": 0, "length": 0.0} for kind in ("MOUNTAIN", "VALLEY")}
    for group in root.iter(SVG + "g"):
        if group.get("id") == "CUT":
            for p in group.iter(SVG + "path"):
                points = path_points(p.get("d"))
                # The y axis points down in SVG: flip the sign back to counterclockwise = positive.
                outlines.append({"area": -shoelace(points), "vertices": len(points)})
        elif group.get("id") == "FOLD":
            fold_lines += len(list(group.iter(SVG + "polyline")))
        elif group.get("id") in folds:
            kind = folds[group.get("id")]
            for line in group.iter(SVG + "polyline"):
                points = [tuple(map(float, p.split(","))) for p in line.get("points").split()]
                kind["lines"] += 1
                kind["segments"] += len(points) - 1
                kind["length"] += sum(((points[i + 1][0] - points[i][0]) ** 2 +
                                       (points[i + 1][1] - points[i][1]) ** 2) ** 0.5
                                      for i in range(len(points) - 1))
        elif group.get("id") == "LABEL":
            labels += [t.text for t in group.iter(SVG + "text")]
    png_path = sys.argv[2] if len(sys.argv) > 2 else path + ".png"
    subprocess.run(["rsvg-convert", "--width", "800", "--keep-aspect-ratio", "--background-color", "white",
                    "-o", png_path, path], check=True)
    with open(png_path, "rb") as f:
        blank = png_is_blank(f.read())
    print(json.dumps({"unit": unit, "closed_cut_outlines": outlines, "fold_lines": fold_lines, "folds": folds,
                      "labels": labels, "rendered_blank": blank}))


if __name__ == "__main__":
    main()
