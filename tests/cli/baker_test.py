#!/usr/bin/env python3
"""compare's figures against mikktspace, the frames a baked normal map expects
(PairExpectation::kReported in core/path.h; src/app/compare_reported.h, report_json.h).

    baker_test.py GSBUMP GROUP

The bounds: where every method's exact tangent is the same direction (a flat plane with
orthogonal, uniform UVs; a cylinder whose chart is rectangular, where by symmetry every
flat triangle's dP/ds projected against a vertex normal is the circumferential direction
there, as MikkTSpace's angle-weighted sum of them is), the angle may only be the float32
rounding the frame check allows per corner: the scene's frame_budget_rad. Elsewhere the
test asserts what the construction forces: 180 degrees and the other handedness where
per-vertex sums cross a welded mirror seam, the scene's own Kilgard/Lengyel difference on
the sheared plane (MikkTSpace is Lengyel's frame on a flat, uniformly mapped chart), and
every corner's handedness flipped under --fault flip-bitangent.

scenes:  brick-wall and sheared (catalogue scenes), the default report and --verbose
meshes:  tests/cli/baker_meshes.py's OBJ files (welded and split mirror seams, a seam
         cylinder, a mirrored UV sphere with UV-degenerate and zero-area triangles)
fault:   --fault flip-bitangent shows as handedness differences of gs only
"""
import json
import math
import os
import subprocess
import sys
import tempfile

BIN, GROUP = sys.argv[1], sys.argv[2]
HERE = os.path.dirname(os.path.abspath(__file__))
METHODS = ["gs", "gs-kilgard", "cpu", "cpu-smooth", "mikk-carried"]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def compare(tmp, *args):
    p = subprocess.run([BIN, "compare", "--backend", "osmesa", "--size", "96x96", "--out-dir", os.path.join(tmp, "out"), *args],
                       capture_output=True)
    return p.returncode, p.stdout.decode("utf-8")


def reported(tmp, *args):
    """The JSON run and its reported pairs against mikktspace, by method."""
    rc, out = compare(tmp, "--json", *args)
    d = json.loads(out)
    pairs = {p["a"]: p for p in d["pairs"] if p.get("reported") and p["b"] == "mikktspace"}
    check(sorted(pairs) == sorted(METHODS), f"{' '.join(args)}: reported against mikktspace: {sorted(pairs)}")
    for p in pairs.values():
        for key in ("corners", "compared", "no_direction", "other_sign", "median_deg", "p99_deg", "max_deg"):
            check(key in p["corners"], f"{' '.join(args)}: {p['a']}: corners.{key}")
        check("budget_fraction" in p and "pixels_over_budget" in p, f"{' '.join(args)}: {p['a']}: budget fraction")
    return rc, d, pairs


def budget_deg(d):
    return d["frame_budget_rad"] * 180 / math.pi


def scenes(tmp):
    rc, d, pairs = reported(tmp, "--scene", "brick-wall")
    check(rc == 0 and d["pass"] is True, f"brick-wall passes (exit {rc})")
    for m, p in pairs.items():
        c = p["corners"]
        check(c["compared"] == c["corners"] > 0 and c["no_direction"] == 0, f"brick-wall {m}: every corner compared {c}")
        check(c["max_deg"] <= budget_deg(d), f"brick-wall {m}: max {c['max_deg']} deg <= frame budget {budget_deg(d)}")
        check(c["other_sign"] == 0, f"brick-wall {m}: no handedness difference")
        check(p["budget_fraction"] <= 1, f"brick-wall {m}: image within the pair budget ({p['budget_fraction']})")

    rc, d, pairs = reported(tmp, "--scene", "sheared")
    # Reported pairs never decide the verdict: gs-kilgard is 31 degrees from mikktspace and far over the budget.
    check(rc == 0 and d["pass"] is True, f"sheared passes (exit {rc}) with its reported pairs over budget")
    k = pairs["gs-kilgard"]
    shear = d["convention"]["tangent_max_deg"]
    check(abs(k["corners"]["median_deg"] - shear) <= budget_deg(d) and shear > 30,
          f"sheared gs-kilgard vs mikktspace: median {k['corners']['median_deg']} = Kilgard vs Lengyel {shear}")
    check(k["budget_fraction"] > 1 and k["pixels_over_budget"] > 0, f"sheared gs-kilgard: image over the pair budget {k['budget_fraction']}")
    for m in ("gs", "cpu", "cpu-smooth"):
        c = pairs[m]["corners"]
        check(c["max_deg"] <= budget_deg(d) and c["other_sign"] == 0, f"sheared {m}: Lengyel's frame is MikkTSpace's on a flat chart {c}")

    # The default report: the summary rows, in 120 columns, the first line unchanged.
    rc, out = compare(tmp, "--scene", "sheared")
    lines = out.splitlines()
    check(lines[0].startswith("PASS"), f"first line is the verdict: {lines[0]!r}")
    at = [i for i, l in enumerate(lines) if l.startswith("against mikktspace, the baked frames")]
    check(len(at) == 1, "the report has the against-mikktspace summary")
    if at:
        rows = {l.split()[0]: l.split() for l in lines[at[0] + 2:at[0] + 2 + len(METHODS)]}
        check(sorted(rows) == sorted(METHODS), f"one row per method: {sorted(rows)}")
        if "gs-kilgard" in rows:
            check(abs(float(rows["gs-kilgard"][1]) - shear) < 1e-3, f"gs-kilgard's median in the text: {rows['gs-kilgard']}")
    rc, verbose = compare(tmp, "--scene", "all", "--verbose")
    for text, what in ((out, "compare"), (verbose, "compare --verbose")):
        wide = [l for l in text.splitlines() if len(l) > 120]
        check(not wide, f"{what}: every line <= 120 columns {wide[:1]}")
    check(sum(":mikktspace " in l for l in verbose.splitlines()) == 5 * len(METHODS), "--verbose: a row per scene and method")


