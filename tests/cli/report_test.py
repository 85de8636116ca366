#!/usr/bin/env python3
"""The report people read, the help and the JSON of gsbump (src/app/compare_report.h,
src/app/command_table.cpp, src/app/report_json.h).

    report_test.py GSBUMP GROUP

report:  the main job and compare open with PASS or FAIL, and the first line agrees with
         the exit code; one line per scene and backend; no line wider than 120 columns,
         with or without --verbose; a fault built into the gs path (--fault) turns the
         first line to FAIL and the exit code to 1.
help:    `gsbump help CMD`, `gsbump CMD --help` and `-h` print the command's usage and
         every option it declares; an unknown option is exit 2 naming the option, for
         every command.
json:    a mesh file whose name holds quotes, a backslash, control characters and
         non-ASCII: compare --json parses (python's json) and gives the name back.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

BIN, GROUP = sys.argv[1], sys.argv[2]
COMMANDS = ["scenes", "render", "compare", "stability", "bench", "demo", "study", "tangents", "help"]
failures = []


def run(*args, cwd=None):
    p = subprocess.run([BIN, *args], capture_output=True, cwd=cwd)
    return p.returncode, p.stdout.decode("utf-8"), p.stderr.decode("utf-8", "replace")


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def check_width(text, what):
    wide = [line for line in text.splitlines() if len(line) > 120]  # len of str: columns, not bytes
    check(not wide, f"{what}: every line <= 120 columns" + (f" (widest {max(map(len, wide))}: {wide[0]!r})" if wide else ""))


def check_report(rc, out, what, runs):
    lines = out.splitlines()
    first = lines[0] if lines else ""
    check(first.startswith("PASS") or first.startswith("FAIL"), f"{what}: first line is the verdict: {first!r}")
    check(first.startswith("PASS" if rc == 0 else "FAIL") and rc in (0, 1), f"{what}: exit {rc} agrees with {first[:4]!r}")
    per_run = [line for line in lines[1:] if re.match(r"^\S+\s+(egl|osmesa)\s+(pass|FAIL)\s", line)]
    check(len(per_run) == runs, f"{what}: {len(per_run)} lines for {runs} scene/backend runs")
    return per_run


def report(tmp):
    names = [line.split()[0] for line in run("scenes")[1].splitlines()]
    rc, out, _ = run("--size", "64x64", "--out-dir", os.path.join(tmp, "main"))
    per_run = check_report(rc, out, "gsbump", 2 * len(names))
    check(rc == 0, f"gsbump passes (exit {rc})")
    check_width(out, "gsbump")
    sheared = [line for line in per_run if line.startswith("sheared")]
    check(all("gs-kilgard vs gs: 31.0° on sheared UVs, expected" in line for line in sheared) and len(sheared) == 2,
          f"the sheared plane's convention difference is named as expected: {sheared}")
    check(all(re.search(r" (pass|FAIL) \d\.\d{3} of budget \S+", line) for line in per_run),
          "each line gives its worst check as a fraction of its budget")
    rc, out, _ = run("--size", "64x64", "--out-dir", os.path.join(tmp, "main"), "--verbose")
    check_report(rc, out, "gsbump --verbose", 2 * len(names))
    check_width(out, "gsbump --verbose")
    check("tolerance (budget)" in out and "(pixel pair)" in out and "(equal frames)" in out and "per-triangle" in out
          and "per-pixel" in out and " blind " in out,
          "--verbose: the tables name the budget that decided")
    for fault in ["flip-bitangent", "swap-texcoords", "no-normalize"]:
        rc, out, _ = run("compare", "--scene", "all", "--backend", "osmesa", "--size", "64x64", "--fault", fault,
                         "--out-dir", os.path.join(tmp, "fault"))
        check_report(rc, out, f"compare --fault {fault}", len(names))
        check(rc == 1 and out.startswith("FAIL"), f"compare --fault {fault}: FAIL, exit {rc}")
        check_width(out, f"compare --fault {fault}")
    rc, out, _ = run("compare", "--scene", "torus", "--backend", "egl", "--size", "64x64", "--tess", "16,8",
                     "--fault", "no-gram-schmidt", "--out-dir", os.path.join(tmp, "fault"), "--verbose")
    check_report(rc, out, "compare --fault no-gram-schmidt (coarse torus)", 1)
    check(rc == 1 and re.search(r"^torus +egl +FAIL ", out, re.M), "the coarse torus without Gram-Schmidt fails")
    check_width(out, "compare --fault no-gram-schmidt --verbose")


def help_(tmp):
    rc, out, _ = run("help")
    listed = re.findall(r"^  gsbump (\S+)", out, re.M)
    check(rc == 0 and set(COMMANDS) <= set(listed), f"gsbump help lists every command: {listed}")
    check_width(out, "gsbump help")
    for cmd in COMMANDS:
        outs = [run("help", cmd), run(cmd, "--help"), run(cmd, "-h")]
        check(all(o[0] == 0 for o in outs), f"help {cmd}, {cmd} --help, {cmd} -h: exit 0")
        text = outs[0][1]
        check(text.startswith("usage: gsbump " + cmd) and all(o[1] == text for o in outs),
              f"{cmd}: the three print the same usage")
        check_width(text, f"help {cmd}")
        options = re.findall(r"^  --([a-z-]+)", text, re.M)
        check(cmd == "help" or options, f"help {cmd} lists its options: {options}")
        rc, out, err = run(cmd, "--no-such-option")
        check(rc == 2 and "'--no-such-option'" in err and err.count("\n") == 1 and not out,
              f"{cmd} --no-such-option: exit {rc}, one line naming it: {err.strip()!r}")
        rc, out, err = run(cmd, "-q")
        check(rc == 2 and "'-q'" in err and not out, f"{cmd} -q: exit {rc}, naming it: {err.strip()!r}")
        if cmd not in ("help", "scenes"):  # an option of another command is named as not applying
            rc, _, err = run(cmd, "--quick" if cmd != "bench" else "--json")
            check(rc == 2 and "does not apply to" in err, f"{cmd}: another command's option: {err.strip()!r}")
    rc, out, _ = run("--help")
    check(rc == 0 and "--fault NAME" in out, "gsbump --help: the overview and the main job's options")
    rc, _, err = run("help", "paint")
    check(rc == 2 and "unknown command 'paint'" in err, f"help paint: {err.strip()!r}")


OBJ = """v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
"""


def json_(tmp):
    stem = 'a "quoted" back\\slash\ttab\x01ctl\x7f é ü 漢'
    path = os.path.join(tmp, stem + ".obj")
    with open(path, "w") as f:
        f.write(OBJ)
    rc, out, err = run("compare", "--mesh", path, "--backend", "osmesa", "--size", "32x32", "--json",
                       "--out-dir", os.path.join(tmp, "cmp"))
    check(rc == 0, f"compare --mesh AWKWARD --json: exit {rc} {err.strip()!r}")
    try:
        d = json.loads(out)
    except ValueError as e:
        check(False, f"the JSON parses: {e}: {out[:200]!r}")
        return
    check(d.get("scene") == stem, f"the scene name round-trips: {d.get('scene')!r}")
    check(d["pass"] is True and {c["name"] for c in d["checks"]} >= {"frames:gs", "pixels:gs:cpu"}, "the JSON carries the checks")
    rc, out, _ = run("compare", "--mesh", path, "--backend", "osmesa", "--size", "32x32", "--out-dir", os.path.join(tmp, "cmp"))
    check(rc == 0 and out.startswith("PASS") and len(out.splitlines()[1].split("\t")) == 1, "the text report prints the name on one line")
    check_width(out, "compare --mesh AWKWARD")
    rc, out, _ = run("compare", "--scene", "all", "--backend", "osmesa", "--size", "32x32", "--json",
                     "--out-dir", os.path.join(tmp, "all"))
    d = json.loads(out)
    check(rc == 0 and d["pass"] is True and len(d["runs"]) == len(run("scenes")[1].splitlines()), "compare --scene all --json: runs")
    rc, out, _ = run("stability", "--backend", "osmesa", "--mesh", path, "--json")
    d = json.loads(out)
    check(rc == 0 and any(r["case"] == "mesh:" + stem + ".obj" for r in d["rows"]), "stability --mesh AWKWARD --json round-trips")


with tempfile.TemporaryDirectory() as tmp:
    {"report": report, "help": help_, "json": json_}[GROUP](tmp)
print(f"{len(failures)} failures" if failures else f"all {GROUP} checks passed")
sys.exit(1 if failures else 0)
