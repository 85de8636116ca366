#!/usr/bin/env python3
"""Medians, their 95% intervals and the ratio of two Google Benchmark rows, with an interval.

Usage: ratio_ci.py A_NAME B_NAME [--counter C] FILE.json...

Every repetition of the rows named A_NAME and B_NAME (run_name, e.g.
BM_MikkTangents/1000000) in the files is pooled per name (the files are what
gsbump_benchmarks writes with --benchmark_out=FILE.json --benchmark_out_format=json,
without --benchmark_report_aggregates_only). Prints per row the median and the sign-test
95% interval of median_ci.py, and the ratio B/A of the medians with a 95%
percentile-bootstrap interval (10,000 resamples of each row's repetitions, seed 1).

Two builds: ratio_ci.py A_NAME B_NAME --a FILES... --b FILES... takes A_NAME from the
--a files and B_NAME from the --b files (the names may then be the same).
"""
import json
import random
import sys

from median_ci import interval


def values(files, name, counter):
    out = []
    for path in files:
        with open(path) as f:
            data = json.load(f)
        for b in data.get("benchmarks", []):
            if b.get("run_type") == "iteration" and b.get("run_name") == name and counter in b:
                out.append(float(b[counter]))
    return out


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    a_name, b_name = argv[1], argv[2]
    counter = "ns_per_tri"
    rest = argv[3:]
    if rest[:1] == ["--counter"]:
        counter, rest = rest[1], rest[2:]
    if "--a" in rest and "--b" in rest:
        ia, ib = rest.index("--a"), rest.index("--b")
        a_files = rest[ia + 1 : ib] if ia < ib else rest[ia + 1 :]
        b_files = rest[ib + 1 :] if ia < ib else rest[ib + 1 : ia]
    else:
        a_files = b_files = rest
    a, b = values(a_files, a_name, counter), values(b_files, b_name, counter)
    if not a or not b:
        print(f"ratio_ci.py: no repetitions of {a_name if not a else b_name} with counter {counter}", file=sys.stderr)
        return 2
    for label, name, xs in (("A", a_name, a), ("B", b_name, b)):
        m, lo, hi, cov = interval(xs)
        print(f"{label} {name:48} n {len(xs):3d}  median {m:9.3f}  95% [{lo:9.3f}, {hi:9.3f}] (coverage {cov:.3f})")
    rng = random.Random(1)
    ratios = sorted(median(rng.choices(b, k=len(b))) / median(rng.choices(a, k=len(a))) for _ in range(10000))
    print(f"ratio B/A {median(b) / median(a):.4f}  95% bootstrap [{ratios[249]:.4f}, {ratios[9749]:.4f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
