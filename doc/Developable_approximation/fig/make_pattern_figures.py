#!/usr/bin/env python3
"""The pieces, a cut pattern and its assembly map, from one real run of the command-line program:
the mesh at 250 mm made developable, cut into pieces and merged into few (--merge), laid out on
600 x 400 mm sheets with a 3 mm seam allowance (--pattern, SVG), with its assembly map
(--assembly-map) and its picture (--picture: the input and the result shaded by angle defect, and
the pieces with their seams). The SVG files are rendered by rsvg-convert, as they were written.
Writes PREFIX_pieces.png, PREFIX_pattern.png and PREFIX_assembly_map.png, and prints the figures of
the report that the manual's captions quote.

Usage: make_pattern_figures.py PROGRAM INPUT.off PREFIX
Needs librsvg2-bin (rsvg-convert).
"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figure_meshes import run_program  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    program, input_mesh, prefix = sys.argv[1:]
    with tempfile.TemporaryDirectory() as work:
        report = run_program(program, ["--merge", "--size", "250", "--sheet", "600x400", "--allowance", "3",
                                       "--pattern", "pattern.svg", "--assembly-map", "map.svg",
                                       "--picture", "picture.png", "--report", "report.json",
                                       os.path.abspath(input_mesh), "result.off"], work)
        shutil.copyfile(os.path.join(work, "picture.png"), prefix + "_pieces.png")
        for svg, png, width in (("pattern.svg", "_pattern.png", 1800), ("map.svg", "_assembly_map.png", 1800)):
            subprocess.run(["rsvg-convert", "--background-color=white", "-w", str(width), "-o", prefix + png,
                            os.path.join(work, svg)], check=True)
    pattern = report["pattern"]
    print("%s: %d pieces, %d sheets of %.0f x %.0f %s (lower bound %d), material %.0f %%, folds %d mountain %d valley"
          % (os.path.basename(input_mesh), report["pieces"]["number"], pattern["sheets"], pattern["sheet_width"],
             pattern["sheet_height"], pattern["unit"], pattern["sheets_lower_bound"],
             100 * pattern["material_utilisation"], pattern["mountain_fold_lines"], pattern["valley_fold_lines"]))


if __name__ == "__main__":
    main()
