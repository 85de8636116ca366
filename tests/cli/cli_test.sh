#!/usr/bin/env bash
# Exit codes, one-line error messages and no partial output files.
#   cli_test.sh GSBUMP GROUP
set -u
bin="$1"; group="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0

# expect CODE "substring of stderr" args...
expect() {
  local code="$1" needle="$2"; shift 2
  local err; err=$("$bin" "$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != "$code" ]; then echo "FAIL: gsbump $* -> exit $rc, expected $code; stderr: $err"; failures=$((failures+1)); return; fi
  if ! grep -qF -- "$needle" <<<"$err"; then echo "FAIL: gsbump $* -> stderr lacks '$needle': $err"; failures=$((failures+1)); return; fi
  if [ "$code" != 0 ] && [ "$(grep -c . <<<"$err")" != 1 ]; then echo "FAIL: gsbump $* -> error is not one line: $err"; failures=$((failures+1)); return; fi
  echo "ok: gsbump $* -> $rc"
}

no_file() {
  if ls "$1"* >/dev/null 2>&1; then echo "FAIL: partial output left behind: $(ls "$1"*)"; failures=$((failures+1)); else echo "ok: no $1"; fi
}

R="render --scene brick-wall --path gs --size 32x32"
case "$group" in
  bad_arguments)
    expect 2 "unknown scene 'nope'" render --scene nope --path gs --out a.png
    expect 2 "unknown path 'warp'" render --scene torus --path warp --out a.png
    expect 2 "(known: gs, gs-kilgard, cpu, cpu-smooth, analytic, derivative, up, cpu-up, mikktspace, compute, mikk-carried)" render --scene torus --path warp --out a.png
    expect 2 "method 'up' has no naive formulation" render --scene torus --path up --formulation naive --out a.png
    expect 0 "" render --scene torus --path up --size 32x32 --out up.png
    expect 0 "" render --scene torus --path cpu-up --size 32x32 --out cpu-up.png
    expect 2 "--size: '0x0' must be positive" render --scene brick-wall --path gs --size 0x0 --out a.png
    expect 2 "exceeds the limit of 8192" render --scene brick-wall --path gs --size 100000x100000 --out a.png
    expect 2 "--size: 'big' is malformed" render --scene brick-wall --path gs --size big --out a.png
    expect 2 "--tess: '3' is malformed" render --scene torus --path gs --tess 3 --out a.png
    expect 2 "--tess: '0,4' must be positive" render --scene torus --path gs --tess 0,4 --out a.png
    expect 2 "--tess: 'a,b' is malformed" render --scene torus --path gs --tess a,b --out a.png
    expect 2 "exceeds the limit of 4096" render --scene torus --path gs --tess 5000,4 --out a.png
    expect 2 "unknown option '--frobnicate'" $R --frobnicate --out a.png
    expect 2 "unknown backend 'vulkan'" $R --backend vulkan --out a.png
    expect 2 "'analytic' needs an analytic frame" render --scene brick-wall --path analytic --out a.png
    expect 2 "--bump-strength: 'nan' is not a finite number" $R --bump-strength nan --out a.png
    expect 2 "--bump-strength: must be >= 0" $R --bump-strength -1 --out a.png
    expect 2 "--size given twice" $R --size 8x8 --out a.png
    expect 2 "render needs --scene, --path and --out" render --scene torus
    expect 2 "unknown command 'paint'" paint
    expect 2 "--size needs a value" render --scene brick-wall --size
    expect 2 "--out-dir does not apply to 'render'" $R --out a.png --out-dir x
    expect 2 "--formulation: unknown formulation 'sloppy'" $R --formulation sloppy --out a.png
    expect 2 "--scene does not apply to 'stability'" stability --scene torus
    expect 2 "--displace: 'nan' is not a finite number" $R --displace nan --out a.png
    expect 2 "--displace: 'inf' is not a finite number" $R --displace inf --out a.png
    expect 2 "--displace: 'x' is not a finite number" $R --displace x --out a.png
    expect 2 "scene 'instances' has no displaced variant" render --scene instances --path gs --displace 0.1 --out a.png
    expect 2 "--tess: '-4,4' must be positive" $R --displace 0.1 --tess -4,4 --out a.png
    expect 2 "more than the limit of 4194304" $R --displace 0.1 --tess 4096,4096 --out a.png
    expect 2 "more than the limit of 4194304" render --scene torus --path gs --displace 0.1 --tess 4096,1025 --out a.png
    expect 2 "--detail-bump needs --displace" $R --detail-bump --out a.png
    expect 2 "is not available on the displaced scene" render --scene torus --path analytic --displace 0.1 --out a.png
    expect 2 "--ci-budget: '-1' must be a number of seconds in 0..3600" bench --quick --ci-budget -1
    expect 2 "--headline: the headline cases are the torus's" bench --headline --mesh m.obj
    expect 2 "is not available on the displaced scene" render --scene brick-wall --path derivative --displace 0.1 --out a.png
    no_file a.png
    ;;
  bad_files)
    printf 'not a png at all' > corrupt.png
    printf '\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0' > truncated.png
    mkdir adir
    # Image inputs go through the io loader (io/image_decode.h): its catalogue's kinds.
    expect 2 "--normal-map: missing-file: image 'missing.png' does not exist" $R --normal-map missing.png --out a.png
    expect 2 "--normal-map: bad-magic: image 'corrupt.png' is neither PNG nor JPEG" $R --normal-map corrupt.png --out a.png
    expect 2 "--height-map: truncated: image 'truncated.png': PNG ends inside its IHDR header" $R --height-map truncated.png --out a.png
    expect 2 "--normal-map: not-a-file: image 'adir' is a directory" $R --normal-map adir --out a.png
    # A header claiming 20000x20000 (IHDR complete, no pixel data): refused from the header,
    # before anything is allocated, on every option and command that takes an image.
    printf '\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\x4e\x20\0\0\x4e\x20\x08\x06\0\0\0\0\0\0\0' > huge.png
    too_large="image 'huge.png' is 20000x20000; the limit is 16384 per side"
    for opt in normal-map height-map; do
      expect 2 "--$opt: image-too-large: $too_large" $R --$opt huge.png --out a.png
      expect 2 "--$opt: image-too-large: $too_large" compare --scene brick-wall --size 32x32 --$opt huge.png --out-dir cmp
      expect 2 "--$opt: image-too-large: $too_large" --size 32x32 --$opt huge.png --out-dir cmp
      if "$bin" demo --frames 0 2>&1 | grep -q "this build has no demo"; then
        expect 2 "this build has no demo" demo --$opt huge.png  # -DGSBUMP_BUILD_DEMO=OFF
      else
        expect 2 "--$opt: image-too-large: $too_large" demo --$opt huge.png --frames 1
      fi
    done
    ls cmp >/dev/null 2>&1 && { echo "FAIL: cmp was created before the image was read"; failures=$((failures+1)); }
    expect 2 "output directory 'nodir' does not exist" $R --out nodir/a.png
    expect 2 "output 'adir' is a directory" $R --out adir
    no_file a.png
    ls nodir >/dev/null 2>&1 && { echo "FAIL: nodir was created"; failures=$((failures+1)); }
    ;;
  no_context)
    # An EGL with no usable vendor: one clear error naming the backend, exit 3, no file.
    __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json expect 3 "backend egl" $R --backend egl --out a.png
    no_file a.png
    ;;
  outputs)
    expect 0 "" $R --out ok.png
    if [ "$(head -c 8 ok.png | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then echo "FAIL: ok.png is not a PNG"; failures=$((failures+1)); fi
    ls ok.png.tmp* >/dev/null 2>&1 && { echo "FAIL: temporary file left"; failures=$((failures+1)); }
    n=$("$bin" scenes | wc -l); [ "$n" = 5 ] || { echo "FAIL: scenes lists $n lines"; failures=$((failures+1)); }
    "$bin" compare --scene sheared --backend osmesa --size 64x64 --out-dir cmp --json > out.json; rc=$?
    [ "$rc" = 0 ] || { echo "FAIL: compare exit $rc"; failures=$((failures+1)); }
    /usr/bin/python3 - out.json <<'PY' || failures=$((failures+1))
import json, sys
d = json.load(open(sys.argv[1]))
assert d["scene"] == "sheared" and d["backend"] == "osmesa", d
pairs = {(p["a"], p["b"]): p for p in d["pairs"]}
for key in ("max_abs", "mean_abs", "pixels_over_budget", "tolerance", "verdict", "blind_share", "not_checked_pixels"):
    assert key in pairs[("gs", "cpu")], key
assert pairs[("gs", "cpu")]["pixels_over_budget"] == 0 and pairs[("gs", "cpu")]["verdict"] == "pass"
assert pairs[("gs-kilgard", "gs")]["pixels_over_budget"] > 0 and not pairs[("gs-kilgard", "gs")]["expect_equal"]
assert d["not_checked"] == [], d["not_checked"]
checks = {c["name"]: c for c in d["checks"]}
for name in ("frames:gs", "frames:gs-kilgard", "pixels:gs:cpu", "pixels:gs:reference", "pixels:gs-kilgard:reference"):
    assert checks[name]["pass"] is True, name
    assert 0 <= checks[name]["max_error_over_budget"] <= 1, name
assert checks["frames:gs"]["corners"] == 3 * 128, checks["frames:gs"]["corners"]
assert len(checks["frames:gs"]["worst_triangles"]) == 5
assert checks["frames:gs-kilgard"]["tangent"]["max_deg"] < 1e-3  # against its own convention
print("ok: compare --json is well-formed")
PY
    for f in gs.png cpu.png gs-kilgard.png diff-gs-vs-cpu.png diff-gs-kilgard-vs-gs.png heat-gs-cpu.png heat-gs-reference.png heat-gs-kilgard-reference.png; do
      [ -s "cmp/sheared-osmesa/$f" ] || { echo "FAIL: cmp/sheared-osmesa/$f missing"; failures=$((failures+1)); }
    done
    ;;
  stability)
    "$bin" stability --backend osmesa --json > st.json; rc=$?
    [ "$rc" = 0 ] || { echo "FAIL: stability exit $rc"; failures=$((failures+1)); }
    /usr/bin/python3 - st.json <<'PY' || failures=$((failures+1))
