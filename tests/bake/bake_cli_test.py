#!/usr/bin/env python3
"""`gsbump bake` on bad input and on what it must count. Python 3 standard library only.

    bake_cli_test.py GSBUMP MAKE_BAKE_PAIRS

Every bad input is exit 2 with one 'gsbump: error:' line naming what was wrong, and leaves
an existing --out file as it was. A layout used twice is reported as overlapping texels,
rays that reach nothing as misses (never as hits); --16bit writes a 16-bit PNG that --check
reads back and passes.
"""
import os, re, struct, subprocess, sys, tempfile

failures = []


def fail(msg):
    print("FAIL:", msg)
    failures.append(msg)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def main():
    gsbump, make_pairs = sys.argv[1:3]
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([make_pairs, work], check=True)
        low, high = os.path.join(work, "torus_low.obj"), os.path.join(work, "torus_high.obj")
        out = os.path.join(work, "map.png")
        base = ["bake", "--high", high, "--low", low, "--method", "gs", "--out", out, "--size", "64x64", "--quiet"]
        # A LOW without texcoords: the torus with its vt and f's texcoord indices removed.
        notex = os.path.join(work, "notex.obj")
        with open(low) as f, open(notex, "w") as g:
            for line in f:
                if line.startswith("vt "):
                    continue
                if line.startswith("f "):
                    line = "f " + " ".join(c.split("/")[0] + "//" + c.split("/")[2] for c in line.split()[1:]) + "\n"
                g.write(line)
        nan = os.path.join(work, "nan.obj")
        with open(high) as f:
            lines = f.read().split("\n")
        for i, l in enumerate(lines):
            if l.startswith("v "):
                parts = l.split()
                lines[i] = "v 1e999 %s %s" % (parts[2], parts[3])  # parses as inf
                break
        with open(nan, "w") as g:
            g.write("\n".join(lines))
        cases = [
            ("no options", ["bake"], "needs --high"),
            ("unknown method", base[:5] + ["--method", "lengyel"] + base[7:], "unknown method 'lengyel'"),
            ("derivative", base[:5] + ["--method", "derivative"] + base[7:], "derivative builds its frame per pixel"),
            ("analytic off the torus", base[:5] + ["--method", "analytic"] + base[7:], "analytic"),
            ("low without texcoords", ["bake", "--high", high, "--low", notex, "--method", "gs", "--out", out], "no-texcoords"),
            ("missing high", ["bake", "--high", os.path.join(work, "none.obj"), "--low", low, "--method", "gs", "--out", out], "none.obj"),
            ("inf in high", ["bake", "--high", nan, "--low", low, "--method", "gs", "--out", out], "non-finite"),
            ("size 0x64", base[:-3] + ["--size", "0x64"], "--size"),
            ("size too large", base[:-3] + ["--size", "9000x9000"], "--size"),
            ("negative distance", base + ["--max-distance", "-1"], "--max-distance"),
            ("NaN distance", base + ["--max-distance", "nan"], "--max-distance"),
            ("infinite distance", base + ["--max-distance", "inf"], "--max-distance"),
            ("dilate not a number", base + ["--dilate", "x"], "--dilate"),
            ("dilate too large", base + ["--dilate", "5000"], "--dilate"),
            ("zero threads", base + ["--threads", "0"], "--threads"),
            ("unknown fault", base + ["--fault", "typo"], "--fault"),
            ("out in no folder", base[:8] + [os.path.join(work, "no", "such", "map.png")] + base[9:], "--out"),
            ("out to stdout", base[:8] + ["-"] + base[9:], "--out"),
        ]
        for name, args, needle in cases:
            with open(out, "wb") as f:
                f.write(b"sentinel")
            p = run([gsbump] + args)
            errors = [l for l in p.stderr.splitlines() if l.startswith("gsbump: error:")]
            if p.returncode != 2 or len(errors) != 1 or needle not in errors[0]:
                fail("%s: exit %d, errors %r, stderr %r" % (name, p.returncode, errors, p.stderr[-300:]))
            elif open(out, "rb").read() != b"sentinel":
                fail("%s: the existing --out file was changed" % name)
            else:
                print("ok: %s: exit 2, %s" % (name, errors[0][:120]))
        os.remove(out)

        # Overlaps: the layout twice (a copy of the torus lifted by 3 units).
        twice = os.path.join(work, "twice.obj")
        with open(low) as f:
            src = f.read().split("\n")
        verts = [l for l in src if l.startswith("v ")]
        n = len(verts)
        extra = []
        for l in src:
            if l.startswith("v "):
                x, y, z = map(float, l.split()[1:4])
                extra.append("v %r %r %r" % (x, y + 3.0, z))
            elif l.startswith("f "):
                extra.append("f " + " ".join("/".join(str(int(i) + n) for i in c.split("/")) for c in l.split()[1:]))
            elif l.startswith("vt ") or l.startswith("vn "):
                extra.append(l)
        # vt and vn are appended again, so their indices shift by n too (one per vertex in these files).
        with open(twice, "w") as g:
            g.write("\n".join(src + extra) + "\n")
        p = run([gsbump, "bake", "--high", high, "--low", twice, "--method", "gs", "--out", out, "--size", "64x64", "--quiet"])
        m = re.search(r"\((\d+) covered again", p.stdout)
        if p.returncode != 0 or not m or int(m.group(1)) != 64 * 64:
            fail("a layout used twice: exit %d, %s" % (p.returncode, p.stdout[:400]))
        else:
            print("ok: a layout used twice: %s texels covered again" % m.group(1))
        miss = re.compile(r"(\d+) hit nothing within")
        hits = re.compile(r"rays: (\d+) hit")
        p = run([gsbump, "bake", "--high", high, "--low", low, "--method", "gs", "--out", out, "--size", "64x64", "--quiet",
                 "--max-distance", "0.001"])
        mm, hh = miss.search(p.stdout), hits.search(p.stdout)
        if p.returncode != 0 or not mm or not hh or int(mm.group(1)) == 0 or int(mm.group(1)) + int(hh.group(1)) != 64 * 64:
            fail("rays within 0.001: exit %d, %s" % (p.returncode, p.stdout[:400]))
        else:
            print("ok: rays within 0.001: %s hit, %s hit nothing" % (hh.group(1), mm.group(1)))

        # 16 bits: the file says so, and the check reads it back and passes.
        p = run([gsbump, "bake", "--high", high, "--low", low, "--method", "gs", "--out", out, "--size", "128x128", "--quiet",
                 "--16bit", "--check", "--check-size", "128x128"])
        with open(out, "rb") as f:
            head = f.read(33)
        depth = head[24] if len(head) == 33 else -1
        if p.returncode != 0 or not p.stdout.startswith("PASS") or depth != 16 or "16-bit budget" not in p.stdout:
            fail("--16bit: exit %d, depth %d, %s" % (p.returncode, depth, p.stdout[:300]))
        else:
            print("ok: --16bit: a 16-bit PNG, %s" % p.stdout.splitlines()[0][:140])
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("all ok")


main()
