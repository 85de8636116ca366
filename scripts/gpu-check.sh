#!/usr/bin/env bash
# gsbump on a real GPU driver, in one run (docs/results.md, "On a GPU").
#
#   bash scripts/gpu-check.sh OUTDIR           a machine with a GPU and its EGL driver (NVIDIA)
#   bash scripts/gpu-check.sh OUTDIR --quick   llvmpipe, small sizes: the smoke test CI runs
#   ... --fault NAME                            compare builds the gs path with a known bug
#                                               (gsbump compare --fault): the run must fail
#
# Builds gsbump (Release), prints the GL renderer, runs `gsbump compare --scene all
# --backend egl` (every check must pass) and the bench's headline cases (`gsbump bench
# --headline`: gs against cpu and against the fastest precomputed path, geometry- and
# fragment-bound, each a median with its 95% interval), and writes everything to OUTDIR:
#   renderer.txt  GL_VENDOR / GL_RENDERER / GL_VERSION and the EGL context
#   compare.txt   compare's report (compare/: its images), exit status in summary.txt
#   bench.txt     the bench's tables (bench/: bench.csv, ratios.csv, the plots)
#   summary.txt   date, commit, renderer, load average, each step's verdict, the headline ratios
# Exit 0 only when every step passed; 1 when a check failed; 2 on bad arguments.
#
# Needs only the repository and the Debian packages of scripts/bootstrap.sh (`deps` mode
# installs them; nothing here uses the network). The build directory is
# $GSBUMP_BUILD_DIR (default build-gpu-check): an existing one is reused as configured
# (CI passes the test build), a new one is configured without tests, benchmarks or demo.
# Without --quick the renderer must not be a software rasterizer (llvmpipe, softpipe,
# swrast): the figures are meant to be a GPU's.
set -uo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: scripts/gpu-check.sh OUTDIR [--quick] [--fault NAME]" >&2; exit 2; }
[ $# -ge 1 ] || usage
out="$1"; shift
case "$out" in -*|"") usage ;; esac
quick=0
fault=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --fault) [ $# -ge 2 ] || usage; fault=(--fault "$2"); shift 2 ;;
    *) usage ;;
  esac
done
mkdir -p "$out" || { echo "gpu-check: cannot create '$out'" >&2; exit 2; }
out="$(cd "$out" && pwd)"

build="${GSBUMP_BUILD_DIR:-build-gpu-check}"
if [ -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > "$out/build.log" 2>&1
else
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGSBUMP_BUILD_TESTS=OFF -DGSBUMP_BUILD_BENCHMARKS=OFF \
    -DGSBUMP_BUILD_DEMO=OFF > "$out/build.log" 2>&1
fi && cmake --build "$build" -j"$(nproc)" --target gsbump >> "$out/build.log" 2>&1 ||
  { tail -n 30 "$out/build.log"; echo "gpu-check: FAIL: the Release build (log: $out/build.log)" >&2; exit 1; }
bin="$build/gsbump"

if [ $quick = 1 ]; then
  # llvmpipe even where a GPU driver is installed: Mesa's EGL vendor only, software rendering.
  mesa_vendor=/usr/share/glvnd/egl_vendor.d/50_mesa.json
  [ -f "$mesa_vendor" ] && export __EGL_VENDOR_LIBRARY_FILENAMES="$mesa_vendor"
  export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
  compare_size=(--size 128x128)
  bench_args=(--quick --headline)
else
  compare_size=()
  bench_args=(--headline)
fi

failures=0
summary="$out/summary.txt"
{
  echo "gsbump gpu-check $([ $quick = 1 ] && echo '--quick (llvmpipe smoke test)' || echo '(GPU)')"
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD 2>/dev/null || echo ' (with local changes)')"
  echo "host: $(uname -srm), $(nproc) cores"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)"
} > "$summary"