import json, sys
d = json.load(open(sys.argv[1]))
assert d["pass"] is True
robust = [r for r in d["rows"] if r["formulation"] == "robust" and r["verdict"] != "rejected"]
assert len(robust) > 30, len(robust)
for r in robust:
    assert r["verdict"] == "pass", r
    assert r["nan_frames_gs"] + r["nan_frames_cpu"] + r["nan_pixels_gs"] + r["nan_pixels_cpu"] == 0, r
assert sum(1 for r in d["rows"] if r["verdict"] == "rejected") == 3
assert any(r["formulation"] == "naive" and r["verdict"] == "nan" for r in d["rows"])
print("ok: stability --json: every robust case passes, the naive one fails somewhere")
PY
    ;;
  bench_quick)
    # A smoke run of the benchmark (CI runs only --quick); it asserts no time.
    "$bin" bench --quick --quiet --out-dir bq > table.txt; rc=$?
    [ "$rc" = 0 ] || { echo "FAIL: bench --quick exit $rc"; failures=$((failures+1)); }
    /usr/bin/python3 - bq/bench.csv <<'PY' || failures=$((failures+1))
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
methods = {r["method"] for r in rows}
assert methods == {"gs", "gs-kilgard", "cpu", "cpu-smooth", "analytic", "derivative", "up", "cpu-up", "mikktspace", "compute", "cpu-cubemap", "gs-naive", "cpu+gs-pass"}, methods
for r in rows:
    assert float(r["frame_ms_median"]) > 0 and float(r["setup_ms"]) >= 0, r
    assert math.isfinite(float(r["shade_rmse"])), r
    if r["method"] == "analytic" and r["scene"] == "torus":
        assert float(r["tangent_err_max_deg"]) < 1e-4, r  # the analytic frame is the ground truth
