#!/usr/bin/env python3
"""Peak RSS of loading and rendering a 1M-triangle mesh (docs/formats.md, "Memory").

Writes a GLB grid of 708 x 708 quads (1,002,528 triangles, 502,681 vertices with
POSITION, NORMAL, TEXCOORD_0 and uint32 indices), renders it through `path` on `backend`
and reads the child's peak resident set size (getrusage ru_maxrss). The limit is derived
from the mesh's own bytes B (vertex and index arrays, 28.1 MB here):

    limit = baseline + k * B,   k = 8 for the indexed paths (gs, ...), 16 for cpu

where `baseline` is the peak RSS of rendering the one-quad brick-wall scene through the
same path at the same size (the GL driver, LLVM and the program themselves). What is
held at once, in copies of B: loading peaks at 3 (the file's bytes, tinygltf's buffer,
the loaded arrays; the first two are freed when the loader returns), then 2 (the asset
and the Scene's copy), then the renderer's vertex data and the driver's copy of the
buffers: 2 more for the indexed paths, and for cpu, which de-indexes (3 corners per
triangle, 48 bytes each with the tangent: 5.1 B) and computes the corner tangents first
(1.7 B), about 12 more. k leaves a margin of 2 to 4 copies for allocator slack.

The `nodes` layout draws the same number of triangles as a glTF scene: one grid of
354 x 354 quads (250,632 triangles) placed by four nodes (translated, rotated under a
parent, scaled non-uniformly, mirrored), 1,002,528 triangles drawn. There B is the bytes
of the mesh as drawn (four times the shared grid), so the limit is the one a file
holding four separate grids would get: sharing may only save memory.

    mesh_memory_test.py GSBUMP BACKEND PATH [grid|nodes]
"""
import os, resource, struct, subprocess, sys, tempfile

def grid_glb(n, layout="grid"):
    """The GLB of an n x n quad grid (2 n^2 triangles) and the bytes of its vertex and
    index arrays; `nodes` places it by the four nodes described above."""
    verts = (n + 1) * (n + 1)
    pos = bytearray(); nor = bytearray(); uv = bytearray(); idx = bytearray()
    for j in range(n + 1):
        for i in range(n + 1):
            a, b = i / n, j / n
            pos += struct.pack("<3f", 2 * a - 1, 2 * b - 1, 0.0)
            uv += struct.pack("<2f", 4 * a, 1 - 4 * b)
    nor = struct.pack("<3f", 0, 0, 1) * verts
    at = lambda i, j: j * (n + 1) + i
    tri = []
    for j in range(n):
        for i in range(n):
            tri += [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)]
    idx = struct.pack("<%dI" % len(tri), *tri)
    binary = bytes(pos) + bytes(nor) + bytes(uv) + idx
    o1, o2, o3 = len(pos), len(pos) + len(nor), len(pos) + len(nor) + len(uv)
    nodes = ''
    if layout == "nodes":
        nodes = ('"scene":0,"scenes":[{"nodes":[0,1,2,4]}],"nodes":[{"mesh":0,"translation":[-2.2,0,0]},'
                 '{"rotation":[0,0.3826834,0,0.9238795],"children":[3]},{"mesh":0,"translation":[2.2,0,0],"scale":[-1,1,1]},'
                 '{"mesh":0,"translation":[0,2.2,0]},{"mesh":0,"matrix":[1.5,0,0,0,0,0.5,0,0,0,0,1,0,0,-2.2,0,1]}],')
    json = ('{"asset":{"version":"2.0"},' + nodes + '"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"mode":4}]}],'
            '"buffers":[{"byteLength":%d}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":%d},{"buffer":0,"byteOffset":%d,"byteLength":%d},'
            '{"buffer":0,"byteOffset":%d,"byteLength":%d},{"buffer":0,"byteOffset":%d,"byteLength":%d}],'
            '"accessors":[{"bufferView":0,"componentType":5126,"count":%d,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},'
            '{"bufferView":1,"componentType":5126,"count":%d,"type":"VEC3"},{"bufferView":2,"componentType":5126,"count":%d,"type":"VEC2"},'
            '{"bufferView":3,"componentType":5125,"count":%d,"type":"SCALAR"}]}') % (
        len(binary), len(pos), o1, len(nor), o2, len(uv), o3, len(idx), verts, verts, verts, len(tri))
    js = json.encode() + b" " * ((4 - len(json) % 4) % 4)
    glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(js) + 8 + len(binary)) + struct.pack("<I", len(js)) + b"JSON" + js + \
          struct.pack("<I", len(binary)) + b"BIN\0" + binary
    return glb, len(binary), len(tri) // 3


def peak(args):
    """(exit code, peak RSS in bytes) of one run: each in its own child of a fresh python
    child, so RUSAGE_CHILDREN is that run's."""
    code = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
            "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", code] + args, capture_output=True, text=True, check=True).stdout.split()
    return int(out[0]), int(out[1]) * 1024


def main():
    gsbump, backend, path = sys.argv[1:4]
    layout = sys.argv[4] if len(sys.argv) > 4 else "grid"
    glb, bin_bytes, triangles = grid_glb(708 if layout == "grid" else 354, layout)
    work = tempfile.mkdtemp()
    mesh = os.path.join(work, "grid.glb")
    open(mesh, "wb").write(glb)

    common = ["--backend", backend, "--size", "256x256"]
    rc, base = peak([gsbump, "render", "--scene", "brick-wall", "--path", path, "--out", os.path.join(work, "b.png")] + common)
    assert rc == 0, "baseline render failed"
    rc, rss = peak([gsbump, "render", "--mesh", mesh, "--path", path, "--out", os.path.join(work, "m.png")] + common)
    assert rc == 0, "1M-triangle render failed"
    instances = 4 if layout == "nodes" else 1
    mesh_bytes = instances * bin_bytes
    limit = base + (16 if path == "cpu" else 8) * mesh_bytes
    print("%s %s %s: %d triangles drawn, mesh as drawn %.1f MB, baseline %.1f MB, peak RSS %.1f MB (%.1fx the mesh over the baseline), limit %.1f MB" % (
        backend, path, layout, instances * triangles, mesh_bytes / 1e6, base / 1e6, rss / 1e6, (rss - base) / mesh_bytes, limit / 1e6))
    if rss > limit:
        print("FAIL: peak RSS over the limit")
        return 1
    return 0

if __name__ == "__main__":
    sys.exit(main())