def meshes(tmp):
    subprocess.run([sys.executable, os.path.join(HERE, "baker_meshes.py"), tmp], check=True)
    mesh = lambda name: ("--mesh", os.path.join(tmp, name))

    rc, d, pairs = reported(tmp, *mesh("mirror-welded.obj"))
    s = pairs["cpu-smooth"]["corners"]
    check(s["max_deg"] >= 90 and s["other_sign"] >= 1, f"welded mirror seam: cpu-smooth crosses it, MikkTSpace splits {s}")
    for m in ("gs", "cpu"):
        c = pairs[m]["corners"]
        check(c["max_deg"] <= budget_deg(d) and c["other_sign"] == 0, f"welded mirror seam: per-triangle {m} sees each island {c}")

    rc, d, pairs = reported(tmp, *mesh("mirror-split.obj"))
    s = pairs["cpu-smooth"]["corners"]
    check(s["max_deg"] <= budget_deg(d) and s["other_sign"] == 0, f"split mirror seam: cpu-smooth is MikkTSpace's frame {s}")

    rc, d, pairs = reported(tmp, *mesh("seam-cylinder.obj"))
    # Smooth normals on a rectangular chart: Kilgard's and Lengyel's directions agree (0°)
    # but Kilgard's rows are shorter than 1, so gs-kilgard:gs is a convention difference,
    # not an expected equality, and the comparison passes.
    kg = [p for p in d["pairs"] if p["a"] == "gs-kilgard" and p["b"] == "gs"]
    check(rc == 0 and len(kg) == 1 and not kg[0]["expect_equal"] and d["convention"]["row_max_difference"] > d["frame_budget_rad"],
          f"seam cylinder: compare passes with gs-kilgard:gs a convention difference (rc {rc}, {kg}, {d.get('convention')})")
    for m in ("gs", "cpu", "cpu-smooth"):
        c = pairs[m]["corners"]
        check(c["compared"] == c["corners"] and c["max_deg"] <= budget_deg(d) and c["other_sign"] == 0,
              f"seam cylinder (rectangular chart): {m} within the frame budget of mikktspace {c}")

    rc, d, pairs = reported(tmp, *mesh("mirror-sphere.obj"))
    for m, p in pairs.items():
        c = p["corners"]
        check(c["no_direction"] > 0 and c["compared"] + c["no_direction"] == c["corners"], f"mirror sphere {m}: UV-degenerate corners {c}")
    check(pairs["cpu-smooth"]["corners"]["max_deg"] >= 90, "mirror sphere: cpu-smooth across the welded mirror meridians")


def fault(tmp):
    rc, d, pairs = reported(tmp, "--scene", "brick-wall", "--fault", "flip-bitangent")
    check(rc == 1, f"the fault fails the run (exit {rc})")
    g = pairs["gs"]["corners"]
    check(g["other_sign"] == g["compared"] == g["corners"] > 0, f"flip-bitangent: every gs corner has the other handedness {g}")
    for m in ("gs-kilgard", "cpu", "cpu-smooth"):
        check(pairs[m]["corners"]["other_sign"] == 0, f"flip-bitangent is built into gs only: {m} {pairs[m]['corners']}")
    check(pairs["gs"]["budget_fraction"] > 1, f"flip-bitangent: gs's image over the pair budget ({pairs['gs']['budget_fraction']})")


with tempfile.TemporaryDirectory() as tmp:
    {"scenes": scenes, "meshes": meshes, "fault": fault}[GROUP](tmp)
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
