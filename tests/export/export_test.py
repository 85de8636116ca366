#!/usr/bin/env python3
"""Exported tangents on files shaped like third-party ones (docs/formats.md, "Exported
tangents"). Python 3 standard library only.

    export_test.py GSBUMP GROUP [--backends egl,osmesa] [--node NODE]

GROUP is one fixture (the script writes it itself) or one of the checks below:

  nodes         a glTF scene: a mesh shared by two nodes, a rotated parent with a
                non-uniformly scaled child, a mirroring (negative-scale) node; external
                .bin and .png files
  strip_fan     TRIANGLE_STRIP and TRIANGLE_FAN primitives, indexed and not
  quantized     KHR_mesh_quantization: SHORT normalised positions under a node scale,
                UNSIGNED_SHORT normalised texcoords, BYTE normalised normals (strided)
  texcoord1     a normal map on TEXCOORD_1 with a 90-degree KHR_texture_transform
                (TEXCOORD_0 is all zero, so using it would make every frame degenerate)
  zero_normals  a glTF with zero-length normals and a NaN one
  uv_degenerate half the triangles with all three texcoords equal (a collapsed region)
  uv_constant   every texcoord equal
  obj_partial   an OBJ whose faces partly lack `vt`, with zero normals (`vn 0 0 0`)
  glb           a GLB: PNG normal map in the BIN chunk, authored TANGENTs that must not
                be carried over, normals of length 2
  no_texcoords  a glTF and an OBJ without any texcoords: exit 2, `no-texcoords`, no file
  out_names     --out FILE.glb / FILE.gltf / FILE.csv / FILE: which two files appear
  validator     the validator passes a good export and reports errors on broken ones
                (an accessor past its buffer view, a GLB whose header lies): the check
                can fail

For each fixture and each method (cpu, cpu-smooth, gs, gs-kilgard; the gs methods once
per backend, egl and osmesa unless --backends or GSBUMP_EXPORT_BACKENDS says otherwise)
and each of --out .glb / .gltf: `gsbump tangents` exits 0, the Khronos glTF-Validator
(validate.mjs) finds 0 errors in the written file, and the script's own reading of the
CSV and of the file's accessors finds every NORMAL and TANGENT finite and unit, every
tangent w = +-1, the CSV equal to the TANGENT accessor bit for bit, the mesh, vertex and
triangle counts the fixture implies, every triangle counter-clockwise about its normals,
and the fixture's own expectations (world-space placement, flags, tangent directions).
Then `gsbump compare --mesh FIXTURE` exits 0 on each backend.
"""
import base64, json, math, os, shutil, struct, subprocess, sys, tempfile, zlib

HERE = os.path.dirname(os.path.abspath(__file__))
METHODS = ["cpu", "cpu-smooth", "gs", "gs-kilgard", "mikktspace"]

# Unit length tolerance. gsbump normalises in double and rounds each component once to
# float32, so each component carries a relative error of at most 2^-24 (half an ulp) and
# | |v| - 1 | <= 2^-24 (about 6e-8); a float-only normalisation, v * inversesqrt(dot(v, v))
# with its few roundings of about 2^-24 each (GLSL's inversesqrt may be 2 ulp off), stays
# within a few ulps of 1, below 1e-6. 1e-5 leaves a margin of ten over that and is far
# below any real defect (a normal placed by a scale of 2 and not renormalised is 1 off).
UNIT_TOL = 1e-5
# Flag bits of core/tangent_frame.h (FrameFlag).
UV_DEGENERATE, FACE_NORMAL, BASIS_FROM_NORMAL, MIKK_DEFAULT = 1, 4, 16, 256
NO_TEXCOORD_FLAGS = UV_DEGENERATE | BASIS_FROM_NORMAL

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


def check(cond, msg):
    if not cond:
        fail(msg)
    return cond


# ------------------------------------------------------------------ small math

