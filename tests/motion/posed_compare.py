#!/usr/bin/env python3
"""The motion fixtures compared pose by pose, exported posed, and played by the demo.
Python 3 standard library only.

    posed_compare.py GSBUMP MAKE_MOTION_FIXTURES GROUP [NODE]

GROUP egl | osmesa: `gsbump compare --mesh FILE --time T` on that backend for every
fixture at every sampled time (the keys, between them, and past the last key, which
clamps); each must exit 0 and print PASS first, and the report must carry mikk-carried's
row against MikkTSpace re-derived on the posed mesh (0 degrees at rest, more once bent).
The fault runs (--fault normal-unskinned, morph-weight-ignored) must exit 1 with FAIL.
GROUP export: `gsbump tangents FILE --method gs --time T` writes the posed mesh; each file
must pass the glTF-Validator (NODE, tests/export/validate.mjs) without errors or warnings
and hold the deformed positions at 0.5 s, not the stored ones.
"""
import json, os, re, struct, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATE = os.path.join(HERE, "..", "export", "validate.mjs")
TIMES = ["0", "0.25", "0.5", "0.6", "1", "1.5"]
FILES = ["tube.gltf", "mirrored.gltf", "morph_tangents.gltf", "morph_no_tangents.gltf"]
CARRIED = re.compile(r"^\s*mikk-carried\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)\s+(\d+)")

failures = []


def fail(msg):
    print("FAIL:", msg)
    failures.append(msg)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def compare_group(gsbump, work, backend):
    for name in FILES:
        f = os.path.join(work, name)
        for t in TIMES:
            p = run([gsbump, "compare", "--mesh", f, "--time", t, "--backend", backend, "--size", "160x160",
                     "--out-dir", os.path.join(work, "out")])
            first = p.stdout.splitlines()[0] if p.stdout else ""
            if p.returncode != 0 or not first.startswith("PASS"):
                fail("%s at %s s on %s: exit %d, %s %s" % (name, t, backend, p.returncode, first, p.stderr.strip()[-300:]))
                continue
            if "drawn at animation" not in p.stderr:
                fail("%s at %s s: no line says which pose was drawn: %s" % (name, t, p.stderr.strip()))
            rows = [CARRIED.match(l) for l in p.stdout.splitlines()]
            rows = [r for r in rows if r]
            if not rows:
                fail("%s at %s s: no mikk-carried row in the report" % (name, t))
                continue
            p99 = float(rows[0].group(2))
            print("ok: %s at %s s on %s: PASS, mikk-carried p99 %.3f deg" % (name, t, backend, p99))
            if t == "0" and p99 > 1e-3:
                fail("%s at rest: mikk-carried differs from MikkTSpace by %.3f deg (p99); it must equal it" % (name, p99))
            if name == "tube.gltf" and t == "1" and p99 < 1.0:
                fail("tube bent 120 degrees: mikk-carried p99 %.3f deg, expected the carried frames to lag" % p99)
    # The faults of a skinning vertex stage: caught at a bent pose.
    for fault, name in (("normal-unskinned", "tube.gltf"), ("morph-weight-ignored", "morph_tangents.gltf")):
        p = run([gsbump, "compare", "--mesh", os.path.join(work, name), "--time", "0.5", "--backend", backend, "--size", "160x160",
                 "--fault", fault, "--out-dir", os.path.join(work, "out")])
        first = p.stdout.splitlines()[0] if p.stdout else ""
        if p.returncode != 1 or not first.startswith("FAIL"):
            fail("--fault %s on %s: exit %d, %s (the fault went unseen)" % (fault, name, p.returncode, first))
        else:
            print("ok: --fault %s on %s: caught (%s)" % (fault, name, first[:80]))


def positions(glb):
    """POSITION of every primitive of a GLB gsbump wrote (float VEC3, tightly packed)."""
    data = open(glb, "rb").read()
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + jlen])
    binary = data[20 + jlen + 8:]
    out = []
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            acc = doc["accessors"][prim["attributes"]["POSITION"]]
            view = doc["bufferViews"][acc["bufferView"]]
            start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
            out.append(struct.unpack_from("<%df" % (3 * acc["count"]), binary, start))
    return out


def export_group(gsbump, work, node):
    written = []
    for name in FILES:
        for t in ("0", "0.5", "1"):
            out = os.path.join(work, "%s-%s.glb" % (name.split(".")[0], t))
            p = run([gsbump, "tangents", os.path.join(work, name), "--method", "gs", "--time", t, "--out", out, "--backend", "egl"])
            if p.returncode != 0 or not os.path.isfile(out):
                fail("tangents %s --time %s: exit %d %s" % (name, t, p.returncode, p.stderr.strip()[-300:]))
                continue
            written.append(out)
        # At 0.5 s the tube is bent 60 degrees and the plane at its morph's peak (it returns to rest at 1 s).
        rest, bent = (os.path.join(work, "%s-%s.glb" % (name.split(".")[0], t)) for t in ("0", "0.5"))
        if os.path.isfile(rest) and os.path.isfile(bent):
            moved = max(abs(a - b) for pa, pb in zip(positions(rest), positions(bent)) for a, b in zip(pa, pb))
            if moved < 0.05:
                fail("tangents %s: the export at 0.5 s is the rest shape (largest move %.3g)" % (name, moved))
            else:
                print("ok: tangents %s: posed export moves up to %.3f" % (name, moved))
    p = run([node, VALIDATE] + written)
    print(p.stdout, end="")
    for line in p.stdout.splitlines():
        m = re.match(r"^validate: (.*): (\d+) errors, (\d+) warnings", line)
        if m and (int(m.group(2)) or int(m.group(3))):
            fail("%s: %s errors, %s warnings" % (os.path.basename(m.group(1)), m.group(2), m.group(3)))
    if p.returncode not in (0, 1) or "validate:" not in p.stdout:
        fail("validate.mjs exit %d: %s" % (p.returncode, p.stderr.strip()[-300:]))


def main():
    if len(sys.argv) not in (4, 5):
        print(__doc__)
        return 2
    gsbump, tool, group = sys.argv[1], sys.argv[2], sys.argv[3]
    node = sys.argv[4] if len(sys.argv) == 5 else "node"
    with tempfile.TemporaryDirectory(prefix="gsbump-posed-") as work:
        p = run([tool, work])
        if p.returncode != 0:
            print("FAIL: make_motion_fixtures: %s%s" % (p.stdout, p.stderr))
            return 1
        if group in ("egl", "osmesa"):
            compare_group(gsbump, work, group)
        elif group == "export":
            export_group(gsbump, work, node)
        else:
            print(__doc__)
            return 2
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
