#!/usr/bin/env python3
"""`gsbump bake --check` on the pairs gsbump makes (tests/bake/bake_pairs.h).
Python 3 standard library only.

    bake_roundtrip.py GSBUMP MAKE_BAKE_PAIRS GROUP

GROUP matched: every pair baked for gs, cpu-smooth and mikktspace at 256x256, each checked
(texture round trip and images through every method): each must exit 0 with PASS first. In
the check's table (rmse against the ideal picture), the method baked for must draw its own
map no worse than another method whose frames are further apart than an 8-bit map can tell
(2 sqrt(3) code steps rms), and better by at least 1% than one whose frames are 10 code steps
or more from its own; across the bakes, each runtime method must draw the map baked for it by
the same rule against the maps baked for the other two. (cpu-smooth and mikktspace are 1.1 to
4.7 code steps apart on these pairs: on the torus, the mirrored torus and the cube no 8-bit map
tells them apart, and the test does not ask it to.)
GROUP faults: the gs and mikktspace bakes of the torus written in the other handedness, and
the mikktspace bake of the torus renormalised per texel: each must exit 1 with FAIL first.
"""
import os, re, subprocess, sys, tempfile

PAIRS = ["torus", "sphere", "mirrored", "cube"]
METHODS = ["gs", "cpu-smooth", "mikktspace"]
ROW = re.compile(r"^\s+(\S+)\s+([0-9.]+)\s+([0-9.]+)\s+frames ([0-9.]+) rms")
STEP = 1 / 255.0
TOLD_APART = 2 * 3 ** 0.5 * STEP  # as gsbump bake --check: two encodings of one map differ by up to this

failures = []


def fail(msg):
    print("FAIL:", msg)
    failures.append(msg)


def beats(pair, what, a, ra, b, rb, apart):
    """a (matched) must be no worse than b; by 1% where their frames are 10 code steps apart.
    No claim where the map cannot tell the frames apart (TOLD_APART)."""
    if apart < TOLD_APART:
        print("   %s %s: %s and %s not told apart by the map (frames %.4f rms apart): %.7f, %.7f" % (pair, what, a, b, apart, ra, rb))
    elif ra > rb:
        fail("%s %s: %s at rmse %.7f, %s at %.7f" % (pair, what, a, ra, b, rb))
    elif apart >= 10 * STEP and not ra < 0.99 * rb:
        fail("%s %s: %s at rmse %.7f is not 1%% below %s at %.7f (frames %.4f rms apart)" % (pair, what, a, ra, b, rb, apart))


def bake(gsbump, work, pair, method, extra=()):
    out = os.path.join(work, "%s_%s%s.png" % (pair, method, "_".join(extra).replace("-", "")))
    cmd = [gsbump, "bake", "--high", os.path.join(work, pair + "_high.obj"), "--low", os.path.join(work, pair + "_low.obj"),
           "--method", method, "--out", out, "--size", "256x256", "--check", "--quiet"] + list(extra)
    p = subprocess.run(cmd, capture_output=True, text=True)
    rows = {}
    for line in p.stdout.splitlines():
        m = ROW.match(line)
        if m:
            rows[m.group(1)] = (float(m.group(2)), float(m.group(4)))
    return p, rows


def main():
    gsbump, make_pairs, group = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([make_pairs, work], check=True)
        if group == "matched":
            table = {}
            for pair in PAIRS:
                for method in METHODS:
                    p, rows = bake(gsbump, work, pair, method)
                    first = p.stdout.splitlines()[0] if p.stdout else ""
                    if p.returncode != 0 or not first.startswith("PASS"):
                        fail("%s baked for %s: exit %d, %s %s" % (pair, method, p.returncode, first, p.stderr.strip()[-300:]))
                        continue
                    if "hit nothing" not in p.stdout or "covered again" not in p.stdout:
                        fail("%s baked for %s: the report does not count misses and overlaps" % (pair, method))
                    table[(pair, method)] = rows
                    print("ok: %s baked for %s: PASS, %s" % (pair, method, ", ".join("%s %.7f" % (m, rows[m][0]) for m in METHODS)))
                    for other in METHODS:
                        if other != method:
                            beats(pair, "baked for %s" % method, method, rows[method][0], other, rows[other][0], rows[other][1])
                # The other way round: drawn through `method`, its own bake against the others' bakes.
                for method in METHODS:
                    if all((pair, b) in table for b in METHODS):
                        for b in METHODS:
                            if b != method:
                                beats(pair, "drawn through %s" % method, "its own bake", table[(pair, method)][method][0],
                                      "the %s bake" % b, table[(pair, b)][method][0], table[(pair, method)][b][1])
        elif group == "faults":
            for pair, method, fault in (("torus", "gs", "flip-handedness"), ("torus", "mikktspace", "flip-handedness"),
                                        ("torus", "mikktspace", "renormalized"), ("mirrored", "cpu-smooth", "flip-handedness")):
                p, _ = bake(gsbump, work, pair, method, ["--fault", fault])
                first = p.stdout.splitlines()[0] if p.stdout else ""
                if p.returncode != 1 or not first.startswith("FAIL"):
                    fail("%s baked for %s with --fault %s: exit %d, %s %s" % (pair, method, fault, p.returncode, first, p.stderr.strip()[-300:]))
                else:
                    print("ok: %s baked for %s with --fault %s caught: %s" % (pair, method, fault, first[:160]))
        else:
            sys.exit("unknown group " + group)
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("all ok")


main()