# 1. compare: every scene through every path on EGL; --verbose logs the GL strings to stderr.
"$bin" compare --scene all --backend egl --verbose "${compare_size[@]}" "${fault[@]}" --out-dir "$out/compare" > "$out/compare.txt" 2> "$out/compare.stderr"
compare_rc=$?
grep -E '^gsbump: |^  GL_' "$out/compare.stderr" > "$out/renderer.txt"
renderer="$(sed -n 's/^  GL_RENDERER *//p' "$out/renderer.txt" | head -n 1)"
echo "GL renderer: ${renderer:-unknown}"
cat "$out/renderer.txt"
echo "GL renderer: ${renderer:-unknown}" >> "$summary"
if [ -z "$renderer" ]; then
  echo "gpu-check: FAIL: no GL context (compare exit $compare_rc):" >&2
  tail -n 5 "$out/compare.stderr" >&2
  echo "compare: FAIL (no GL context, exit $compare_rc)" >> "$summary"
  cat "$summary"
  exit 1
fi
if [ $quick = 0 ] && echo "$renderer" | grep -qiE 'llvmpipe|softpipe|swrast'; then
  echo "gpu-check: FAIL: the renderer is a software rasterizer ($renderer), not a GPU driver; --quick is the llvmpipe smoke test" >&2
  echo "renderer: FAIL (software rasterizer without --quick)" >> "$summary"
  failures=$((failures + 1))
fi
if [ "$compare_rc" = 0 ]; then
  echo "compare --scene all --backend egl: pass" | tee -a "$summary"
else
  echo "compare --scene all --backend egl: FAIL (exit $compare_rc; report: $out/compare.txt)" | tee -a "$summary"
  grep -E 'FAIL' "$out/compare.txt" | head -n 20
  failures=$((failures + 1))
fi

# 2. The headline bench ratios with their intervals.
"$bin" bench "${bench_args[@]}" --quiet --out-dir "$out/bench" > "$out/bench.txt" 2> "$out/bench.stderr"
bench_rc=$?
if [ "$bench_rc" != 0 ]; then
  echo "bench ${bench_args[*]}: FAIL (exit $bench_rc)" | tee -a "$summary"
  tail -n 5 "$out/bench.stderr"
  failures=$((failures + 1))
elif ! python3 - "$out/bench/ratios.csv" >> "$summary" <<'PY'; then
# The headline rows: gs against its same-picture path and against the fastest precomputed
# one, in both headline cases, each a finite median inside a bounded interval.
import csv, math, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["headline"] and r["a"] == "gs" and r["role"] != "gs-reference"]
print("headline ratios (median over rounds, 95% interval):")
ok = True
for r in rows:
    v = [float(r[k]) if r[k] else math.nan for k in ("ratio", "ci_low", "ci_high")]
    good = all(map(math.isfinite, v)) and v[1] <= v[0] <= v[2]
    ok &= good
    print(f"  {r['headline']:15} {r['case']:24} gs/{r['b']:11} {v[0]:.3f}x [{v[1]:.3f}, {v[2]:.3f}] "
          f"{r['rounds']} rounds, load {r['load1_start']}{'' if good else '  FAIL: no bounded interval'}")
cases = {(r["headline"], r["role"]) for r in rows}
want = {(h, role) for h in ("geometry-bound", "fragment-bound") for role in ("same-picture", "fastest-precomputed")}
if cases != want:
    print("  FAIL: headline rows missing:", sorted(want - cases))
    ok = False
sys.exit(0 if ok else 1)
PY
  echo "bench ${bench_args[*]}: FAIL (headline ratios incomplete; $out/bench/ratios.csv)" | tee -a "$summary"
  failures=$((failures + 1))
else
  echo "bench ${bench_args[*]}: pass" >> "$summary"
fi
grep -E '^rounds added|^load average' "$out/bench.txt" >> "$summary"

echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)" >> "$summary"
[ $failures = 0 ] && echo "gpu-check: pass" >> "$summary" || echo "gpu-check: FAIL ($failures step(s))" >> "$summary"
cat "$summary"
[ $failures = 0 ]
