#!/usr/bin/env python3
"""Peak RSS and time of `gsbump tangents` writing a GLB of a large grid (docs/results.md,
"Export at scale"; docs/formats.md, "Memory").

    export_memory_test.py GSBUMP BACKEND METHOD [--grid N] [--gltf-transform CLI]

Writes the grid GLB of mesh_memory_test.py (N x N quads, 2 N^2 triangles; N = 300 by
default, 180,000 triangles, CI-sized; N = 708 gives the 1,002,528 triangles of the goal),
exports it through METHOD to a GLB without a CSV, and reads the child's peak resident set
size (getrusage ru_maxrss) and its wall, user and system time. The limit is derived from
the input's vertex and index bytes B, its corner count C and the written GLB's size G:

    limit = baseline + 5 * B + 20 * C + W + 2.6 * G

`baseline` is the peak RSS of the same export of a one-quad grid (the program, and for the
methods set up in GL the driver). What is held at once: the input at most 5 times (the
loaded asset, the flattened asset and its placed meshes; for the geometry-stage methods
also the scene built for the capture and its meshes), the method's tangents and flags (20
bytes a corner), the method's working memory W, the copy being written (its vertex arrays
and tangents, at most G) and the GLB itself (G); 0.6 G is left for allocator slack. W is
mikktspace's workspace for mikktspace (core/mikktspace.h: about 120 bytes a triangle); for
gs, gs-kilgard and up, which stream the capture (Renderer::streamCapture) and keep only
the tangent, sign and flags, the draw's upload (the renderer's vertex and index arrays and
the driver's copy of them, at most 2 * B) and the one feedback buffer of the renderer's
capture chunk (65,536 triangles, 3 corners each, a record of at most 28 floats: the
layout of shaders/shared.defs with kMaxLights = 4, scene/scene.h); for compute, which streams
its capture in the same chunks, the same plus the per-corner buffers its setup writes (a
48-byte vertex record and a 4-byte flag a corner); 0 for the others.
The time is printed, not asserted (it depends on the machine's load, printed with it).

--gltf-transform CLI also runs `node CLI tangents IN OUT` (npm @gltf-transform/cli,
tests/package.json: MikkTSpace in WebAssembly) on the same file in the same run, for the
comparison in docs/results.md.
"""
import os, resource, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mesh_memory_test import grid_glb  # noqa: E402

CAPTURE_CHUNK = 65536  # triangles (Renderer::streamCapture)
RECORD_BYTES = 28 * 4  # the capture record with kMaxLights = 4 lights (shaders/shared.defs)
GEOMETRY_STAGE = ("gs", "gs-kilgard", "up")
GPU_SETUP = GEOMETRY_STAGE + ("compute",)  # the methods whose frames come from a GL context
CORNER_RECORD_BYTES = 48 + 4  # compute's per-corner vertex record and flags (render/vertex_layout.h)


def measure(args):
    """(exit code, peak RSS bytes, wall s, user s, sys s, stderr) of one run in a fresh child."""
    code = ("import resource, subprocess, sys, time; t = time.monotonic(); r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, "
            "stderr=subprocess.PIPE, text=True); w = time.monotonic() - t; u = resource.getrusage(resource.RUSAGE_CHILDREN); "
            "sys.stderr.write(r.stderr); print(r.returncode, u.ru_maxrss, w, u.ru_utime, u.ru_stime)")
    p = subprocess.run([sys.executable, "-c", code] + args, capture_output=True, text=True, check=True)
    rc, rss, wall, user, system = p.stdout.split()
    return int(rc), int(rss) * 1024, float(wall), float(user), float(system), p.stderr


def main():
    gsbump, backend, method = sys.argv[1:4]
    rest = sys.argv[4:]
    n = int(rest[rest.index("--grid") + 1]) if "--grid" in rest else 300
    cli = rest[rest.index("--gltf-transform") + 1] if "--gltf-transform" in rest else None
    work = tempfile.mkdtemp()
    glb, in_bytes, triangles = grid_glb(n)
    mesh = os.path.join(work, "grid.glb")
    open(mesh, "wb").write(glb)
    tiny = os.path.join(work, "tiny.glb")
    open(tiny, "wb").write(grid_glb(1)[0])
    extra = ["--backend", backend] if method in GPU_SETUP else []
    rc, base, *_ = measure([gsbump, "tangents", tiny, "--method", method, "--out", os.path.join(work, "tiny-out.glb")] + extra)
    assert rc == 0, "the one-quad export failed"
    out = os.path.join(work, "out.glb")
    rc, rss, wall, user, system, err = measure([gsbump, "tangents", mesh, "--method", method, "--out", out] + extra)
    if rc != 0:
        print("FAIL: tangents exited %d: %s" % (rc, err[-2000:]))
        return 1
    if os.path.exists(os.path.join(work, "out.csv")):
        print("FAIL: a CSV was written without --csv")
        return 1
    g = os.path.getsize(out)
    work_bytes = (2 * in_bytes + 3 * CAPTURE_CHUNK * RECORD_BYTES + (CORNER_RECORD_BYTES * 3 * triangles if method == "compute" else 0)
                  if method in GPU_SETUP else 120 * triangles if method == "mikktspace" else 0)
    limit = base + 5 * in_bytes + 20 * 3 * triangles + work_bytes + 2.6 * g
    load = os.getloadavg()
    print("%s %s: %d triangles, input %.1f MB, GLB %.1f MB: wall %.2f s (user %.2f s, sys %.2f s), peak RSS %.1f MB, baseline %.1f MB, "
          "limit %.1f MB; load average %.2f %.2f %.2f" % (method, backend if extra else "cpu", triangles, in_bytes / 1e6, g / 1e6, wall, user,
                                                          system, rss / 1e6, base / 1e6, limit / 1e6, *load))
    # Progress on stderr: each step once the command has run for over a second, none before.
    steps = [l for l in err.splitlines() if l.startswith("gsbump: tangents: ")]
    if wall > 1.5 and not steps:
        print("FAIL: a %.1f s export printed no progress on stderr" % wall)
        return 1
    if cli:
        rc, trss, twall, tuser, tsys, terr = measure(["node", cli, "tangents", mesh, os.path.join(work, "gt.glb")])
        print("gltf-transform tangents: exit %d, wall %.2f s (user %.2f s, sys %.2f s), peak RSS %.1f MB, GLB %.1f MB" % (
            rc, twall, tuser, tsys, trss / 1e6, os.path.getsize(os.path.join(work, "gt.glb")) / 1e6 if rc == 0 else 0))
    if rss > limit:
        print("FAIL: peak RSS over the limit")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