torus = [r for r in rows if r["scene"] == "torus" and r["method"] == "gs"]
assert float(torus[1]["shade_rmse"]) < float(torus[0]["shade_rmse"]), "error must fall with tessellation"
print("ok: bench --quick wrote", len(rows), "rows")
PY
    grep -q "<svg" bq/error-vs-time-128x128.svg || { echo "FAIL: no plot"; failures=$((failures+1)); }
    # ratios.csv: every ratio a median inside its interval; the headline cases carry gs
    # against cpu and against the faster indexed per-vertex path of that case (bench.csv).
    grep -q "^ratios of frame times" table.txt || { echo "FAIL: no ratio table"; failures=$((failures+1)); }
    grep -q "^load average (1, 5, 15 min): [0-9]" table.txt || { echo "FAIL: no load average"; failures=$((failures+1)); }
    /usr/bin/python3 - bq/ratios.csv bq/bench.csv <<'PY' || failures=$((failures+1))
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bench = list(csv.DictReader(open(sys.argv[2])))
assert {"case", "a", "b", "ratio", "ci_low", "ci_high", "rounds"} <= set(rows[0]), rows[0].keys()
for r in rows:
    assert int(r["rounds"]) >= 7 and float(r["ratio"]) > 0, r
    assert r["ci_low"] and float(r["ci_low"]) <= float(r["ratio"]) <= float(r["ci_high"]), r  # 7 rounds: bounded
    assert math.isfinite(float(r["load1_start"])), r
