#!/usr/bin/env python3
"""The motion fixtures through the Khronos glTF-Validator. Python 3 standard library only.

    fixtures_validate.py MAKE_MOTION_FIXTURES [NODE]

Runs make_motion_fixtures into a temporary folder, then tests/export/validate.mjs (npm
gltf-validator, pinned in tests/package.json; `bash scripts/bootstrap.sh test` installs
it) on every file it wrote. Passes when each expected file is there and has no error and
no warning, except the warnings ALLOWED names for it; infos and hints are printed, not
failed.
"""
import os, re, shutil, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATE = os.path.join(HERE, "..", "export", "validate.mjs")
EXPECTED = ["tube.gltf", "tube.glb", "mirrored.gltf", "morph_tangents.gltf", "morph_no_tangents.gltf"]
# morph_no_tangents.gltf has a normal map and, on purpose, no TANGENT (the tangents are
# derived from the morphed geometry): glTF-Validator warns that the tangent space must then
# be generated at runtime. No other warning is accepted.
ALLOWED = {"morph_no_tangents.gltf": {"MESH_PRIMITIVE_GENERATED_TANGENT_SPACE"}}

SUMMARY = re.compile(r"^validate: (.*): (\d+) errors, (\d+) warnings, (\d+) infos, (\d+) hints$")
ISSUE = re.compile(r"^  (error|warning|info|hint) (\S+) ")


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__)
        return 2
    tool = os.path.abspath(sys.argv[1])
    node = sys.argv[2] if len(sys.argv) == 3 else (shutil.which("node") or "/usr/bin/node")
    if not os.path.isdir(os.path.join(HERE, "..", "node_modules", "gltf-validator")):
        print("FAIL: tests/node_modules/gltf-validator is missing: run `bash scripts/bootstrap.sh test` "
              "(or `npm ci --prefix tests`) to install the pinned glTF-Validator")
        return 1
    failures = []
    with tempfile.TemporaryDirectory(prefix="gsbump-motion-") as work:
        p = subprocess.run([tool, work], capture_output=True, text=True)
        if p.returncode != 0:
            print("FAIL: make_motion_fixtures exit %d: %s%s" % (p.returncode, p.stdout, p.stderr))
            return 1
        files = [os.path.join(work, f) for f in EXPECTED]
        for f in files:
            if not os.path.isfile(f):
                failures.append("%s was not written" % os.path.basename(f))
        files = [f for f in files if os.path.isfile(f)]
        p = subprocess.run([node, VALIDATE] + files, capture_output=True, text=True)
        print(p.stdout, end="")
        if p.stderr:
            print(p.stderr, end="")
        seen, current, codes = {}, None, {}
        for line in p.stdout.splitlines():
            m = SUMMARY.match(line)
            if m:
                current = os.path.basename(m.group(1))
                seen[current] = tuple(int(x) for x in m.group(2, 3, 4, 5))
                codes[current] = []
                continue
            m = ISSUE.match(line)
            if m and current:
                codes[current].append((m.group(1), m.group(2)))
        for f in files:
            name = os.path.basename(f)
            if name not in seen:
                failures.append("%s: the validator gave no report" % name)
                continue
            errors, warnings, infos, hints = seen[name]
            if errors:
                failures.append("%s: %d errors" % (name, errors))
            unexpected = [c for s, c in codes[name] if s == "warning" and c not in ALLOWED.get(name, set())]
            if unexpected:
                failures.append("%s: warnings %s" % (name, ", ".join(sorted(set(unexpected)))))
            if warnings != sum(1 for s, _ in codes[name] if s == "warning"):
                failures.append("%s: %d warnings counted, %d listed" % (name, warnings, sum(1 for s, _ in codes[name] if s == "warning")))
        if p.returncode not in (0, 1):
            failures.append("validate.mjs exit %d" % p.returncode)
    for f in failures:
        print("FAIL:", f)
    if failures:
        return 1
    print("ok: %d motion fixtures validate (no errors; no warnings but the allowed ones)" % len(files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
