#!/usr/bin/env python3
"""Median and a distribution-free 95% confidence interval of a Google Benchmark counter.

Usage: median_ci.py RESULTS.json [COUNTER]   (COUNTER defaults to ns_per_tri)

RESULTS.json is what gsbump_benchmarks writes with --benchmark_repetitions=N
--benchmark_out=RESULTS.json --benchmark_out_format=json (without
--benchmark_report_aggregates_only, so that every repetition is there). Per benchmark,
the N repetitions' values are sorted; the interval is [x_(j), x_(N+1-j)] for the largest
j with P(Bin(N, 1/2) < j) <= 2.5%, i.e. the order statistics whose coverage of the true
median is at least 95% whatever the distribution (the sign-test interval). N < 6 gives
no such j; the interval is then the whole range and its coverage is printed.
"""
import json
import math
import sys


def binom_cdf(k, n):
    """P(Bin(n, 1/2) <= k)."""
    return sum(math.comb(n, i) for i in range(0, k + 1)) / 2.0**n


def interval(values):
    xs = sorted(values)
    n = len(xs)
    j = 0
    while j + 1 <= n // 2 and binom_cdf(j, n) <= 0.025:  # P(Bin < j + 1) <= 2.5%
        j += 1
    j = max(j, 1)
    coverage = 1.0 - 2.0 * binom_cdf(j - 1, n)
    m = xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])
    return m, xs[j - 1], xs[n - j], coverage


def main():
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    counter = sys.argv[2] if len(sys.argv) > 2 else "ns_per_tri"
    try:
        with open(sys.argv[1]) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        print(f"median_ci.py: cannot read {sys.argv[1]}: {e}", file=sys.stderr)
        return 2
    runs = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "iteration" and counter in b:
            runs.setdefault(b["run_name"], []).append(float(b[counter]))
    if not runs:
        print(f"median_ci.py: no repetitions with counter {counter} in {sys.argv[1]}", file=sys.stderr)
        return 2
    ctx = data.get("context", {})
    print(f"{ctx.get('date', '')}  load average {ctx.get('load_avg', '')}  counter {counter}")
    print(f"{'benchmark':56} {'n':>3} {'median':>9} {'95% low':>9} {'95% high':>9} {'coverage':>8}")
    for name, values in runs.items():
        m, lo, hi, cov = interval(values)
        print(f"{name:56} {len(values):3d} {m:9.2f} {lo:9.2f} {hi:9.2f} {cov:8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
