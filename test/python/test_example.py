# Copyright (c) 2026 The Developable_approximation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The example of the manual, examples/python/developable_chain.py, run as a user runs it: on a
# small mesh given by name, and on its default mesh (CGAL's elephant.off); it exits 0 and writes a
# valid SVG cut pattern with as many pieces as it says.

import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import EXAMPLE, icosphere, write_off

SVG = "{http://www.w3.org/2000/svg}"


def run_example(tmp_path, arguments, environment=None):
    env = dict(os.environ)
    env.update(environment or {})
    done = subprocess.run([sys.executable, str(EXAMPLE)] + arguments, cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, "the example failed:\n%s\n%s" % (done.stdout, done.stderr)
    return done.stdout


def check_pattern(path, stdout):
    assert path.is_file()
    root = ET.parse(path).getroot()
    assert root.tag == SVG + "svg"
    cut = [g for g in root.iter(SVG + "g") if g.get("id") == "CUT"]
    assert len(cut) == 1
    outlines = [e for e in cut[0].iter() if e.tag in (SVG + "path", SVG + "polyline", SVG + "polygon")]
    said = re.search(r"cut pattern: (\d+) pieces", stdout)
    assert said, stdout
    assert len(outlines) == int(said.group(1)) > 0
    merged = re.search(r"(\d+) pieces merged into (\d+)", stdout)
    assert merged and int(merged.group(2)) == int(said.group(1)) <= int(merged.group(1))
    return int(said.group(1))


def test_example_on_a_small_mesh(tmp_path):
    V, F = icosphere(3, bumps=0.2)
    write_off(tmp_path / "bumpy.off", V, F)
    stdout = run_example(tmp_path, ["bumpy.off", "bumpy.svg"])
    assert "1280 triangles" in stdout
    assert re.search(r"input : developable fraction .*\nresult: developable fraction", stdout)
    assert "Hausdorff distance" in stdout
    check_pattern(tmp_path / "bumpy.svg", stdout)


def test_example_on_its_default_mesh(cgal_meshes, tmp_path):
    stdout = run_example(tmp_path, [], {"CGAL_DATA_DIR": str(cgal_meshes.parent)})
    assert "elephant.off: 2775 vertices, 5558 triangles" in stdout
    pieces = check_pattern(tmp_path / "elephant_pattern.svg", stdout)
    assert 5 <= pieces <= 60


def test_example_without_a_mesh_says_how_to_use_it(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CGAL_DATA_DIR"}
    done = subprocess.run([sys.executable, str(EXAMPLE)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=60)
    assert done.returncode != 0 and "Usage" in done.stderr
    assert not any(tmp_path.iterdir())


def test_example_reads_off_without_meshio(tmp_path):
    V, F = icosphere(2, bumps=0.2)
    write_off(tmp_path / "small.off", V, F)
    with_meshio = run_example(tmp_path, ["small.off", "a.svg"])
    hidden = tmp_path / "hidden"
    hidden.mkdir()
    (hidden / "meshio.py").write_text("raise ImportError('meshio hidden by the test')\n")
    path = os.pathsep.join([str(hidden)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    without = run_example(tmp_path, ["small.off", "b.svg"], {"PYTHONPATH": path})
    # The same mesh read both ways: the same run, the same figures (but the file name).
    assert without.replace("b.svg", "a.svg") == with_meshio
    assert (tmp_path / "a.svg").read_bytes() == (tmp_path / "b.svg").read_bytes()
