#!/usr/bin/env python3
"""The speed figures of `gsbump bake` (docs/results.md, "Baking"): a 1024x1024 map of the
torus pair's 102,400-triangle high mesh (make_bake_pairs DIR --dense) onto its 576-triangle
low mesh, for gs, on 1 thread and on every core, the runs interleaved. Prints, per setting,
the median and a 95% distribution-free interval (order statistics) of the whole run's wall
time, the ray pass's rays per second and the peak resident memory, and the ratio of the two
settings' ray rates. Python 3 standard library only.

    scripts/bake-speed.py GSBUMP MAKE_BAKE_PAIRS [RUNS]     (default 9 runs per setting)
"""
import math, os, re, subprocess, sys, tempfile, time

TIME = re.compile(r"time: BVH ([0-9.]+) s, (\d+) rays in ([0-9.]+) s on (\d+) threads: ([0-9.e+]+) rays/s")


def interval(xs):
    """Median and the widest order-statistic interval with coverage >= 95%."""
    xs = sorted(xs)
    n = len(xs)
    med = (xs[(n - 1) // 2] + xs[n // 2]) / 2
    cdf, j = 0.0, 0
    for k in range(n + 1):
        p = math.comb(n, k) / 2 ** n
        if cdf + p > 0.025:
            break
        cdf += p
        j = k + 1
    lo, hi = (xs[j - 1], xs[n - j]) if j >= 1 else (xs[0], xs[-1])
    return med, lo, hi


def run(cmd):
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - start
    if status != 0:
        sys.exit("bake failed: %s" % " ".join(cmd))
    m = TIME.search(out)
    return wall, float(m.group(5)), usage.ru_maxrss / 1024.0, float(m.group(1)), float(m.group(3))


def main():
    gsbump, make_pairs = sys.argv[1:3]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 9
    cores = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as work:
        subprocess.run([make_pairs, work, "--dense"], check=True)
        base = [gsbump, "bake", "--high", os.path.join(work, "dense_high.obj"), "--low", os.path.join(work, "torus_low.obj"),
                "--method", "gs", "--size", "1024x1024", "--quiet"]
        results = {1: [], cores: []}
        for _ in range(runs):
            for t in results:
                results[t].append(run(base + ["--threads", str(t), "--out", os.path.join(work, "map%d.png" % t)]))
    print("gsbump bake, 1024x1024, 102400-triangle high mesh onto 576 triangles, gs; %d runs per setting, interleaved" % runs)
    for t, rs in results.items():
        wall, rate, rss = (interval([r[k] for r in rs]) for k in range(3))
        bvh, rays = interval([r[3] for r in rs]), interval([r[4] for r in rs])
        print("threads %d: wall %.2f s [%.2f, %.2f]; BVH %.3f s; ray pass %.3f s [%.3f, %.3f]; %.3g rays/s [%.3g, %.3g]; peak RSS %.0f MiB [%.0f, %.0f]"
              % (t, *wall, bvh[0], *rays, *rate, *rss))
    if cores > 1:
        ratios = [b[1] / a[1] for a, b in zip(results[1], results[cores])]
        print("rays/s on %d threads over 1 thread: %.2f [%.2f, %.2f]" % (cores, *interval(ratios)))


main()
