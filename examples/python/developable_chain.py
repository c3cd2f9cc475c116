#!/usr/bin/env python3
"""From a triangle mesh to a cut pattern with the Python module `developable`: the mesh made
piecewise developable, cut into pieces that lie flat within 0.5 % of edge-length strain, the
pieces merged into few large ones, laid flat, and written as a cut pattern, the model 300 mm
long. Usage: developable_chain.py [MESH [PATTERN]]
  MESH: any triangle mesh meshio reads (an OFF file if meshio is not installed); default: CGAL's
        demo mesh elephant.off, found through the environment variable CGAL_DATA_DIR
  PATTERN: .svg (default: MESH's name with _pattern.svg, in the current folder), .dxf or .pdf"""
import os
import sys

import numpy as np

import developable


def read_mesh(path):
    """(V, F) of a triangle mesh file: with meshio (python3-meshio) if installed, else as OFF."""
    try:
        import meshio
    except ImportError:
        with open(path) as f:  # "OFF", the counts, the vertices, the faces "3 i j k"
            words = [w for line in f for w in line.split("#")[0].split()]
        n, m = int(words[1]), int(words[2])
        V = np.array(words[4:4 + 3 * n], dtype=float).reshape(n, 3)
        return V, np.array(words[4 + 3 * n:4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)[:, 1:]
    mesh = meshio.read(path)
    return mesh.points[:, :3], mesh.get_cells_type("triangle")


def main():
    if len(sys.argv) > 1:
        path = sys.argv[1]
    elif "CGAL_DATA_DIR" in os.environ:
        path = os.path.join(os.environ["CGAL_DATA_DIR"], "meshes", "elephant.off")
    else:
        sys.exit(__doc__)
    name = os.path.splitext(os.path.basename(path))[0]
    output = sys.argv[2] if len(sys.argv) > 2 else name + "_pattern.svg"
    V0, F = read_mesh(path)
    print("%s: %d vertices, %d triangles" % (path, len(V0), len(F)))

    # 1. The approximation, measured: the angle defects before and after, the distance moved.
    V1, run = developable.developable_approximation(V0, F)
    for label, V in (("input ", V0), ("result", V1)):
        s = developable.angle_defect_statistics(V, F)
        print("%s: developable fraction %5.1f %%, median |angle defect| %.2e rad, total %.1f rad"
              % (label, 100 * s.developable_fraction, s.median, s.total))
    d = run.max_deviation_in_mesh_units  # no vertex moved farther: the bound of the merging below
    deviation = developable.surface_deviation(V0, F, V1, F)
    print("%d iterations; Hausdorff distance to the input %.3g (%.2f %% of the diagonal)"
          % (run.number_of_iterations, deviation.hausdorff_distance,
             100 * deviation.hausdorff_distance / deviation.reference_diagonal))

    # 2. Pieces: cut, then merged while the unions stay developable (within d of the input) and
    #    lie flat within the strain bound; then laid flat.
    cut = developable.segment_developable_patches(V1, F)
    V2, merged, _ = developable.merge_developable_patches(
        V1, F, cut.face_patch, reference_points=V0, maximum_deviation=d)
    flat = developable.unfold_developable_patches(V2, F, merged.face_patch, seam_edges=merged.seam_edges)
    print("%d pieces merged into %d, largest edge strain %.2f %%"
          % (cut.report.number_of_patches, flat.report.number_of_patches, 100 * flat.report.max_edge_strain))

    # 3. The cut pattern, at a scale where the model's longest side is 300 mm (one mesh unit is
    #    `mm` millimetres), on one sheet that holds all pieces (sheet_width and sheet_height, in
    #    mesh units, would nest them on sheets of that size).
    mm = 300 / np.ptp(V0, axis=0).max()
    pattern = developable.write_cut_pattern(output, V2, F, flat.face_patch, flat.uv, seam_edges=merged.seam_edges,
                                            length_unit_in_millimeters=mm)
    print("cut pattern: %d pieces on %d sheet(s) of %.0f x %.0f mm, written to %s"
          % (pattern.number_of_pieces, pattern.number_of_sheets, pattern.sheet_width, pattern.sheet_height, output))


if __name__ == "__main__":
    try:
        main()
    except developable.Error as error:  # a mesh or a parameter the package refuses
        sys.exit("refused (%s): %s" % (error.status, error))
