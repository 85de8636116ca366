#!/usr/bin/env python3
"""Meshes shaped like the ones users bring, for `gsbump compare --mesh` against mikktspace.

  baker_meshes.py OUTDIR

Writes OBJ files (smooth unit normals, one v/vt/vn index per vertex, so corners that
share a vertex share an index and cpu-smooth sums over them):
  mirror-welded.obj  two quads whose second UV island is mirrored in u, welded at the
                     seam x = 0 (the seam's vertices carry one texcoord on both sides, as
                     a mirror modifier leaves them)
  mirror-split.obj   the same, the seam's vertices split (one texcoord index per island)
  mirror-sphere.obj  a UV sphere mapped mirror-symmetrically (u = |longitude| / 2 pi),
                     welded on the two mirror meridians, zero-area triangles at the poles
                     and a UV-degenerate band (one texcoord) around the north pole: the
                     character-like case
  seam-cylinder.obj  a smooth cylinder with one ordinary UV seam (u wraps, split there),
                     uniformly mapped: the smooth-chart case
"""
import math
import os
import sys


def write_obj(path, positions, texcoords, normals, faces):
    """faces: triangles of (v, vt, vn) index triples, 0-based."""
    with open(path, "w") as f:
        for p in positions:
            f.write("v %.9g %.9g %.9g\n" % p)
        for t in texcoords:
            f.write("vt %.9g %.9g\n" % t)
        for n in normals:
            f.write("vn %.9g %.9g %.9g\n" % n)
        for tri in faces:
            f.write("f " + " ".join("%d/%d/%d" % (v + 1, t + 1, n + 1) for v, t, n in tri) + "\n")


def mirror_quads(path, welded):
    positions = [(-1, -1, 0), (0, -1, 0), (0, 1, 0), (-1, 1, 0), (1, -1, 0), (1, 1, 0)]
    texcoords = [(0, 0), (1, 0), (1, 1), (0, 1), (1, 0), (0, 0), (0, 1), (1, 1)]
    s0, s1 = (1, 2) if welded else (4, 7)  # the seam's texcoords on the mirrored island
    faces = [[(0, 0, 0), (1, 1, 0), (2, 2, 0)], [(0, 0, 0), (2, 2, 0), (3, 3, 0)],
             [(1, s0, 0), (4, 5, 0), (5, 6, 0)], [(1, s0, 0), (5, 6, 0), (2, s1, 0)]]
    write_obj(path, positions, texcoords, [(0, 0, 1)], faces)


def mirror_sphere(path, around=32, rings=16, degenerate_rings=2):
    positions, texcoords, faces = [], [], []
    index = {}
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for a in range(around):
            phi = -math.pi + 2 * math.pi * a / around
            positions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
            u = abs(phi) / (2 * math.pi)  # mirrored: the halves phi < 0 and phi > 0 share the chart
            v = 1 - r / rings
            if r < degenerate_rings:
                u, v = 0.25, 1.0  # collapsed UVs around the north pole
            texcoords.append((u, v))
            index[(r, a)] = len(positions) - 1
    for r in range(rings):
        for a in range(around):
            b = (a + 1) % around  # wraps at phi = +-pi: the back mirror meridian, welded
            v00, v01, v10, v11 = index[(r, a)], index[(r, b)], index[(r + 1, a)], index[(r + 1, b)]
            for tri in ((v00, v10, v11), (v00, v11, v01)):  # counter-clockwise seen from outside
                faces.append([(i, i, i) for i in tri])
    write_obj(path, positions, texcoords, positions, faces)


def seam_cylinder(path, around=32, along=8):
    positions, normals, texcoords, faces = [], [], [], []
    for a in range(around + 1):  # column `around` repeats column 0's position with u = 1
        phi = 2 * math.pi * a / around
        for k in range(along + 1):
            positions.append((math.cos(phi), -1 + 2 * k / along, -math.sin(phi)))
            normals.append((math.cos(phi), 0, -math.sin(phi)))
            texcoords.append((a / around, k / along))
    at = lambda a, k: a * (along + 1) + k
    for a in range(around):
        for k in range(along):
            for tri in ((at(a, k), at(a + 1, k), at(a + 1, k + 1)), (at(a, k), at(a + 1, k + 1), at(a, k + 1))):
                faces.append([(i, i, i) for i in tri])
    write_obj(path, positions, texcoords, normals, faces)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    mirror_quads(os.path.join(out, "mirror-welded.obj"), True)
    mirror_quads(os.path.join(out, "mirror-split.obj"), False)
    mirror_sphere(os.path.join(out, "mirror-sphere.obj"))
    seam_cylinder(os.path.join(out, "seam-cylinder.obj"))


if __name__ == "__main__":
    main()