def sub(a, b): return [a[i] - b[i] for i in range(3)]
def add(a, b): return [a[i] + b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def norm(a): return math.sqrt(dot(a, a))
def unit(a):
    n = norm(a)
    return [x / n for x in a]


def mat_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def trs(t=(0, 0, 0), r=(0, 0, 0, 1), s=(1, 1, 1)):
    """T * R * S as a row-major 4x4 (glTF's composition), r a quaternion x, y, z, w."""
    x, y, z, w = r
    rot = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
           [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
           [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m = [[rot[i][j] * s[j] for j in range(3)] + [t[i]] for i in range(3)]
    return m + [[0, 0, 0, 1]]


def apply_point(m, p): return [sum(m[r][c] * p[c] for c in range(3)) + m[r][3] for r in range(3)]


def normal_matrix(m):
    """transpose(inverse(upper 3x3 of m)), row-major."""
    a = [[m[r][c] for c in range(3)] for r in range(3)]
    det = dot(a[0], cross(a[1], a[2]))
    cof = [[(a[(r + 1) % 3][(c + 1) % 3] * a[(r + 2) % 3][(c + 2) % 3] - a[(r + 1) % 3][(c + 2) % 3] * a[(r + 2) % 3][(c + 1) % 3]) / det
            for c in range(3)] for r in range(3)]
    return cof  # the cofactor matrix over det is inverse-transpose


def apply_normal(nm, n): return unit([sum(nm[r][c] * n[c] for c in range(3)) for r in range(3)])


def f32(x): return struct.unpack("<f", struct.pack("<f", x))[0]


# ------------------------------------------------------------------ file builders

def png(w, h, rgb):
    raw = b"".join(b"\0" + bytes(c for x in range(w) for c in rgb(x, y)) for y in range(h))
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def bumpy_png():
    """A 16x16 normal map with a slope in x and y (tangent-space, +Y up)."""
    def px(x, y):
        n = unit([0.3 * math.sin(x / 2.5), 0.3 * math.cos(y / 2.5), 1.0])
        return tuple(int(round((c * 0.5 + 0.5) * 255)) for c in n)
    return png(16, 16, px)


FMT = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
SIZE = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


class Gltf:
    """A glTF document with one binary buffer, written as .gltf (external .bin or data
    URI) or as .glb."""

    def __init__(self):
        self.j = {"asset": {"version": "2.0", "generator": "gsbump tests/export/export_test.py"},
                  "bufferViews": [], "accessors": []}
        self.bin = bytearray()

    def view(self, data, target=None, stride=None):
        while len(self.bin) % 4:
            self.bin += b"\0"
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            v["target"] = target
        if stride:
            v["byteStride"] = stride
        self.bin += data
        self.j["bufferViews"].append(v)
        return len(self.j["bufferViews"]) - 1

    def accessor(self, values, ctype, typ, normalized=False, target=34962, stride=None, minmax=False):
        """values: a list of tuples (or numbers for SCALAR), stored as ctype; stride pads
        each element to that many bytes (the 4-byte alignment of vertex attributes)."""
        n = NCOMP[typ]
        rows = [v if isinstance(v, (tuple, list)) else (v,) for v in values]
        elem = SIZE[ctype] * n
        data = bytearray()
        for r in rows:
            data += struct.pack("<%d%s" % (n, FMT[ctype]), *r)
            if stride:
                data += b"\0" * (stride - elem)
        a = {"bufferView": self.view(bytes(data), target, stride), "componentType": ctype, "count": len(rows), "type": typ}
        if normalized:
            a["normalized"] = True
        if minmax:
            cast = f32 if ctype == 5126 else (lambda x: x)
            a["min"] = [min(cast(r[i]) for r in rows) for i in range(n)]
            a["max"] = [max(cast(r[i]) for r in rows) for i in range(n)]
        self.j["accessors"].append(a)
        return len(self.j["accessors"]) - 1

    def image(self, data, name):
        """An image in the buffer (for GLB)."""
        self.j.setdefault("images", []).append({"bufferView": self.view(data), "mimeType": "image/png", "name": name})
        return len(self.j["images"]) - 1

    def write_gltf(self, path, external_bin=None):
        j = dict(self.j)
        if external_bin:
            with open(os.path.join(os.path.dirname(path), external_bin), "wb") as f:
                f.write(self.bin)
            j["buffers"] = [{"byteLength": len(self.bin), "uri": external_bin}]
        else:
            j["buffers"] = [{"byteLength": len(self.bin), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()}]
        with open(path, "w") as f:
            json.dump(j, f, indent=1)

    def write_glb(self, path):
        j = dict(self.j)
        j["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(j).encode()
        js += b" " * (-len(js) % 4)
        b = bytes(self.bin) + b"\0" * (-len(self.bin) % 4)
        out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(b)) + struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(b), b"BIN\0") + b
        with open(path, "wb") as f:
            f.write(out)


def grid(nx, ny, height=0.25, uv_of=None):
    """(nx x ny) quads over [-1, 1]^2, z = height * sin(x) cos(y) with its analytic normals,
    texcoords (i/nx, j/ny) in gsbump's v-up convention unless uv_of(i, j) says otherwise.
    Two counter-clockwise triangles per quad."""
    pos, nor, uv, idx = [], [], [], []
    for j in range(ny + 1):
        for i in range(nx + 1):
            x, y = -1 + 2 * i / nx, -1 + 2 * j / ny
            pos.append((x, y, height * math.sin(x) * math.cos(y)))
            nor.append(tuple(unit([-height * math.cos(x) * math.cos(y), height * math.sin(x) * math.sin(y), 1.0])))
            uv.append(uv_of(i, j) if uv_of else (i / nx, j / ny))
    at = lambda i, j: j * (nx + 1) + i
    for j in range(ny):
        for i in range(nx):
            idx += [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)]
    return {"pos": pos, "nor": nor, "uv": uv, "idx": idx}


def gl_uv(uv): return [(u, 1 - v) for u, v in uv]  # gsbump's v up -> glTF's v down


def add_mesh(g, m, name, material=None, uv_sets=None):
    """A TRIANGLES mesh with float POSITION/NORMAL/TEXCOORD_0 and uint32 indices."""
    attrs = {"POSITION": g.accessor(m["pos"], 5126, "VEC3", minmax=True),
             "NORMAL": g.accessor(m["nor"], 5126, "VEC3")}
    for k, uv in enumerate(uv_sets if uv_sets is not None else [m["uv"]]):
        attrs["TEXCOORD_%d" % k] = g.accessor(gl_uv(uv), 5126, "VEC2")
    prim = {"attributes": attrs, "indices": g.accessor(m["idx"], 5125, "SCALAR", target=34963), "mode": 4}
    if material is not None:
        prim["material"] = material
    g.j.setdefault("meshes", []).append({"name": name, "primitives": [prim]})
    return len(g.j["meshes"]) - 1


def normal_map_material(g, image_uri=None, image_index=None, tex_coord=0, transform=None):
    if image_uri is not None:
        g.j.setdefault("images", []).append({"uri": image_uri})
        image_index = len(g.j["images"]) - 1
    g.j.setdefault("textures", []).append({"source": image_index})
    info = {"index": len(g.j["textures"]) - 1}
    if tex_coord:
        info["texCoord"] = tex_coord
    if transform:
        info["extensions"] = {"KHR_texture_transform": transform}
    g.j.setdefault("materials", []).append({"name": "bumpy", "normalTexture": info, "pbrMetallicRoughness": {"metallicFactor": 0}})
    return len(g.j["materials"]) - 1


def data_uri_png(data): return "data:image/png;base64," + base64.b64encode(data).decode()


# ------------------------------------------------------------------ fixtures
#
# Each returns a dict: file (the path), expect (one entry per exported mesh, in any order:
# tris, verts = the source part's vertex count, tex = has texcoords, and optionally node,
# world, src for the world-space check), input_verts (sum over the file's parts),
# valid_input (the validator must pass the fixture itself), extra (a function called for
# every export with (ctx) for the fixture's own expectations).

def fx_nodes(d):
    g = Gltf()
    a = grid(4, 4)
    b = grid(3, 2, height=0.1, uv_of=lambda i, j: (2 * i / 3, 0.5 + j / 4))
    with open(os.path.join(d, "nodes_normal.png"), "wb") as f:
        f.write(bumpy_png())
    mat = normal_map_material(g, image_uri="nodes_normal.png")
    add_mesh(g, a, "sheet", mat)
    add_mesh(g, b, "strip")
    q = math.sin(math.pi / 12), math.cos(math.pi / 12)  # 30 degrees about y
    h = math.sqrt(0.5)                                   # 90 degrees about z
    g.j["nodes"] = [
        {"name": "left", "mesh": 0, "translation": [-2.5, 0, 0]},
        {"name": "right", "mesh": 0, "translation": [2.5, 0, 0], "rotation": [0, q[0], 0, q[1]]},
        {"name": "parent", "translation": [0, 3, 0], "rotation": [0, 0, h, h], "children": [3]},
        {"name": "child", "mesh": 1, "translation": [1, 0, 0], "scale": [2, 1, 0.5]},
        {"name": "mirror", "mesh": 1, "translation": [0, -3, 0], "scale": [-1, 1, 1]},
    ]
    g.j["scenes"] = [{"nodes": [0, 1, 2, 4]}]
    g.j["scene"] = 0
    worlds = {"left": trs(t=(-2.5, 0, 0)), "right": trs(t=(2.5, 0, 0), r=(0, q[0], 0, q[1])),
              "child": mat_mul(trs(t=(0, 3, 0), r=(0, 0, h, h)), trs(t=(1, 0, 0), s=(2, 1, 0.5))),
              "mirror": trs(t=(0, -3, 0), s=(-1, 1, 1))}
    path = os.path.join(d, "nodes.gltf")
    g.write_gltf(path, external_bin="nodes.bin")
    expect = [dict(node="left", tris=32, verts=25, tex=True, world=worlds["left"], src=a),
              dict(node="right", tris=32, verts=25, tex=True, world=worlds["right"], src=a),
              dict(node="child", tris=12, verts=12, tex=True, world=worlds["child"], src=b),
              dict(node="mirror", tris=12, verts=12, tex=True, world=worlds["mirror"], src=b)]
    return dict(file=path, expect=expect, input_verts=37, valid_input=True)


def fx_strip_fan(d):
    g = Gltf()
    prims = []
    # Strip over a ribbon of n quads: vertex 2k at (k, 1), 2k+1 at (k, 0), so triangle 0
    # (0, 1, 2) is counter-clockwise and the strip's alternation keeps the rest so.
    def ribbon(n, x0):
        pos = []
        for k in range(n + 1):
            pos += [(x0 + k * 0.5, 1.0, 0.0), (x0 + k * 0.5, 0.0, 0.0)]
        return pos
    def fan(k, x0):
        pos = [(x0, 0.0, 0.0)] + [(x0 + math.cos(math.radians(30 * i)), math.sin(math.radians(30 * i)), 0.0) for i in range(k + 1)]
        return pos
    def attrs(pos):
        return {"POSITION": g.accessor(pos, 5126, "VEC3", minmax=True),
                "NORMAL": g.accessor([(0.0, 0.0, 1.0)] * len(pos), 5126, "VEC3"),
                "TEXCOORD_0": g.accessor(gl_uv([(p[0] * 0.5, p[1] * 0.5) for p in pos]), 5126, "VEC2")}
    # Indexed strip: the vertices stored in reverse, the indices walk the strip (uint16).
    rib = ribbon(4, -6)
    stored = list(reversed(rib))
    prims.append({"attributes": attrs(stored), "indices": g.accessor([len(rib) - 1 - i for i in range(len(rib))], 5123, "SCALAR", target=34963), "mode": 5})
    prims.append({"attributes": attrs(ribbon(3, -2)), "mode": 5})                 # non-indexed strip
    f = fan(5, 2)
    order = [0] + list(range(len(f) - 1, 0, -1))                                   # stored: centre, then the ring backwards
    stored = [f[0]] + list(reversed(f[1:]))
    prims.append({"attributes": attrs(stored), "indices": g.accessor([order.index(i) for i in range(len(f))], 5121, "SCALAR", target=34963), "mode": 6})
    prims.append({"attributes": attrs(fan(4, 5)), "mode": 6})                      # non-indexed fan
    g.j["meshes"] = [{"name": "strips-and-fans", "primitives": prims}]
    g.j["nodes"] = [{"name": "ribbons", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    g.j["scene"] = 0
    path = os.path.join(d, "strip_fan.gltf")
    g.write_gltf(path)
    expect = [dict(tris=8, verts=10, tex=True), dict(tris=6, verts=8, tex=True), dict(tris=5, verts=7, tex=True), dict(tris=4, verts=6, tex=True)]
    return dict(file=path, expect=expect, input_verts=31, valid_input=True, extra=flat_tangent_check((1, 0, 0), 1))


def box():
    pos, nor, uv, idx = [], [], [], []
    for n, u, v in [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)), ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
                    ((0, -1, 0), (1, 0, 0), (0, 0, 1)), ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]:
        assert cross(u, v) == list(n)
        base = len(pos)
        for su, sv, tu, tv in [(-1, -1, 0, 0), (1, -1, 1, 0), (1, 1, 1, 1), (-1, 1, 0, 1)]:
            pos.append(tuple(n[i] + su * u[i] + sv * v[i] for i in range(3)))
            nor.append(n)
            uv.append((tu * 0.75 + 0.125, tv * 0.5 + 0.25))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return {"pos": pos, "nor": nor, "uv": uv, "idx": idx}


def fx_quantized(d):
    g = Gltf()
    m = box()
    q16 = lambda x: int(round(x * 32767))
    attrs = {
        # SHORT VEC3 is 6 bytes: stride 8 keeps every element 4-byte aligned.
        "POSITION": g.accessor([tuple(q16(c) for c in p) for p in m["pos"]], 5122, "VEC3", normalized=True, stride=8, minmax=True),
        "NORMAL": g.accessor([tuple(int(c * 127) for c in n) for n in m["nor"]], 5120, "VEC3", normalized=True, stride=4),
        "TEXCOORD_0": g.accessor([(int(round(u * 65535)), int(round(v * 65535))) for u, v in gl_uv(m["uv"])], 5123, "VEC2", normalized=True),
    }
    g.j["meshes"] = [{"name": "box", "primitives": [{"attributes": attrs, "indices": g.accessor(m["idx"], 5123, "SCALAR", target=34963), "mode": 4,
                                                    "material": normal_map_material(g, image_uri=data_uri_png(bumpy_png()))}]}]
    # The dequantisation: positions in [-1, 1] scaled by 1.5 and moved.
    g.j["nodes"] = [{"name": "dequantize", "mesh": 0, "translation": [0.5, -0.25, 0], "scale": [1.5, 1.5, 1.5]}]
    g.j["scenes"] = [{"nodes": [0]}]
    g.j["scene"] = 0
    g.j["extensionsUsed"] = ["KHR_mesh_quantization"]
    g.j["extensionsRequired"] = ["KHR_mesh_quantization"]
    path = os.path.join(d, "quantized.gltf")
    g.write_gltf(path)
    src = {"pos": [tuple(q16(c) / 32767 for c in p) for p in m["pos"]], "nor": m["nor"], "idx": m["idx"]}
    expect = [dict(node="dequantize", tris=12, verts=24, tex=True, world=trs(t=(0.5, -0.25, 0), s=(1.5, 1.5, 1.5)), src=src)]
    return dict(file=path, expect=expect, input_verts=24, valid_input=True)


def flat_tangent_check(want, w):
    """Every exported tangent along `want` with handedness w (a flat, uniformly mapped
    mesh: every method's frame is the same there)."""
    def run(ctx):
        for mesh in ctx["meshes"]:
            for k, t in enumerate(mesh["TANGENT"]):
                if not check(all(abs(t[i] - want[i]) <= UNIT_TOL for i in range(3)) and t[3] == w,
                             "%s: mesh %s tangent %d is %s, expected %s w=%d" % (ctx["label"], mesh["name"], k, t, want, w)):
                    return
    return run


def fx_texcoord1(d):
    g = Gltf()
    m = grid(4, 4, height=0.0)
    mat = normal_map_material(g, image_uri=data_uri_png(bumpy_png()), tex_coord=1, transform={"rotation": math.pi / 2})
    add_mesh(g, m, "rotated", mat, uv_sets=[[(0.0, 0.0)] * len(m["pos"]), m["uv"]])
    g.j["nodes"] = [{"name": "plane", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    g.j["scene"] = 0
    g.j["extensionsUsed"] = ["KHR_texture_transform"]
    path = os.path.join(d, "texcoord1.gltf")
    g.write_gltf(path)
    # glTF uv = (x01, 1 - y01); rotated by 90 degrees (docs/formats.md: u' = v, v' = -u)
    # and flipped to gsbump's (u', 1 - v') = (1 - y01, 1 + x01): dP/ds = -y, dP/dt = +x,
    # so T = (0, -1, 0) and w = sign(dot(N, cross(dP/ds, dP/dt))) = +1.
    return dict(file=path, expect=[dict(tris=32, verts=25, tex=True)], input_verts=25, valid_input=True,
                extra=flat_tangent_check((0, -1, 0), 1))


def fx_zero_normals(d):
    g = Gltf()
    m = grid(4, 4)
    bad = {0, 7, 12, 24}
    nan = 18
    m["nor"] = [(0.0, 0.0, 0.0) if i in bad else (float("nan"), 0.0, 1.0) if i == nan else n for i, n in enumerate(m["nor"])]
    add_mesh(g, m, "wild", normal_map_material(g, image_uri=data_uri_png(bumpy_png())))
    g.j["nodes"] = [{"name": "wild", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    path = os.path.join(d, "zero_normals.gltf")
    g.write_gltf(path)
    return dict(file=path, expect=[dict(tris=32, verts=25, tex=True)], input_verts=25, valid_input=False,
                extra=repaired_flag_check(bad | {nan}))


def repaired_flag_check(repaired):
    """Rows of vertices whose normal was replaced carry face-normal (4), the others not."""
    def run(ctx):
        for r in ctx["rows"]:
            v = int(r["vertex"])
            f = int(r["flags"])
            if not check(bool(f & FACE_NORMAL) == (v in repaired), "%s: row %s (vertex %d) flags %d: face-normal bit should be %s"
                         % (ctx["label"], r["index"], v, f, v in repaired)):
                return
    return run


def fx_uv_degenerate(d):
    g = Gltf()
    nx, ny = 8, 4
    # Vertices in columns 0..4 share one texcoord: every triangle in columns 0..3 (half of
    # them) has three equal texcoords, and half of column 4's have two.
    m = grid(nx, ny, uv_of=lambda i, j: (0.5, 0.5) if i <= 4 else (i / nx, j / ny))
    add_mesh(g, m, "collapsed", normal_map_material(g, image_uri=data_uri_png(bumpy_png())))
    g.j["nodes"] = [{"name": "collapsed", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    path = os.path.join(d, "uv_degenerate.gltf")
    g.write_gltf(path)
    uv, idx = m["uv"], m["idx"]
    degenerate = []
    for t in range(len(idx) // 3):
        a, b, c = (uv[idx[3 * t + k]] for k in range(3))
        degenerate.append((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) == 0)  # exact: dyadic texcoords
    assert sum(degenerate) >= len(degenerate) // 2
    def run(ctx):
        if ctx["method"] == "mikktspace":  # its own flags, checked against the reference (check_export)
            return
        if ctx["per_corner"]:
            for r in ctx["rows"]:
                dg = degenerate[int(r["index"]) // 3]
                f = int(r["flags"])
                if not check((bool(f & UV_DEGENERATE) == dg) and (not dg or f & BASIS_FROM_NORMAL),
                             "%s: corner %s flags %d, triangle uv-degenerate %s" % (ctx["label"], r["index"], f, dg)):
                    return
        else:
            incident = [[] for _ in uv]
            for t in range(len(idx) // 3):
                for k in range(3):
                    incident[idx[3 * t + k]].append(degenerate[t])
            for r in ctx["rows"]:
                v = int(r["vertex"])
                f = int(r["flags"])
                if all(incident[v]):
                    if not check(f & NO_TEXCOORD_FLAGS == NO_TEXCOORD_FLAGS, "%s: vertex %d (all its triangles uv-degenerate) flags %d" % (ctx["label"], v, f)):
                        return
    return dict(file=path, expect=[dict(tris=64, verts=45, tex=True)], input_verts=45, valid_input=True, extra=run)


def fx_uv_constant(d):
    g = Gltf()
    m = grid(4, 4, uv_of=lambda i, j: (0.3, 0.6))
    add_mesh(g, m, "constant", normal_map_material(g, image_uri=data_uri_png(bumpy_png())))
    g.j["nodes"] = [{"name": "constant", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    path = os.path.join(d, "uv_constant.gltf")
    g.write_gltf(path)
    def run(ctx):
        # No UV direction anywhere: the robust fallback (17), or MikkTSpace's default frame (256).
        want = MIKK_DEFAULT if ctx["method"] == "mikktspace" else NO_TEXCOORD_FLAGS
        for r in ctx["rows"]:
            if not check(int(r["flags"]) & want == want, "%s: row %s flags %s, expected %d" % (ctx["label"], r["index"], r["flags"], want)):
                return
    return dict(file=path, expect=[dict(tris=32, verts=25, tex=True)], input_verts=25, valid_input=True, extra=run)


def fx_obj_partial(d):
    nx, ny = 4, 2
    zero = {2, 7}  # vertex numbers (0-based) written with `vn 0 0 0`
    # One material with textures for all faces: the faces without texcoords must not keep
    # a textured material in the export (a texture needs coordinates).
    with open(os.path.join(d, "obj_partial.png"), "wb") as f:
        f.write(bumpy_png())
    with open(os.path.join(d, "obj_partial.mtl"), "w") as f:
        f.write("newmtl bumpy\nKd 0.8 0.7 0.6\nmap_Kd obj_partial.png\nnorm obj_partial.png\n")
    lines = ["# faces in columns 0-1 have texcoords, columns 2-3 do not", "mtllib obj_partial.mtl", "usemtl bumpy"]
    for j in range(ny + 1):
        for i in range(nx + 1):
            lines.append("v %g %g 0" % (i * 0.5, j * 0.5))
    for j in range(ny + 1):
        for i in range(nx + 1):
            lines.append("vt %g %g" % (i / nx, j / ny))
    for v in range((nx + 1) * (ny + 1)):
        lines.append("vn 0 0 0" if v in zero else "vn 0 0 1")
    at = lambda i, j: j * (nx + 1) + i + 1
    for j in range(ny):
        for i in range(nx):
            for tri in [(at(i, j), at(i + 1, j), at(i + 1, j + 1)), (at(i, j), at(i + 1, j + 1), at(i, j + 1))]:
                lines.append("f " + " ".join(("%d/%d/%d" % (v, v, v)) if i < 2 else ("%d//%d" % (v, v)) for v in tri))
    path = os.path.join(d, "obj_partial.obj")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    zero_pos = {(i * 0.5, j * 0.5) for j in range(ny + 1) for i in range(nx + 1) if j * (nx + 1) + i in zero}
    def run(ctx):
        # By position: CSV row i of a mesh is its exported vertex i (mikktspace, welded: the vertex of corner i).
        for mesh in ctx["meshes"]:
            for i, r in enumerate(mesh["rows"]):
                k = mesh["indices"][i] if ctx["method"] == "mikktspace" else i
                p, f = mesh["POSITION"][k], int(r["flags"])
                z = (round(p[0], 6), round(p[1], 6)) in zero_pos
                if not check(bool(f & FACE_NORMAL) == z, "%s: mesh %s vertex %d at %s flags %d: face-normal bit should be %s" % (ctx["label"], mesh["name"], k, p, f, z)):
                    return
    return dict(file=path, expect=[dict(tris=8, verts=9, tex=True), dict(tris=8, verts=9, tex=False)], input_verts=18, valid_input=None, extra=run)


def fx_glb(d):
    g = Gltf()
    m = grid(3, 3, height=0.0, uv_of=lambda i, j: (2 * i / 3, 2 * j / 3))
    m["nor"] = [(0.0, 0.0, 2.0)] * len(m["pos"])  # finite, not unit: the loader normalises
    img = g.image(bumpy_png(), "bumpy")
    mat = normal_map_material(g, image_index=img)
    mesh = add_mesh(g, m, "authored", mat)
    # Authored tangents along +y: the export writes the method's (+x here), not these.
    g.j["meshes"][mesh]["primitives"][0]["attributes"]["TANGENT"] = g.accessor([(0.0, 1.0, 0.0, 1.0)] * len(m["pos"]), 5126, "VEC4")
    g.j["nodes"] = [{"name": "binary", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    g.j["scene"] = 0
    path = os.path.join(d, "binary.glb")
    g.write_glb(path)
    return dict(file=path, expect=[dict(tris=18, verts=16, tex=True)], input_verts=16, valid_input=False, extra=flat_tangent_check((1, 0, 0), 1))


FIXTURES = {"nodes": fx_nodes, "strip_fan": fx_strip_fan, "quantized": fx_quantized, "texcoord1": fx_texcoord1,
            "zero_normals": fx_zero_normals, "uv_degenerate": fx_uv_degenerate, "uv_constant": fx_uv_constant,
            "obj_partial": fx_obj_partial, "glb": fx_glb}


# ------------------------------------------------------------------ reading gsbump's output

def read_model(path):
    """(json, buffer bytes) of a .gltf with a data URI buffer or of a GLB, checking the
    GLB container: magic, version 2, total length, chunk types, 4-byte chunk lengths, the
    JSON chunk padded with spaces and the BIN chunk with zeros."""
    data = open(path, "rb").read()
    if path.endswith(".glb"):
        magic, version, length = struct.unpack_from("<4sII", data, 0)
        check(magic == b"glTF" and version == 2 and length == len(data), "%s: GLB header %r %d %d, file %d bytes" % (path, magic, version, length, len(data)))
        jlen, jtype = struct.unpack_from("<I4s", data, 12)
        check(jtype == b"JSON" and jlen % 4 == 0, "%s: first chunk %r of %d bytes" % (path, jtype, jlen))
        js = data[20:20 + jlen]
        check(js.rstrip(b" ").endswith(b"}"), "%s: JSON chunk not padded with spaces" % path)
        blen, btype = struct.unpack_from("<I4s", data, 20 + jlen)
        check(btype == b"BIN\0" and blen % 4 == 0 and 28 + jlen + blen == len(data), "%s: BIN chunk %r of %d bytes" % (path, btype, blen))
        g = json.loads(js)
        buf = data[28 + jlen:28 + jlen + blen]
        declared = g["buffers"][0]["byteLength"]
        check("uri" not in g["buffers"][0] and declared <= blen < declared + 4 and buf[declared:] == b"\0" * (blen - declared),
              "%s: buffer byteLength %d against a BIN chunk of %d (padding must be zeros)" % (path, declared, blen))
        return g, buf
    g = json.loads(data)
    uri = g["buffers"][0]["uri"]
    check(uri.startswith("data:application/octet-stream;base64,"), "%s: the buffer is not a data URI" % path)
    return g, base64.b64decode(uri.split(",", 1)[1])


def read_accessor(g, buf, i):
    a = g["accessors"][i]
    v = g["bufferViews"][a["bufferView"]]
    n, ct = NCOMP[a["type"]], a["componentType"]
    elem = SIZE[ct] * n
    stride = v.get("byteStride", elem)
    base = v.get("byteOffset", 0) + a.get("byteOffset", 0)
    check(base + stride * (a["count"] - 1) + elem <= v.get("byteOffset", 0) + v["byteLength"], "accessor %d reads past its buffer view" % i)
    out = []
    for k in range(a["count"]):
        out.append(struct.unpack_from("<%d%s" % (n, FMT[ct]), buf, base + k * stride))
    return out


def read_csv(path):
    lines = open(path).read().splitlines()
    head = lines[0].split(",")
    check(head == ["part", "kind", "index", "vertex", "tx", "ty", "tz", "w", "flags"], "%s: header %s" % (path, lines[0]))
    return [dict(zip(head, l.split(","))) for l in lines[1:]]


def is_unit(v):
    return all(math.isfinite(c) for c in v) and abs(math.sqrt(sum(c * c for c in v)) - 1) <= UNIT_TOL


# ------------------------------------------------------------------ the checks

def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def validate(node, files):
    """Runs validate.mjs on the files; returns {file: (errors, report lines)}."""
    p = run([node, os.path.join(HERE, "validate.mjs")] + files)
    reports, cur = {}, None
    for line in p.stdout.splitlines():
        if line.startswith("validate: "):
            name, rest = line[len("validate: "):].rsplit(": ", 1)
            errors = int(rest.split()[0]) if rest.split()[0].isdigit() else -1
            cur = reports[name] = [errors, [line]]
        elif cur is not None:
            cur[1].append(line)
    if p.returncode not in (0, 1) or (p.returncode == 1) != any(r[0] != 0 for r in reports.values()):
        fail("validate.mjs exit %d: %s %s" % (p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
    return reports


def mikk_reference(node, corners, work):
    """The reference MikkTSpace (npm mikktspace, mikk_reference.mjs) on de-indexed corners
    [(P, N, uv)], uv in gsbump's v-up convention; returns 4 floats per corner."""
    src, dst = os.path.join(work, "mikk-in.bin"), os.path.join(work, "mikk-out.bin")
    with open(src, "wb") as f:
        f.write(struct.pack("<I", len(corners)))
        for k, n in ((0, 3), (1, 3), (2, 2)):
            f.write(b"".join(struct.pack("<%df" % n, *c[k]) for c in corners))
    p = run([node, os.path.join(HERE, "mikk_reference.mjs"), src, dst])
    if not check(p.returncode == 0, "mikk_reference.mjs -> exit %d: %s" % (p.returncode, p.stderr[-2000:])):
        return None
    data = open(dst, "rb").read()
    return [struct.unpack_from("<4f", data, 16 * i) for i in range(len(corners))]


def check_mikk_splits(label, m, node, work):
    """Vertices split only where MikkTSpace splits them: the corners of one source vertex
    share a written vertex exactly when the reference gives them the same tangent (bit for
    bit: it computes one per vertex and orientation group), and every written tangent is
    within 0.01 degrees of the reference's with its sign (the reference's default, no
    direction, excepted)."""
    corners = []
    for r, v in zip(m["rows"], m["indices"]):
        p, n, uv = m["POSITION"][v], m["NORMAL"][v], m["TEXCOORD_0"][v]
        corners.append((p, n, (uv[0], 1.0 - uv[1])))  # the copy's v is glTF's 1 - v
    ref = mikk_reference(node, corners, work)
    if ref is None:
        return
    by_vertex = {}
    for c, r in enumerate(m["rows"]):
        by_vertex.setdefault(int(r["vertex"]), []).append(c)
    wrong_split = worst = 0
    for v, cs in by_vertex.items():
        ours = {}
        theirs = {}
        for c in cs:
            ours.setdefault(m["indices"][c], set()).add(c)
            theirs.setdefault(tuple(f32(x) for x in ref[c]), set()).add(c)
        if sorted(map(sorted, ours.values())) != sorted(map(sorted, theirs.values())):
            wrong_split += 1
    for c, r in enumerate(m["rows"]):
        t, rt = m["TANGENT"][m["indices"][c]], ref[c]
        if norm(rt[:3]) < 0.5 or (tuple(rt[:3]) == (1.0, 0.0, 0.0) and rt[3] == -1.0):
            continue  # the reference gives no direction here
        ang = math.degrees(math.atan2(norm(cross(t[:3], rt[:3])), dot(t[:3], rt[:3])))
        worst = max(worst, ang)
        if not check(ang <= 0.01 and t[3] == rt[3], "%s: corner %d tangent %s, the reference's %s (%.4g deg)" % (label, c, t, rt, ang)):
            break
    check(wrong_split == 0, "%s: %d source vertices split otherwise than MikkTSpace splits them" % (label, wrong_split))
    print("ok: %s: %d corners, %d written vertices for %d source vertices, split as MikkTSpace splits; largest angle to the reference %.3g deg"
          % (label, len(corners), len(m["POSITION"]), len(by_vertex), worst))


def check_export(fx, method, fmt, backend, out, stdout, node=None):
    label = "%s %s %s%s" % (os.path.basename(fx["file"]), method, fmt, " " + backend if backend else "")
    model_path, csv_path = out + "." + fmt, out + ".csv"
    other = out + (".gltf" if fmt == "glb" else ".glb")
    check(not os.path.exists(other), "%s: %s written too" % (label, other))
    rows = read_csv(csv_path)
    g, buf = read_model(model_path)
    per_corner = method != "cpu-smooth"
    welded = method == "mikktspace"  # per corner, the copy merges a vertex's corners with equal tangents
    check(all(r["kind"] == ("corner" if per_corner else "vertex") for r in rows), "%s: CSV kinds" % label)
    for r in rows:
        t = [float(r[k]) for k in ("tx", "ty", "tz")]
        if not check(is_unit(t) and r["w"] in ("1", "-1") and r["flags"].isdigit(), "%s: CSV row %s: tangent %s w %s flags %s" % (label, r, t, r["w"], r["flags"])):
            break
    # Scene: one node per mesh, no transforms, every node in scene 0.
    meshes = g.get("meshes", [])
    check(g.get("scene") == 0 and sorted(g["scenes"][0]["nodes"]) == list(range(len(g["nodes"]))) and len(g["nodes"]) == len(meshes),
          "%s: scene 0 does not list one node per mesh" % label)
    check(all(set(n) <= {"name", "mesh"} for n in g["nodes"]), "%s: exported nodes carry transforms: %s" % (label, g["nodes"]))
    check(len(meshes) == len(fx["expect"]), "%s: %d meshes, expected %d (one per instance)" % (label, len(meshes), len(fx["expect"])))
    for v in g["bufferViews"]:
        check(v.get("byteOffset", 0) % 4 == 0, "%s: buffer view at offset %d" % (label, v.get("byteOffset", 0)))
    got, decoded = [], []
    by_part = {}
    for r in rows:
        by_part.setdefault(int(r["part"]), []).append(r)
    check(sorted(by_part) == list(range(len(meshes))), "%s: CSV parts %s for %d meshes" % (label, sorted(by_part), len(meshes)))
    total_verts = 0
    for mi, mesh in enumerate(meshes):
        check(len(mesh["primitives"]) == 1, "%s: mesh %d has %d primitives" % (label, mi, len(mesh["primitives"])))
        prim = mesh["primitives"][0]
        at = prim["attributes"]
        check(prim.get("mode", 4) == 4 and {"POSITION", "NORMAL", "TANGENT"} <= set(at), "%s: mesh %d attributes %s" % (label, mi, sorted(at)))
        for name, target in [(k, 34962) for k in at] + [("indices", 34963)]:
            acc = prim["indices"] if name == "indices" else at[name]
            check(g["bufferViews"][g["accessors"][acc]["bufferView"]].get("target") == target, "%s: mesh %d %s view target" % (label, mi, name))
        pa = g["accessors"][at["POSITION"]]
        check("min" in pa and "max" in pa, "%s: mesh %d POSITION without min/max" % (label, mi))
        m = {k: read_accessor(g, buf, at[k]) for k in at}
        m["indices"] = [i[0] for i in read_accessor(g, buf, prim["indices"])]
        m["name"] = mesh.get("name", "")
        m["rows"] = by_part.get(mi, [])
        nv, tris = len(m["POSITION"]), len(m["indices"]) // 3
        total_verts += nv
        check(len(m["indices"]) % 3 == 0 and all(0 <= i < nv for i in m["indices"]), "%s: mesh %d indices" % (label, mi))
        if per_corner and not welded:
            check(m["indices"] == list(range(nv)), "%s: mesh %d is not unwelded (one vertex per corner)" % (label, mi))
        # Per corner, the vertex count is 3 per triangle (checked above); per vertex, the source's.
        got.append((tris, None if per_corner else nv, "TEXCOORD_0" in at))
        for k in ("NORMAL", "TANGENT"):
            bad = [i for i, v in enumerate(m[k]) if not is_unit(v[:3])]
            check(not bad, "%s: mesh %d %s not unit and finite at %s: %s" % (label, mi, k, bad[:5], [m[k][i] for i in bad[:3]]))
        check(all(t[3] in (1.0, -1.0) for t in m["TANGENT"]), "%s: mesh %d TANGENT w not +-1" % (label, mi))
        # The CSV is the TANGENT accessor, bit for bit (welded: row c is the tangent of corner c's vertex).
        want = [tuple(f32(float(r[k])) for k in ("tx", "ty", "tz", "w")) for r in m["rows"]]
        written = [tuple(m["TANGENT"][i]) for i in m["indices"]] if welded else [tuple(t) for t in m["TANGENT"]]
        check(want == written, "%s: mesh %d CSV and TANGENT differ" % (label, mi))
        check([int(r["index"]) for r in m["rows"]] == list(range(len(m["indices"]) if welded else nv)), "%s: mesh %d CSV index column" % (label, mi))
        if welded:
            # One written vertex per (source vertex, tangent): no more, no fewer.
            pairs = {(int(r["vertex"]), want[c]) for c, r in enumerate(m["rows"])}
            check(len(pairs) == nv, "%s: mesh %d has %d vertices for %d distinct (vertex, tangent) pairs" % (label, mi, nv, len(pairs)))
            check(all(int(r["flags"]) & ~(MIKK_DEFAULT | FACE_NORMAL | NO_TEXCOORD_FLAGS) == 0 for r in m["rows"]),
                  "%s: mesh %d: mikktspace rows with flags other than mikk-default (256), face-normal, no-texcoords" % (label, mi))
            for c, r in enumerate(m["rows"]):
                default = want[c] == (1.0, 0.0, 0.0, -1.0)
                if "TEXCOORD_0" in at and not check(bool(int(r["flags"]) & MIKK_DEFAULT) == default,
                                                    "%s: mesh %d corner %d: tangent %s with flags %s (256 marks the default frame, and only it)"
                                                    % (label, mi, c, want[c], r["flags"])):
                    break
            if node and "TEXCOORD_0" in at:
                check_mikk_splits("%s mesh %d" % (label, mi), m, node, os.path.dirname(out))
        # Counter-clockwise: every triangle's face normal on the side of its normals.
        for t in range(tris):
            p = [m["POSITION"][m["indices"][3 * t + c]] for c in range(3)]
            n = [m["NORMAL"][m["indices"][3 * t + c]] for c in range(3)]
            f = cross(sub(p[1], p[0]), sub(p[2], p[0]))
            if norm(f) > 1e-9 and not check(dot(f, add(add(n[0], n[1]), n[2])) > 0, "%s: mesh %d triangle %d is clockwise about its normals" % (label, mi, t)):
                break
        # A mesh without texcoords: the fallback frame everywhere, flagged.
        if "TEXCOORD_0" not in at:
            check(all(int(r["flags"]) & NO_TEXCOORD_FLAGS == NO_TEXCOORD_FLAGS for r in m["rows"]), "%s: mesh %d has no texcoords but rows without flags 17" % (label, mi))
            mat = g["materials"][prim["material"]] if "material" in prim else {}
            check("normalTexture" not in mat and "baseColorTexture" not in mat.get("pbrMetallicRoughness", {}),
                  "%s: mesh %d without texcoords has a textured material" % (label, mi))
        decoded.append(m)
    want_counts = sorted(((e["tris"], None if per_corner else e["verts"], e["tex"]) for e in fx["expect"]), key=repr)
    check(sorted(got, key=repr) == want_counts, "%s: meshes (triangles, vertices, texcoords) %s, expected %s" % (label, sorted(got), want_counts))
    # Placement: world-space positions and normals of the instances the fixture places.
    for e in fx["expect"]:
        if "world" not in e:
            continue
        mine = [m for m in decoded if m["name"].split("/")[0] == e["node"]]
        if not check(len(mine) == 1, "%s: no single exported mesh named after node %s: %s" % (label, e["node"], [m["name"] for m in decoded])):
            continue
        m = mine[0]
        nm = normal_matrix(e["world"])
        src_p = [apply_point(e["world"], p) for p in e["src"]["pos"]]
        src_n = [apply_normal(nm, n) for n in e["src"]["nor"]]
        for k, p in enumerate(m["POSITION"]):
            # Some source vertex placed here with this normal (box corners share positions).
            near = [s for s in range(len(src_p)) if norm(sub(src_p[s], p)) <= 1e-5 * (1 + norm(src_p[s]))]
            if not check(any(norm(sub(src_n[s], m["NORMAL"][k])) <= 1e-5 for s in near),
                         "%s: node %s vertex %d at %s normal %s; expected one of %s" % (label, e["node"], k, p, m["NORMAL"][k],
                                                                                      [(src_p[s], src_n[s]) for s in near] or "no vertex there")):
                break
    # "wrote N vertices in M meshes ... (input K vertices ...)"
    check(("wrote %d vert" % total_verts) in stdout and ("(input %d vert" % fx["input_verts"]) in stdout,
          "%s: the summary line should say %d vertices written, %d input: %s" % (label, total_verts, fx["input_verts"], stdout.strip()))
    if fx.get("extra"):
        fx["extra"]({"label": label, "rows": rows, "meshes": decoded, "per_corner": per_corner, "method": method})


def fixture_group(gsbump, name, backends, node, work):
    fx = FIXTURES[name](work)
    print("fixture:", fx["file"])
    if fx.get("valid_input"):
        rep = validate(node, [fx["file"]])
        for r in rep.values():
            print("\n".join(r[1]))
        check(all(r[0] == 0 for r in rep.values()), "the fixture itself does not validate (the test's own file is wrong)")
    outputs = []
    for method in METHODS:
        for be in (backends if method.startswith("gs") else [None]):
            for fmt in ("glb", "gltf"):
                out = os.path.join(work, "out-%s-%s%s" % (method, fmt, "-" + be if be else ""))
                cmd = [gsbump, "tangents", fx["file"], "--method", method, "--out", out + "." + fmt, "--csv", out + ".csv"] + (
                    ["--backend", be] if be else [])
                p = run(cmd)
                if not check(p.returncode == 0, "%s -> exit %d: %s" % (" ".join(cmd), p.returncode, (p.stderr + p.stdout).strip()[-3000:])):
                    continue
                print("ok: %s\n    %s" % (" ".join(cmd[1:]), p.stdout.strip().replace("\n", "\n    ")))
                try:
                    check_export(fx, method, fmt, be, out, p.stdout, node)
                except Exception as e:  # a missing or unreadable output is one failure, not the end of the run
                    fail("%s: reading the output failed: %r" % (" ".join(cmd[1:]), e))
                if os.path.exists(out + "." + fmt):
                    outputs.append(out + "." + fmt)
    if outputs:
        rep = validate(node, outputs)
        for f in outputs:
            r = rep.get(f)
            if not check(r is not None, "validator: no report for %s" % f):
                continue
            print("\n".join(r[1]))
            check(r[0] == 0, "validator: %d errors in %s" % (r[0], f))
    for be in backends:
        cmd = [gsbump, "compare", "--mesh", fx["file"], "--backend", be]
        p = run(cmd)
        if check(p.returncode == 0, "%s -> exit %d:\n%s%s" % (" ".join(cmd), p.returncode, p.stdout[-4000:], p.stderr[-2000:])):
            print("ok: %s -> 0" % " ".join(cmd[1:]))


def no_texcoords_group(gsbump, work):
    g = Gltf()
    m = grid(2, 2)
    add_mesh(g, m, "bare", uv_sets=[])
    g.j["nodes"] = [{"name": "bare", "mesh": 0}]
    g.j["scenes"] = [{"nodes": [0]}]
    gl = os.path.join(work, "nouv.gltf")
    g.write_gltf(gl)
    obj = os.path.join(work, "nouv.obj")
    with open(obj, "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n")
    for src in (gl, obj):
        for method in METHODS:
            out = os.path.join(work, "nouv-" + method)
            p = run([gsbump, "tangents", src, "--method", method, "--out", out + ".glb"])
            last = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ""
            check(p.returncode == 2 and "error:" in last and "no-texcoords" in last, "tangents %s --method %s -> exit %d, last stderr line %r"
                  % (os.path.basename(src), method, p.returncode, last))
            check(not any(os.path.exists(out + e) for e in (".glb", ".csv", ".gltf")), "tangents %s wrote a file" % src)
            if p.returncode == 2:
                print("ok: tangents %s --method %s -> 2: %s" % (os.path.basename(src), method, last))


def small_obj(work):
    path = os.path.join(work, "small.obj")
    with open(path, "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")
    return path


def out_names_group(gsbump, work):
    src = small_obj(work)
    # --out names the model; the CSV only with --csv.
    for args, files in [(["a.glb"], ["a.glb"]), (["b.gltf"], ["b.gltf"]), (["d"], ["d.gltf"]), (["f.glb", "--csv", "f.csv"], ["f.csv", "f.glb"])]:
        cmd = [gsbump, "tangents", src, "--method", "cpu", "--out", os.path.join(work, args[0])] + [os.path.join(work, a) if a.endswith(".csv") else a for a in args[1:]]
        p = run(cmd)
        check(p.returncode == 0, "%s -> exit %d: %s" % (" ".join(args), p.returncode, p.stderr))
        left = sorted(f for f in os.listdir(work) if f.startswith(args[0].split(".")[0] + "."))
        if check(left == sorted(files), "--out %s wrote %s, expected %s" % (" ".join(args), left, sorted(files))):
            print("ok: --out %s -> %s" % (" ".join(args), " ".join(sorted(files))))
    # --out FILE.csv is refused, naming --csv; so is --csv naming the model file.
    p = run([gsbump, "tangents", src, "--method", "cpu", "--out", os.path.join(work, "c.csv")])
    check(p.returncode == 2 and "--csv" in p.stderr and not any(f.startswith("c.") for f in os.listdir(work)),
          "--out c.csv -> exit %d: %s" % (p.returncode, p.stderr))
    p = run([gsbump, "tangents", src, "--method", "cpu", "--out", os.path.join(work, "g.glb"), "--csv", os.path.join(work, "g.glb")])
    check(p.returncode == 2 and "same file" in p.stderr, "--csv naming the --out file -> exit %d: %s" % (p.returncode, p.stderr))
    # Both or neither: an unwritable CSV leaves no model.
    os.mkdir(os.path.join(work, "e.csv"))
    p = run([gsbump, "tangents", src, "--method", "cpu", "--out", os.path.join(work, "e.glb"), "--csv", os.path.join(work, "e.csv")])
    check(p.returncode == 2 and not os.path.exists(os.path.join(work, "e.glb")), "--out e.glb --csv e.csv (a directory) -> exit %d, e.glb %s"
          % (p.returncode, os.path.exists(os.path.join(work, "e.glb"))))


def validator_group(gsbump, node, work):
    src = small_obj(work)
    out = os.path.join(work, "good")
    for fmt in ("gltf", "glb"):
        p = run([gsbump, "tangents", src, "--method", "cpu", "--out", out + "." + fmt])
        check(p.returncode == 0, "tangents -> exit %d: %s" % (p.returncode, p.stderr))
    rep = validate(node, [out + ".gltf", out + ".glb"])
    check(all(r[0] == 0 for r in rep.values()) and len(rep) == 2, "the good exports do not validate: %s" % rep)
    # Broken copies: POSITION claims more elements than its buffer view holds; a GLB whose
    # header declares more bytes than the file has.
    g = json.load(open(out + ".gltf"))
    g["accessors"][g["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]["count"] += 100
    bad_gltf = os.path.join(work, "bad-accessor.gltf")
    json.dump(g, open(bad_gltf, "w"))
    data = bytearray(open(out + ".glb", "rb").read())
    struct.pack_into("<I", data, 8, len(data) + 64)
    bad_glb = os.path.join(work, "bad-length.glb")
    open(bad_glb, "wb").write(bytes(data))
    p = run([node, os.path.join(HERE, "validate.mjs"), bad_gltf, bad_glb])
    print(p.stdout)
    check(p.returncode == 1, "validate.mjs on broken files -> exit %d, expected 1" % p.returncode)
    for f in (bad_gltf, bad_glb):
        check(("validate: %s: 0 errors" % f) not in p.stdout, "the validator found no error in %s" % f)
    check("GLB_LENGTH_MISMATCH" in p.stdout, "the validator did not name GLB_LENGTH_MISMATCH for the GLB whose header lies")
    check("ACCESSOR_TOO_LONG" in p.stdout, "the validator did not name ACCESSOR_TOO_LONG for the accessor past its buffer view")


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        print(__doc__)
        return 2
    gsbump, group = os.path.abspath(args[0]), args[1]
    backends = os.environ.get("GSBUMP_EXPORT_BACKENDS", "egl,osmesa")
    node = shutil.which("node") or "/usr/bin/node"
    rest = args[2:]
    while rest:
        if rest[0] == "--backends" and len(rest) > 1:
            backends, rest = rest[1], rest[2:]
        elif rest[0] == "--node" and len(rest) > 1:
            node, rest = rest[1], rest[2:]
        else:
            print("unknown argument", rest[0])
            return 2
    backends = [b for b in backends.split(",") if b]
    if group not in FIXTURES and group not in ("no_texcoords", "out_names", "validator"):
        print("unknown group", group)
        return 2
    needs_validator = group not in ("no_texcoords", "out_names")
    if needs_validator and not os.path.isdir(os.path.join(HERE, "..", "node_modules", "gltf-validator")):
        print("FAIL: tests/node_modules/gltf-validator is missing: run `bash scripts/bootstrap.sh test` "
              "(or `npm ci --prefix tests`) to install the pinned glTF-Validator")
        return 1
    with tempfile.TemporaryDirectory(prefix="gsbump-export-") as work:
        if group in FIXTURES:
            fixture_group(gsbump, group, backends, node, work)
        elif group == "no_texcoords":
            no_texcoords_group(gsbump, work)
        elif group == "out_names":
            out_names_group(gsbump, work)
        else:
            validator_group(gsbump, node, work)
    if failures:
        print("%d failure(s)" % len(failures))
        return 1
    print("ok:", group)
    return 0


if __name__ == "__main__":
    sys.exit(main())
