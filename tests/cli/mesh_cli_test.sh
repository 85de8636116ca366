#!/usr/bin/env bash
# --mesh and `gsbump tangents` on files this script writes (an OBJ with mirrored UV
# islands and a seam, and the glTF that `gsbump tangents` exports from it); bad mesh
# files: exit 2, one line naming the file and the error kind, no output file; files as
# found in the wild (mesh_wild): exit 0 with one warning line each, or with --strict
# exit 2 and the warning as the one error line.
#   mesh_cli_test.sh GSBUMP GROUP
set -u
bin="$1"; group="$2"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures+1)); }

expect() {  # expect CODE "substring of stderr" args...
  local code="$1" needle="$2"; shift 2
  local err; err=$("$bin" "$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" != "$code" ]; then fail "gsbump $* -> exit $rc, expected $code; stderr: $err"; return; fi
  if ! grep -qF -- "$needle" <<<"$err"; then fail "gsbump $* -> stderr lacks '$needle': $err"; return; fi
  if [ "$code" != 0 ] && [ "$(grep -c . <<<"$err")" != 1 ]; then fail "gsbump $* -> error is not one line: $err"; return; fi
  echo "ok: gsbump $* -> $rc"
}
no_file() { if ls "$1"* >/dev/null 2>&1; then fail "output left behind: $(ls "$1"*)"; else echo "ok: no $1"; fi; }
is_png() { [ "$(head -c 8 "$1" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$1 is not a PNG"; }

# Two quads sharing the seam x = 0; the right island's u is mirrored (handedness -1).
cat > m.obj <<'OBJ'
v -1 -1 0
v 0 -1 0
v 0 1 0
v -1 1 0
v 1 -1 0
v 1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 1 0
vt 0 0
vt 0 1
vt 1 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
f 2/5/1 5/6/1 6/7/1
f 2/5/1 6/7/1 3/8/1
OBJ

case "$group" in
  mesh_render)
    # Every path on both backends, for the OBJ and for the glTF exported from it.
    expect 0 "" tangents m.obj --method cpu-smooth --out exported
    # The same glTF as a GLB: the buffer moves into the BIN chunk.
    /usr/bin/python3 - exported.gltf exported.glb <<'PY' || failures=$((failures+1))
import base64, json, struct, sys
g = json.load(open(sys.argv[1]))
binary = base64.b64decode(g["buffers"][0].pop("uri").split(",", 1)[1])
binary += b"\0" * (-len(binary) % 4)
js = json.dumps(g).encode()
js += b" " * (-len(js) % 4)
out = b"glTF" + struct.pack("<II", 2, 28 + len(js) + len(binary)) + struct.pack("<I", len(js)) + b"JSON" + js
out += struct.pack("<I", len(binary)) + b"BIN\0" + binary
open(sys.argv[2], "wb").write(out)
PY
    for mesh in m.obj exported.gltf exported.glb; do
      for backend in egl osmesa; do
        for path in gs gs-kilgard cpu cpu-smooth derivative; do
          out="r-${mesh//./-}-$backend-$path.png"
          expect 0 "" render --mesh "$mesh" --path "$path" --backend "$backend" --size 48x48 --out "$out"
          is_png "$out"
        done
      done
    done
    # The exported glTF carries TANGENT: compare reports gs and cpu against it. On these
    # flat, uniformly mapped islands the per-vertex and per-triangle frames coincide.
    # (--verbose: the full tables; a long line continues on lines indented by four spaces.)
    "$bin" compare --mesh exported.gltf --backend egl --size 48x48 --out-dir cmp --verbose 2>/dev/null |
      sed -e ':a' -e 'N' -e '$!ba' -e 's/\n    / /g' > table.txt; rc=${PIPESTATUS[0]}
    [ "$rc" = 0 ] || fail "compare --mesh exported.gltf exit $rc"
    for m in cpu gs; do
      line=$(grep "authored:$m " table.txt) || { fail "no authored:$m line: $(cat table.txt)"; continue; }
      grep -q "over 12 corners; handedness mismatches 0 " <<<"$line" || fail "authored:$m: $line"
      max=$(sed -E 's/.*max ([^ ]+) mean.*/\1/' <<<"$line")
      /usr/bin/python3 -c "import sys; sys.exit(0 if float('$max') < 1e-3 else 1)" || fail "authored:$m max $max deg"
      echo "ok: $line"
    done
    expect 2 "'analytic' needs an analytic frame" render --mesh m.obj --path analytic --out a.png
    no_file a.png
    for mesh in m.obj exported.gltf; do
      "$bin" compare --mesh "$mesh" --backend osmesa --size 64x64 --out-dir cmp --json > cmp.json; rc=$?
      [ "$rc" = 0 ] || fail "compare --mesh $mesh exit $rc"
      /usr/bin/python3 - cmp.json <<'PY' || failures=$((failures+1))
