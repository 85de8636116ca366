#!/usr/bin/env python3
"""compare's verdict on the corpus of tests/corpus/make_corpus.py.

    corpus_test.py GSBUMP CORPUS_DIR GROUP [ARGS]

Groups:
  batch BACKEND WxH   `compare --mesh good/ --json`: exit 0, every file compared and
                      passing, no pair or check FAIL; each quirk's own assertion (below)
  refused             the refused/ folder: three refusals by name, exit 0; --strict: exit 2
  report              the text report of a batch: the verdict line first, a line per file,
                      the refusals counted by name
  export NODE         `gsbump tangents` on every file with texcoords: the Khronos glTF-Validator
                      finds no error, and every name in the file is the UTF-8 of what was read
                      (Latin-1 names included)
Each assertion names the file and the fix it guards (docs/equivalence.md, "The corpus").
"""
import json
import os
import subprocess
import sys
import tempfile

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what)


def run(gsbump, *args):
    p = subprocess.run([gsbump, *args], capture_output=True, text=True, errors="replace")
    return p.returncode, p.stdout, p.stderr


def pair(runj, a, b):
    for p in runj["pairs"]:
        if p["a"] == a and p["b"] == b:
            return p
    return None


def check_quirks(by):
    # A mesh without texcoords: every part drawn flat on every path, so every pair is
    # bit-equal, and up's reference draws the renderer's flat frame.
    for name in ("box-no-texcoords.obj", "box-flat-no-uv.obj"):
        r = by[name]
        for a, b in (("gs-kilgard", "gs"), ("cpu-smooth", "cpu"), ("gs", "cpu"), ("up", "cpu-up")):
            p = pair(r, a, b)
            check(p and p["verdict"] == "pass" and p["expect_equal"] and max(p["max_abs"]) == 0,
                  f"{name}: {a}:{b} passes, bit-equal (got {p and p['verdict']}, max {p and max(p['max_abs'])})")
        checks = {c["name"]: c for c in r["checks"]}
        check(checks["pixels:up:reference"]["verdict"] == "pass", f"{name}: pixels:up:reference passes (the flat frame)")
    # A house whose roof has sheared UVs: gs-kilgard:gs is equal on the walls and differs on
    # the roof, decided per draw; the chimney has no texcoords.
    p = pair(by["house-partial-uv.obj"], "gs-kilgard", "gs")
    check(p["expect_equal"] and p["verdict"] == "pass" and len(p.get("condition_fails", [])) == 1 and
          "roof" in p["condition_fails"][0] and p["excluded_pixels"] > 0,
          f"house-partial-uv.obj: gs-kilgard:gs judged on the walls, the roof named ({p.get('condition_fails')})")
    check(by["house-partial-uv.obj"]["bump_left_out_draws"] != [], "house-partial-uv.obj: the chimney is drawn without bump mapping")
    # Needle triangles in UV space and a constant UV layout: the robust formulation builds
    # their frames from the normal alone, whatever det's sign, so every corner and pixel has
    # a finite budget (pi before: not checked, and budgets up to 8.7 that saw nothing).
    for name in ("uv-sliver.obj", "equal-texcoords.obj", "collapsed.obj"):
        r = by[name]
        check(r["pass"] and r["not_checked"] == [], f"{name}: passes with every corner budgeted ({r['not_checked']})")
        checks = {c["name"]: c for c in r["checks"]}
        check(checks["frames:up"]["not_checked_corners"] == 0, f"{name}: frames:up checks every corner")
        p = pair(r, "gs", "cpu")
        check(p["largest_budget"] < 1, f"{name}: gs:cpu's largest budget {p['largest_budget']:.3g} is below the colour range")
    check(pair(by["equal-texcoords.obj"], "gs", "cpu")["blind_share"] == 0, "equal-texcoords.obj: no blind pixel")
    # Names that are not UTF-8 arrive as UTF-8 (the JSON parsed, so it is valid UTF-8).
    # Every run: the blind share is reported for every pair expected equal and every pixel check.
    for name, r in by.items():
        for p in r["pairs"]:
            if p["expect_equal"] and not p.get("reported"):
                check(0 <= p["blind_share"] <= 1, f"{name}: {p['a']}:{p['b']} has a blind share")
        for c in r["checks"]:
            if c["name"].startswith("pixels:"):
                check("blind_share" in c, f"{name}: {c['name']} has a blind share")