def median_ms(case, method):
    scene, tess, size = case.split("/")
    w, h = size.split("x")
    got = [float(b["frame_ms_median"]) for b in bench
           if b["scene"] == scene and b["tess"] == tess and int(b["pixels"]) == int(w) * int(h) and b["method"] == method]
    assert len(got) == 1, (case, method, got)
    return got[0]
for h in ("geometry-bound", "fragment-bound"):
    gs = {r["role"]: r for r in rows if r["headline"] == h and r["a"] == "gs"}
    assert gs["same-picture"]["b"] == "cpu", gs
    fast = gs["fastest-precomputed"]
    case = fast["case"]
    assert fast["b"] in ("cpu-smooth", "analytic"), fast
    other = "analytic" if fast["b"] == "cpu-smooth" else "cpu-smooth"
    # the faster by median frame time; bench.csv prints 4 significant digits, so a tie
    # there may hide which was faster (5e-4 relative)
    assert median_ms(case, fast["b"]) <= median_ms(case, other) * (1 + 5e-4), (fast, median_ms(case, other))
assert any(r["a"] == "up" and r["b"] == "cpu-up" and r["role"] == "same-picture" for r in rows)
print("ok: ratios.csv has", len(rows), "ratios with intervals and the headline rows")
PY
    # Too few rounds and no budget: no interval, and the output says the intervals stay
    # wide; with a budget, rounds are added and the output says so.
    "$bin" bench --quick --headline --runs 3 --ci-budget 0 --quiet --out-dir b0 > t0.txt || { echo "FAIL: bench --ci-budget 0"; failures=$((failures+1)); }
    grep -q "^rounds added: .*3 -> 3 rounds.*still wider than ±10.0%" t0.txt || { echo "FAIL: no wide-interval note: $(grep rounds t0.txt)"; failures=$((failures+1)); }
    /usr/bin/python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); assert r and all(x["rounds"]=="3" and x["ci_low"]=="" for x in r), r[:2]' b0/ratios.csv || failures=$((failures+1))
    "$bin" bench --quick --headline --runs 3 --ci-budget 5 --quiet --out-dir b5 > t5.txt || { echo "FAIL: bench --ci-budget 5"; failures=$((failures+1)); }
    grep -q "^rounds added: torus/128x64/64x64: 3 -> [0-9]* rounds" t5.txt && ! grep -q "3 -> 3 rounds" t5.txt || { echo "FAIL: no rounds added: $(grep rounds t5.txt)"; failures=$((failures+1)); }
    /usr/bin/python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); assert all(int(x["rounds"])>=6 and x["ci_low"] for x in r), r[:2]' b5/ratios.csv || failures=$((failures+1))
    ;;
  output_safety)
    # An existing output that is not a regular file is never replaced (src/app/png_io.h).
    sig() { head -c 8 "$1" | od -An -tx1 | tr -d ' \n'; }
    png=89504e470d0a1a0a
    bad() { echo "FAIL: $*"; failures=$((failures+1)); }
    "$bin" $R --out ref.png || bad "reference render failed"
    # A FIFO is written through: the reader gets the PNG, the FIFO stays a FIFO.
    mkfifo f.png
    cat f.png > from-fifo.bin & reader=$!
    expect 0 "" $R --out f.png
    wait $reader
    [ -p f.png ] || bad "the FIFO was replaced"
    cmp -s from-fifo.bin ref.png && echo "ok: FIFO got the PNG" || bad "the FIFO's reader got $(sig from-fifo.bin)"
    # A symlink to a regular file: the target is written, the link stays a link.
    echo old > target.png; ln -s target.png link.png
    expect 0 "" $R --out link.png
    [ -L link.png ] && [ "$(readlink link.png)" = target.png ] || bad "link.png is no longer the link"
    cmp -s target.png ref.png && echo "ok: the link's target was written" || bad "target.png is $(sig target.png)"
    ls target.png.tmp* >/dev/null 2>&1 && bad "temporary file left"
    # A dangling symlink: its target is created, the link stays.
    ln -s made.png dangling.png
    expect 0 "" $R --out dangling.png
    [ -L dangling.png ] && cmp -s made.png ref.png && echo "ok: dangling link's target created" || bad "dangling link not followed"
    # A symlink to a FIFO: written through the link.
    mkfifo ff; ln -s ff lf.png
    cat ff > from-link.bin & reader=$!
    expect 0 "" $R --out lf.png
    wait $reader
    [ -L lf.png ] && [ -p ff ] || bad "the link or the FIFO was replaced"
    cmp -s from-link.bin ref.png && echo "ok: symlink to a FIFO" || bad "the FIFO behind the link got $(sig from-link.bin)"
    # Refused at once, one line naming the path and its kind, exit 2.
    mkdir adir; ln -s adir dirlink
    expect 2 "output 'adir' is a directory" $R --mesh missing.obj --out adir
    expect 2 "is a directory" $R --out dirlink
    /usr/bin/python3 -c "import socket; socket.socket(socket.AF_UNIX).bind('sock')"
    expect 2 "output 'sock' is a socket" $R --out sock
    [ -S sock ] || bad "the socket was replaced"
    # --out -: the PNG on stdout and nothing else.
    "$bin" $R --out - > stdout.bin 2> stderr.txt; rc=$?
    [ "$rc" = 0 ] || bad "--out - exit $rc: $(cat stderr.txt)"
    cmp -s stdout.bin ref.png && echo "ok: --out - wrote exactly the PNG" || bad "--out - stdout starts $(sig stdout.bin)"
    # A reader that closes early: EPIPE is reported (one line, exit 2), not a silent SIGPIPE.
    mkfifo early
    ( exec 3< early; exec 3<&- ) &
    expect 2 "could not write 'early': Broken pipe" render --scene torus --path gs --size 512x512 --out early
    wait
    [ -p early ] || bad "the FIFO was replaced"
    # A character device: a private node of the null and full devices, made only where
    # mknod works (root, a filesystem that allows devices); the real ones are not touched.
    if mknod nul c 1 3 2>/dev/null && mknod full c 1 7 2>/dev/null && printf x > nul 2>/dev/null; then
      expect 0 "" $R --out nul
      [ -c nul ] || bad "the device node was replaced"
      expect 2 "could not write 'full': No space left on device" $R --out full
      [ -c full ] || bad "the device node was replaced"
    else
      echo "skip: no device nodes here (mknod needs root and a filesystem that allows devices)"
    fi
    # Output directories are checked before any work: a file there fails at once, nothing on stdout.
    echo x > plain
    for cmd in "compare --scene sheared --backend osmesa --out-dir plain" "compare --mesh missing.obj --backend osmesa --out-dir plain" \
               "study --mesh missing.obj --backend osmesa --out plain" "bench --quick --quiet --mesh missing.obj --out-dir plain"; do
      "$bin" $cmd > cmd-out.txt 2> cmd-err.txt; rc=$?
      if [ "$rc" = 2 ] && [ ! -s cmd-out.txt ] && [ "$(grep -c . cmd-err.txt)" = 1 ] && grep -qF "'plain' exists and is not a directory" cmd-err.txt; then
        echo "ok: gsbump $cmd -> 2 at once"
      else
        bad "gsbump $cmd -> exit $rc, stdout $(wc -c < cmd-out.txt) bytes, stderr: $(cat cmd-err.txt)"
      fi
    done
    [ "$(cat plain)" = x ] || bad "plain was changed"
    ;;
  *) echo "unknown group $group"; exit 2 ;;
esac
[ "$failures" = 0 ] && echo "all $group checks passed"
exit $(( failures > 0 ))