import json, sys
d = json.load(open(sys.argv[1]))
pairs = {(p["a"], p["b"]): p for p in d["pairs"]}
assert pairs[("gs", "cpu")]["pixels_over_budget"] == 0 and pairs[("gs", "cpu")]["verdict"] == "pass", pairs[("gs", "cpu")]
checks = {c["name"]: c for c in d["checks"]}
for name in ("frames:gs", "pixels:gs:cpu", "pixels:gs:reference"):
    assert checks[name]["pass"] is True, name
assert checks["frames:gs"]["corners"] == 12, checks["frames:gs"]["corners"]
if d["scene"] == "exported":  # the file has TANGENT (cpu-smooth): the report is in the JSON too
    authored = {a["method"]: a for a in d["authored"]}
    assert set(authored) == {"cpu", "gs"}, authored
    for a in authored.values():
        assert a["corners"] == 12 and a["handedness_mismatches"] == 0 and a["max_deg"] < 1e-3, a
else:
    assert "authored" not in d
print("ok: compare --mesh", d["scene"])
PY
    done
    # The shader study of a file's mesh: one CSV row per triangle (4 in m.obj).
    expect 0 "" study --mesh m.obj --out study --size 64x64
    [ "$(($(wc -l < study/frames.csv) - 1))" = 4 ] || fail "study --mesh: frames.csv has $(wc -l < study/frames.csv) lines, expected a header and 4 rows"
    [ -f study/index.html ] || fail "study --mesh wrote no index.html"
    expect 2 "--mesh and --scene are exclusive" study --mesh m.obj --scene torus --out study2
    no_file study2
    if "$bin" demo --frames 0 2>&1 | grep -q "this build has no demo"; then
      expect 2 "this build has no demo" demo --mesh m.obj --scene torus  # -DGSBUMP_BUILD_DEMO=OFF
    else
      expect 2 "--mesh and --scene are exclusive" demo --mesh m.obj --scene torus
    fi
    # bench and stability on the file's mesh: every method one row; one more stability case
    # (one round and no added rounds: the smoke test of the path, not a measurement).
    expect 0 "" bench --mesh m.obj --runs 1 --ci-budget 0 --quiet --out-dir bench
    [ "$(grep -c '^[a-z+-]*,m,' bench/bench.csv)" -ge 8 ] || fail "bench --mesh: bench.csv lacks the methods' rows: $(cat bench/bench.csv)"
    "$bin" stability --mesh m.obj --backend egl > stab.txt 2>&1 || fail "stability --mesh exit $?: $(tail -3 stab.txt)"
    grep -q "^mesh:m.obj .* robust .* pass" stab.txt || fail "stability --mesh: no passing robust row for mesh:m.obj: $(grep mesh: stab.txt)"
    ;;
  mesh_tangents)
    for m in cpu cpu-smooth gs gs-kilgard up cpu-up mikktspace compute; do
      expect 0 "" tangents m.obj --method "$m" --out "t-$m" --csv "t-$m.csv"
      /usr/bin/python3 - "t-$m.csv" "t-$m.gltf" "$m" <<'PY' || failures=$((failures+1))
# Round trip: the glTF copy's TANGENT accessor holds exactly the CSV's values.
import base64, csv, json, struct, sys
rows = list(csv.DictReader(open(sys.argv[1])))
g = json.load(open(sys.argv[2]))
method = sys.argv[3]
per_corner = method != "cpu-smooth"
assert len(rows) == (12 if per_corner else 8), len(rows)
assert all(r["kind"] == ("corner" if per_corner else "vertex") for r in rows)
buf = base64.b64decode(g["buffers"][0]["uri"].split(",", 1)[1])
prim = g["meshes"][0]["primitives"][0]
acc = g["accessors"][prim["attributes"]["TANGENT"]]
view = g["bufferViews"][acc["bufferView"]]
vals = struct.unpack_from("<%df" % (4 * acc["count"]), buf, view.get("byteOffset", 0))
f32 = lambda x: struct.unpack("<f", struct.pack("<f", float(x)))[0]
# mikktspace merges the corners of a vertex with equal tangents: the glTF has fewer
# vertices than the CSV has corner rows, and its index buffer says which is whose.
if method == "mikktspace":
    iacc = g["accessors"][prim["indices"]]
    iview = g["bufferViews"][iacc["bufferView"]]
    fmt = {5121: "B", 5123: "H", 5125: "I"}[iacc["componentType"]]
    corner_vertex = struct.unpack_from("<%d%s" % (iacc["count"], fmt), buf, iview.get("byteOffset", 0) + iacc.get("byteOffset", 0))
    assert acc["count"] < len(rows), (acc["count"], len(rows))