def batch(gsbump, corpus, backend, size):
    with tempfile.TemporaryDirectory() as tmp:
        rc, out, err = run(gsbump, "compare", "--mesh", os.path.join(corpus, "good"), "--backend", backend, "--size", size,
                           "--out-dir", tmp, "--json")
        check(rc == 0, f"batch on {backend} at {size}: exit {rc}\n{err[-2000:]}")
        entries = json.loads(out)
        check(len(entries) == 16, f"16 files in the batch (got {len(entries)})")
        by = {}
        for e in entries:
            name = os.path.basename(e["file"])
            check(e["status"] == "pass", f"{name} on {backend} at {size}: {e['status']} {e.get('message', '')}")
            if "run" in e:
                by[name] = e["run"]
                for p in e["run"]["pairs"]:
                    check(p["verdict"] != "FAIL", f"{name}: pair {p['a']}:{p['b']} FAIL")
                for c in e["run"]["checks"]:
                    check(c["verdict"] != "FAIL", f"{name}: check {c['name']} FAIL")
                check(os.path.isdir(os.path.join(tmp, e["file"].replace("/", "_").lstrip("._") + "-" + backend)),
                      f"{name}: its images are in its own folder")
        check_quirks(by)
        check("[16/16]" in err, "progress on stderr")


def refused(gsbump, corpus):
    with tempfile.TemporaryDirectory() as tmp:
        rc, out, err = run(gsbump, "compare", "--mesh", os.path.join(corpus, "refused"), "--size", "32x32", "--out-dir", tmp,
                           "--json")
        check(rc == 0, f"refused files do not fail the batch (exit {rc})")
        errors = sorted(e.get("error", "") for e in json.loads(out))
        check(errors == ["empty", "encoding", "index-range"], f"the refusals by name: {errors}")
        rc, _, _ = run(gsbump, "compare", "--mesh", os.path.join(corpus, "refused"), "--size", "32x32", "--out-dir", tmp, "--strict")
        check(rc == 2, f"--strict: a refused file is exit 2 (got {rc})")


def report(gsbump, corpus):
    with tempfile.TemporaryDirectory() as tmp:
        good, bad = os.path.join(corpus, "good"), os.path.join(corpus, "refused")
        rc, out, _ = run(gsbump, "compare", "--mesh", os.path.join(good, "box-no-texcoords.obj"), good, bad, "--size", "48x48",
                         "--out-dir", tmp)
        lines = out.splitlines()
        check(rc == 0, f"report: exit {rc}")
        check(lines[0].startswith("PASS: 20 files, every loaded file within budget; 17 compared, 3 refused"), f"first line: {lines[0]}")
        check(sum(" pass " in l for l in lines) == 17, "a pass line per compared file")
        check(sum(" refused " in l for l in lines) == 3, "a refused line per refused file")
        check(any(l.startswith("refused by error: empty 1, encoding 1, index-range 1") for l in lines), "refusals counted by name")
        check(all(len(l) <= 120 for l in lines), "no line wider than 120 columns")


def export(gsbump, corpus, node):
    here = os.path.dirname(os.path.abspath(__file__))
    validate = os.path.join(here, "..", "export", "validate.mjs")
    good = os.path.join(corpus, "good")
    with tempfile.TemporaryDirectory() as tmp:
        written = []
        for name in sorted(os.listdir(good)):
            if not name.endswith((".obj", ".gltf", ".glb")) or name.startswith("box-"):
                continue  # the boxes have no texcoords: `tangents` refuses them (tested in cli/)
            out = os.path.join(tmp, name + ".gltf")
            rc, _, err = run(gsbump, "tangents", os.path.join(good, name), "--method", "gs", "--out", out)
            check(rc == 0, f"tangents {name}: exit {rc} {err[-500:]}")
            written.append(out)
        p = subprocess.run([node, validate] + written, capture_output=True, text=True)
        check(p.returncode == 0, f"validate.mjs: exit {p.returncode}\n{p.stdout[-3000:]}{p.stderr[-1000:]}")
        for line in p.stdout.splitlines():
            if line.startswith("validate: "):
                check(line.rsplit(": ", 1)[1].startswith("0 errors"), line)
        raw = open(os.path.join(tmp, "latin1-names.obj.gltf"), "rb").read()
        names = [m["name"] for m in json.loads(raw.decode("utf-8"))["materials"]]
        check("Glasrude_grå" in names, f"latin1-names.obj: the material name arrives as UTF-8 ({names})")


def main():
    gsbump, corpus, group = sys.argv[1], sys.argv[2], sys.argv[3]
    if group == "batch":
        batch(gsbump, corpus, sys.argv[4], sys.argv[5])
    elif group == "refused":
        refused(gsbump, corpus)
    elif group == "report":
        report(gsbump, corpus)
    elif group == "export":
        export(gsbump, corpus, sys.argv[4])
    else:
        sys.exit("unknown group " + group)
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
