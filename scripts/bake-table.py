#!/usr/bin/env python3
"""The table of docs/results.md, "Baking": every bake pair (make_bake_pairs) baked for gs,
cpu-smooth and mikktspace at 256x256 and checked (`gsbump bake --check`); for each bake, the
rmse against the ideal picture of every runtime method drawing it, and of the flat map, as
Markdown. Python 3 standard library only.

    scripts/bake-table.py GSBUMP MAKE_BAKE_PAIRS
"""
import os, re, subprocess, sys, tempfile

PAIRS = ["torus", "sphere", "mirrored", "cube"]
BAKED = ["gs", "cpu-smooth", "mikktspace"]
SHOWN = ["gs", "cpu-smooth", "mikktspace", "gs-kilgard", "up", "derivative", "no map"]
ROW = re.compile(r"^\s+(\S+(?: map)?)\s+([0-9.]+)\s+([0-9.]+)")


def main():
    gsbump, make_pairs = sys.argv[1:3]
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([make_pairs, work], check=True)
        print("| pair | baked for | verdict | " + " | ".join("drawn: " + m for m in SHOWN) + " | matched, against HIGH drawn |")
        print("|" + "---|" * (len(SHOWN) + 4))
        for pair in PAIRS:
            for b in BAKED:
                p = subprocess.run([gsbump, "bake", "--high", os.path.join(work, pair + "_high.obj"), "--low",
                                    os.path.join(work, pair + "_low.obj"), "--method", b, "--out", os.path.join(work, "m.png"),
                                    "--size", "256x256", "--check", "--quiet"], capture_output=True, text=True)
                rows = {}
                for line in p.stdout.splitlines():
                    m = ROW.match(line)
                    if m:
                        rows[m.group(1)] = (float(m.group(2)), float(m.group(3)))
                best = min(rows[m][0] for m in SHOWN if m != "no map")
                cells = [("**%.5f**" if rows[m][0] == best else "%.5f") % rows[m][0] for m in SHOWN]
                print("| %s | %s | %s | %s | %.4f |" % (pair, b, p.stdout.split(":")[0], " | ".join(cells), rows[b][1]))


main()