else:
    corner_vertex = list(range(len(rows)))
    assert acc["count"] == len(rows)
for i, r in enumerate(rows):
    got = vals[4 * corner_vertex[i]: 4 * corner_vertex[i] + 4]
    want = tuple(f32(r[k]) for k in ("tx", "ty", "tz", "w"))
    assert got == want, (i, got, want)
    assert r["w"] in ("1", "-1"), r
# Handedness: the left island is +1, the mirrored right island -1.
ws = {int(float(r["w"])) for r in rows}
assert ws == {1, -1}, ws
if per_corner:
    assert [int(float(r["w"])) for r in rows] == [1] * 6 + [-1] * 6, [r["w"] for r in rows]
print("ok: tangents", method, "CSV and glTF agree,", len(rows), "rows")
PY
    done
    # The merged mikktspace copy passes the Khronos glTF-Validator (tests/export/validate.mjs).
    node "$(dirname "$0")/../export/validate.mjs" t-mikktspace.gltf > validate.txt 2>&1 || fail "validate.mjs on t-mikktspace.gltf: $(cat validate.txt)"
    grep -q "t-mikktspace.gltf: 0 errors" validate.txt || fail "t-mikktspace.gltf does not validate: $(cat validate.txt)"
    # The exported glTF loads back with its tangents and exports the same ones again.
    expect 0 "" tangents t-cpu-smooth.gltf --method cpu-smooth --out again --csv again.csv
    cmp <(cut -d, -f5-9 t-cpu-smooth.csv) <(cut -d, -f5-9 again.csv) || fail "re-export differs"
    expect 2 "unknown method 'fast'" tangents m.obj --method fast --out z
    expect 2 "known: gs, gs-kilgard, cpu, cpu-smooth, up, cpu-up, mikktspace, compute)" tangents m.obj --method fast --out z
    expect 2 "method 'analytic' is not offered by this command" tangents m.obj --method analytic --out z
    expect 2 "tangents needs a mesh file" tangents --method cpu --out z
    expect 2 "output directory 'nodir' does not exist" tangents m.obj --method cpu --out nodir/z
    no_file z
    ;;
  mesh_bad_files)
    mkdir adir.obj
    printf 'glTX\2\0\0\0\24\0\0\0\0\0\0\0JSON' > magic.glb
    printf 'glTF\2\0\0\0\377\0\0\0' > trunc.glb
    printf '{"asset": {"version": "2.0"}, "meshes": [' > broken.gltf
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 7/1\n' > range.obj
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nl 1 2\nl 2 3\n' > lines.obj
    /usr/bin/python3 -c "open('u16.obj', 'wb').write(b'\xff\xfe' + open('m.obj').read().encode('utf-16-le'))"
    /usr/bin/python3 -c "open('u16be.obj', 'wb').write(open('m.obj').read().encode('utf-16-be'))"
    printf 'newmtl a\nnorm big.png\n' > big.mtl
    printf '\211PNG\r\n\032\n\0\0\0\rIHDR\0\0\x4e\x20\0\0\x4e\x20\010\006\0\0\0\0\0\0\0' > big.png
    printf 'mtllib big.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n' > bigtex.obj
    printf 'solid s\n' > m.stl
    R="render --path gs --size 16x16 --out a.png"
    expect 2 "nope.gltf: missing-file" $R --mesh nope.gltf
    expect 2 "adir.obj: not-a-file: the file is a directory" $R --mesh adir.obj
    expect 2 "magic.glb: bad-magic" $R --mesh magic.glb
    expect 2 "trunc.glb: truncated" $R --mesh trunc.glb
    expect 2 "broken.gltf: parse" $R --mesh broken.gltf
    expect 2 "range.obj: index-range: face 1: vertex index 7" $R --mesh range.obj
    expect 2 "lines.obj: not-triangles: no faces, only 2 line and 0 point elements" $R --mesh lines.obj
    expect 2 "u16.obj: encoding: the file is UTF-16 (little-endian BOM); save it as UTF-8 or ASCII" $R --mesh u16.obj
    expect 2 "u16be.obj: encoding: the file is UTF-16 (big-endian, no BOM" $R --mesh u16be.obj
    expect 2 "bigtex.obj: image-too-large" $R --mesh bigtex.obj
    expect 2 "m.stl: unknown-format" $R --mesh m.stl
    expect 2 "--mesh and --scene are exclusive" $R --mesh m.obj --scene torus
    expect 2 "--tess does not apply to --mesh" $R --mesh m.obj --tess 4,4
    expect 2 "u16.obj: encoding" compare --mesh u16.obj --out-dir cmpbad
    expect 2 "trunc.glb: truncated" tangents trunc.glb --method cpu --out t
    expect 2 "u16.obj: encoding" tangents u16.obj --method cpu --out t
    no_file a.png
    no_file t.
    ls cmpbad >/dev/null 2>&1 && fail "compare wrote cmpbad/"
    ;;
  mesh_wild)
    warns() {  # warns N "substring of stderr" args...: exit 0, exactly N warning lines on stderr (and notes only)
      local n="$1" needle="$2"; shift 2
      local err; err=$("$bin" "$@" 2>&1 >/dev/null); local rc=$?
      if [ "$rc" != 0 ]; then fail "gsbump $* -> exit $rc, expected 0; stderr: $err"; return; fi
      if [ "$(grep -c '^gsbump: warning: ' <<<"$err")" != "$n" ] || grep -v -e '^gsbump: warning: ' -e '^gsbump: note: ' <<<"$err" | grep -q .; then
        fail "gsbump $* -> expected $n warning lines on stderr: $err"; return
      fi
      if ! grep -qF -- "$needle" <<<"$err"; then fail "gsbump $* -> stderr lacks '$needle': $err"; return; fi
      echo "ok: gsbump $* -> 0, $n warning(s)"
    }
    { printf 'mtllib gone.mtl\nusemtl a\n'; cat m.obj; } > nomtl.obj
    { cat m.obj; printf 'l 1 2\np 3\n'; } > mixed.obj
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > nouv.obj
    R="render --path gs --size 16x16"
    # A missing MTL: the default material, one warning; --strict makes it the error.
    warns 1 "gsbump: warning: nomtl.obj: mtllib 'gone.mtl' does not exist; default material" $R --mesh nomtl.obj --out w1.png
    is_png w1.png
    expect 2 "gsbump: error: nomtl.obj: missing-file: mtllib 'gone.mtl' does not exist" $R --mesh nomtl.obj --strict --out w2.png
    no_file w2.png
    expect 2 "nomtl.obj: missing-file: mtllib 'gone.mtl'" compare --mesh nomtl.obj --strict --out-dir cmpstrict
    ls cmpstrict >/dev/null 2>&1 && fail "compare --strict wrote cmpstrict/"
    expect 2 "nomtl.obj: missing-file: mtllib 'gone.mtl'" stability --mesh nomtl.obj --strict
    # Lines and points among the faces: skipped, counted.
    warns 1 "gsbump: warning: mixed.obj: skipped 1 line and 1 point elements; only faces are drawn" $R --mesh mixed.obj --out w3.png
    is_png w3.png
    expect 2 "mixed.obj: not-triangles: skipped 1 line and 1 point elements" $R --mesh mixed.obj --strict --out w4.png
    no_file w4.png
    # No texcoords at all: loads, no warning; a clean file under --strict renders.
    warns 0 "" $R --mesh nouv.obj --out w5.png
    is_png w5.png
    warns 0 "" $R --mesh m.obj --strict --out w6.png
    is_png w6.png
    # The tangents command loads the mesh itself: the same warning, the same --strict.
    warns 1 "gsbump: warning: nomtl.obj: mtllib 'gone.mtl' does not exist" tangents nomtl.obj --method cpu --out tw --csv tw.csv
    [ -f tw.csv ] && [ -f tw.gltf ] || fail "tangents nomtl.obj wrote no tw.csv/tw.gltf"
    expect 2 "gsbump: error: nomtl.obj: missing-file: mtllib 'gone.mtl'" tangents nomtl.obj --method cpu --out ts --strict
    no_file ts.
    ;;
  *) echo "unknown group $group"; exit 2 ;;
esac
[ "$failures" = 0 ] && echo "all $group checks passed"
exit $(( failures > 0 ))
