#!/usr/bin/env python3
"""What it costs a user to compile the package: seconds and the compiler's peak memory for
workshop_program.cpp (the whole chain in one translation unit: approximation, pieces, cut pattern
as DXF), header-only and, where the build has it, linked to the compiled library of the common
instantiations, beside smooth_shape_program.cpp (a program of the same kind around CGAL's own
smooth_shape(), the yardstick).

Usage: compile_cost.py BUILD_DIR [REPEATS]

BUILD_DIR is a build of the package (scripts/setup.sh BUILD_DIR), configured with
CMAKE_EXPORT_COMPILE_COMMANDS (the top-level CMakeLists.txt turns it on). The script compiles
each program's translation unit with the exact command CMake uses (from compile_commands.json),
the programs alternated REPEATS times (default 2) so that a machine's swings hit all of them
alike, and prints the median seconds (wall clock) and the median peak resident memory of the
compiler (GNU time's maximum RSS), and the ratios to the yardstick measured in the same run.
"""
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile

PROGRAMS = [
    ("smooth_shape_program.cpp", "CGAL's smooth_shape(), the yardstick"),
    ("workshop_program.cpp", "the whole chain, header-only"),
    ("workshop_program_with_library.cpp", "the whole chain, with the compiled library"),
]


def commands(build_dir):
    path = os.path.join(build_dir, "compile_commands.json")
    if not os.path.exists(path):
        sys.exit(f"compile_cost.py: {path} is missing: configure {build_dir} with "
                 "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON (the top-level CMakeLists.txt does)")
    with open(path) as f:
        entries = json.load(f)
    found = {}
    for entry in entries:
        name = os.path.basename(entry["file"])
        if name in dict(PROGRAMS):
            found[name] = entry
    return found


def compile_once(entry, output):
    arguments = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    # The object goes to a temporary file: the build tree's own stays as it is.
    if "-o" in arguments:
        arguments[arguments.index("-o") + 1] = output
    with tempfile.NamedTemporaryFile(mode="r", suffix=".time") as timing:
        completed = subprocess.run(["/usr/bin/time", "-o", timing.name, "-f", "%e %M"] + arguments,
                                   cwd=entry["directory"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                   text=True)
        if completed.returncode != 0:
            sys.exit(f"compile_cost.py: compiling {entry['file']} failed:\n{completed.stderr[-2000:]}")
        seconds, kilobytes = timing.read().split()[-2:]
    return float(seconds), float(kilobytes) / 1024.


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    build_dir = os.path.abspath(sys.argv[1])
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    found = commands(build_dir)
    programs = [(name, what) for name, what in PROGRAMS if name in found]
    if not programs:
        sys.exit("compile_cost.py: the build has none of the compile-cost programs "
                 "(target compile_cost_programs of benchmark/Developable_approximation)")
    times = {name: [] for name, _ in programs}
    memory = {name: [] for name, _ in programs}
    with tempfile.TemporaryDirectory() as scratch:
        for run in range(repeats):
            for name, _ in programs:
                seconds, megabytes = compile_once(found[name], os.path.join(scratch, name + ".o"))
                times[name].append(seconds)
                memory[name].append(megabytes)
                print(f"  run {run + 1}: {name}: {seconds:.1f} s, {megabytes:.0f} MB", flush=True)
    reference = programs[0][0]
    print(f"\nCompile cost (median of {repeats} alternated runs, one translation unit each, "
          f"the build's own flags):")
    print(f"  {'program':<40} {'seconds':>8} {'peak MB':>8} {'time / yardstick':>17} {'memory / yardstick':>19}")
    for name, what in programs:
        s, m = statistics.median(times[name]), statistics.median(memory[name])
        rs, rm = s / statistics.median(times[reference]), m / statistics.median(memory[reference])
        print(f"  {what:<40} {s:8.1f} {m:8.0f} {rs:16.2f}x {rm:18.2f}x")


if __name__ == "__main__":
    main()
