#!/usr/bin/env python3
"""Writes gsbump's corpus of mesh files shaped like other tools' output.

    make_corpus.py DIR

DIR/good/ holds files every backend and size must pass `gsbump compare` on; each one has
a quirk that exporters produce (docs/equivalence.md, "The corpus"):

  box-no-texcoords.obj     a whole mesh without texcoords or normals (normals computed smooth)
  box-flat-no-uv.obj       the same with a normal per face
  house-partial-uv.obj     walls with orthogonal UVs, a roof with sheared UVs, a chimney without texcoords
  normals-mixed.obj        one object with normals, one without
  zero-nan-normals.obj     zero-length and NaN normals (replaced by face normals)
  equal-texcoords.obj      every corner at the same texcoord
  collapsed.obj            index-collapsed, zero-area (collinear) and coincident-corner triangles
  mirrored-seam.obj        a mirrored UV island welded along its seam, and a seam left open
  many-parts.obj/.mtl      36 small parts, 12 materials
  latin1-names.obj/.mtl    group and material names in Latin-1 (Terraindæk, Glasrude_grå)
  uv-sliver.obj            needle triangles in UV space, one whose det sign float32 cannot settle
  uv-sphere.obj            a UV sphere: pole fans with collapsed UVs, a seam, smooth normals
  strips-fans.gltf         glTF TRIANGLE_STRIP and TRIANGLE_FAN primitives
  mirrored-nodes.gltf      one mesh placed by a node and by a mirroring node (scale -1)
  multi-primitive.glb      two primitives, one without TEXCOORD_0, a normal texture
  placed-scene.gltf        a node tree with non-uniform scale and rotation, several meshes

DIR/refused/ holds files the loader must refuse with a named error (the batch's refusals):

  bad-index.obj            a face index past the vertex list (index-range)
  not-utf8.gltf            a glTF whose JSON holds a Latin-1 byte (encoding)
  empty.obj                no faces at all (empty)

Everything is written from this script alone (no download, no tool of another project).
"""
import base64
import json
import math
import os
import struct
import sys
import zlib


def write(path, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(path, mode) as f:
        f.write(data)


# ---------------------------------------------------------------- OBJ


def box_obj(with_normals):
    v = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    faces = [((0, 3, 2, 1), (0, 0, -1)), ((4, 5, 6, 7), (0, 0, 1)), ((0, 1, 5, 4), (0, -1, 0)),
             ((2, 3, 7, 6), (0, 1, 0)), ((1, 2, 6, 5), (1, 0, 0)), ((0, 4, 7, 3), (-1, 0, 0))]
    out = ["# a box as a modeller exports it before UV unwrapping\n"]
    out += ["v %g %g %g\n" % p for p in v]
    if with_normals:
        out += ["vn %g %g %g\n" % n for _, n in faces]
    for i, (q, _) in enumerate(faces):
        out.append("f " + " ".join(("%d//%d" % (a + 1, i + 1)) if with_normals else str(a + 1) for a in q) + "\n")
    return "".join(out)


def house_obj():
    # Walls: a unit cube's four sides, each mapped 1:1 (orthogonal UVs, flat normals).
    # Roof: two slopes mapped with a shear. Chimney: faces without vt.
    out = ["# house: walls textured, roof sheared, chimney untextured\nmtllib house.mtl\n"]
    verts, uvs, nors = [], [], []

    def v(p):
        verts.append(p)
        return len(verts)

    def t(uv):
        uvs.append(uv)
        return len(uvs)

    def n(d):
        nors.append(d)
        return len(nors)

    faces = []  # (group, [(vi, ti or None, ni)])
    walls = [((0, 0, 1), [(-1, 0, 1), (1, 0, 1), (1, 2, 1), (-1, 2, 1)]),
             ((1, 0, 0), [(1, 0, 1), (1, 0, -1), (1, 2, -1), (1, 2, 1)]),
             ((0, 0, -1), [(1, 0, -1), (-1, 0, -1), (-1, 2, -1), (1, 2, -1)]),
             ((-1, 0, 0), [(-1, 0, -1), (-1, 0, 1), (-1, 2, 1), (-1, 2, -1)])]
    for normal, quad in walls:
        ni = n(normal)
        corners = [(v(p), t(uv), ni) for p, uv in zip(quad, [(0, 0), (1, 0), (1, 1), (0, 1)])]
        faces.append(("walls", corners))
    for side in (1, -1):
        ni = n((0, 0.7071, 0.7071 * side))
        quad = [(-1, 2, side), (1, 2, side), (1, 3, 0), (-1, 3, 0)] if side > 0 else [(1, 2, -1), (-1, 2, -1), (-1, 3, 0), (1, 3, 0)]
        shear = [(0, 0), (2, 0), (2.6, 1), (0.6, 1)]
        faces.append(("roof", [(v(p), t(uv), ni) for p, uv in zip(quad, shear)]))
    for normal, quad in [((0, 0, 1), [(0.4, 2.2, 0.6), (0.7, 2.2, 0.6), (0.7, 3.4, 0.6), (0.4, 3.4, 0.6)]),
                         ((1, 0, 0), [(0.7, 2.2, 0.6), (0.7, 2.2, 0.3), (0.7, 3.4, 0.3), (0.7, 3.4, 0.6)])]:
        ni = n(normal)
        faces.append(("chimney", [(v(p), None, ni) for p in quad]))
    out += ["v %g %g %g\n" % p for p in verts]
    out += ["vt %g %g\n" % uv for uv in uvs]
    out += ["vn %g %g %g\n" % d for d in nors]
    group = None
    for g, corners in faces:
        if g != group:
            out.append("g %s\nusemtl %s\n" % (g, g))
            group = g
        out.append("f " + " ".join("%d/%s/%d" % (a, "" if b is None else b, c) for a, b, c in corners) + "\n")
    return "".join(out)


def house_mtl():
    return "".join("newmtl %s\nKd %s\n" % (m, c) for m, c in [("walls", "0.8 0.7 0.6"), ("roof", "0.6 0.2 0.1"), ("chimney", "0.4 0.4 0.4")])


def grid(nx, ny, f, uvf=None):
    """Vertices of an (nx+1) x (ny+1) grid of f(u, v) -> (x, y, z), quads as index lists."""
    verts, uvs, quads = [], [], []
    for j in range(ny + 1):
        for i in range(nx + 1):
            u, w = i / nx, j / ny
            verts.append(f(u, w))
            uvs.append(uvf(u, w) if uvf else (u, w))
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            quads.append((a, a + 1, a + nx + 2, a + nx + 1))
    return verts, uvs, quads


def normals_mixed_obj():
    out = ["# two objects: the first with normals, the second without\n"]
    v1, t1, q1 = grid(4, 4, lambda u, w: (2 * u - 1, 2 * w - 1, 0.2 * math.sin(3 * u)))
    v2, t2, q2 = grid(4, 4, lambda u, w: (2 * u - 1, 2 * w - 1, -0.6 + 0.2 * math.cos(3 * w)))
    out += ["v %.6f %.6f %.6f\n" % p for p in v1 + v2]
    out += ["vt %.6f %.6f\n" % t for t in t1 + t2]
    for p in v1:
        d = -0.6 * math.cos(3 * (p[0] + 1) / 2)
        l = math.sqrt(d * d + 1)
        out.append("vn %.6f 0 %.6f\n" % (d / l, 1 / l))
    out.append("o with_normals\n")
    for q in q1:
        out.append("f " + " ".join("%d/%d/%d" % (a + 1, a + 1, a + 1) for a in q) + "\n")
    out.append("o without_normals\n")
    base = len(v1)
    for q in q2:
        out.append("f " + " ".join("%d/%d" % (a + 1 + base, a + 1 + base) for a in q) + "\n")
    return "".join(out)


def zero_nan_normals_obj():
    v, t, q = grid(6, 6, lambda u, w: (2 * u - 1, 2 * w - 1, 0.3 * math.sin(2 * u + w)))
    out = ["# normals an exporter wrote as zero or NaN\n"]
    out += ["v %.6f %.6f %.6f\n" % p for p in v]
    out += ["vt %.6f %.6f\n" % x for x in t]
    for k in range(len(v)):
        out.append("vn 0 0 0\n" if k % 7 == 3 else "vn nan nan nan\n" if k % 11 == 5 else "vn 0 0 1\n")
    out += ["f " + " ".join("%d/%d/%d" % (a + 1, a + 1, a + 1) for a in quad) + "\n" for quad in q]
    return "".join(out)


def equal_texcoords_obj():
    v, _, q = grid(4, 4, lambda u, w: (2 * u - 1, 2 * w - 1, 0.25 * u * w))
    out = ["# every corner at one texcoord (a constant-colour UV layout)\n"]
    out += ["v %.6f %.6f %.6f\n" % p for p in v]
    out.append("vt 0.5 0.5\nvn 0 0 1\n")
    out += ["f " + " ".join("%d/1/1" % (a + 1) for a in quad) + "\n" for quad in q]
    return "".join(out)


def collapsed_obj():
    v, t, q = grid(4, 4, lambda u, w: (2 * u - 1, 2 * w - 1, 0.1 * u))
    out = ["# good quads, then triangles exporters leave behind\n"]
    out += ["v %.6f %.6f %.6f\n" % p for p in v]
    out += ["vt %.6f %.6f\n" % x for x in t]
    out.append("vn 0 0 1\nvn 0.6 0 0.8\nvn 0 0.6 0.8\n")
    out += ["f " + " ".join("%d/%d/1" % (a + 1, a + 1) for a in quad) + "\n" for quad in q]
    n = len(v)
    # Index-collapsed: two corners the same vertex.
    out.append("f 1/1/1 1/1/1 2/2/1\n")
    # Zero area with distinct positions: three collinear points on the grid's bottom row.
    out.append("f 1/1/1 2/2/1 3/3/1\n")
    # Two corners with the same position and texcoord but different normals.
    out.append("f 7/7/1 7/7/2 8/8/3\n")
    # Fully collapsed: one vertex three times.
    out.append("f %d/%d/1 %d/%d/1 %d/%d/1\n" % (n, n, n, n, n, n))
    return "".join(out)


def mirrored_seam_obj():
    # Left half mapped u = 0..1, right half mirrored (u = 1..0), welded at x = 0; a second
    # strip whose seam is left open (duplicated vertices with their own texcoords).
    out = ["# a mirrored UV island welded along its seam, and an open seam\n"]
    verts, uvs = [], []
    nx, ny = 8, 4
    for j in range(ny + 1):
        for i in range(nx + 1):
            x = 2 * i / nx - 1
            verts.append((x, 2 * j / ny - 1, 0.15 * math.cos(2 * x)))
            uvs.append((1 - abs(x), j / ny))
    out += ["v %.6f %.6f %.6f\n" % p for p in verts]
    out += ["vt %.6f %.6f\n" % x for x in uvs]
    faces = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            faces.append((a, a + 1, a + nx + 2, a + nx + 1))
    out += ["f " + " ".join("%d/%d" % (k + 1, k + 1) for k in quad) + "\n" for quad in faces]
    # The open seam: a half cylinder whose last column repeats the first's positions.
    base_v, base_t = len(verts), len(uvs)
    cyl, cuv = [], []
    m = 8
    for j in range(3):
        for i in range(m + 1):
            a = math.pi * i / m
            cyl.append((math.cos(a), -1 + j, 1.5 + math.sin(a)))
            cuv.append((i / m, j / 2))
    out += ["v %.6f %.6f %.6f\n" % p for p in cyl]
    out += ["vt %.6f %.6f\n" % x for x in cuv]
    out.append("g open_seam\n")
    for j in range(2):
        for i in range(m):
            a = j * (m + 1) + i
            quad = (a, a + m + 1, a + m + 2, a + 1)
            out.append("f " + " ".join("%d/%d" % (base_v + k + 1, base_t + k + 1) for k in quad) + "\n")
    return "".join(out)


def cube_at(cx, cy, cz, s, vbase, tbase):
    corners = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    vs = ["v %.5f %.5f %.5f\n" % (cx + s * a, cy + s * b, cz + s * c) for a, b, c in corners]
    ts = ["vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"]
    fs = ["f " + " ".join("%d/%d" % (vbase + q[k] + 1, tbase + k + 1) for k in range(4)) + "\n" for q in quads]
    return vs, ts, fs


def many_parts_obj():
    out = ["# 36 small parts, 12 materials (a kit-bashed scene)\nmtllib many-parts.mtl\n"]
    body = []
    vbase = tbase = 0
    for k in range(36):
        vs, ts, fs = cube_at((k % 6) * 0.5 - 1.25, (k // 6) * 0.5 - 1.25, 0.1 * (k % 3), 0.18, vbase, tbase)
        out += vs + ts
        body.append("o part_%02d\nusemtl m%02d\n" % (k, k % 12))
        body += fs
        vbase += 8
        tbase += 4
    return "".join(out + body)


def many_parts_mtl():
    return "".join("newmtl m%02d\nKd %.2f %.2f %.2f\nKs 0.2 0.2 0.2\nNs %d\n" % (k, 0.3 + 0.05 * k, 0.8 - 0.04 * k, 0.5, 8 + 4 * k)
                   for k in range(12))


def latin1_obj():
    head = "# names written by a tool that saves Latin-1\nmtllib latin1-names.mtl\n".encode("ascii")
    v, t, q = grid(3, 3, lambda u, w: (2 * u - 1, 0.2 * u * w, 2 * w - 1))
    body = "".join("v %.6f %.6f %.6f\n" % p for p in v) + "".join("vt %.6f %.6f\n" % x for x in t) + "vn 0 1 0\n"
    faces = "".join("f " + " ".join("%d/%d/1" % (a + 1, a + 1) for a in quad) + "\n" for quad in q)
    return head + body.encode("ascii") + "g Terraindæk\nusemtl Glasrude_grå\n".encode("latin-1") + faces.encode("ascii")


def latin1_mtl():
    return "newmtl Glasrude_grå\nKd 0.5 0.6 0.7\n".encode("latin-1")


def uv_sliver_obj():
    out = ["# needle triangles in UV space (an unwrap that squeezed a strip to a line)\n"]
    pts = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0, 0, 0.3)]
    uvs = [(0, 0), (1, 0), (1, 1e-7), (0, 3e-7), (0.5, 2e-7)]
    out += ["v %g %g %g\n" % p for p in pts]
    out += ["vt %.9g %.9g\n" % x for x in uvs]
    out.append("vn 0 0 1\n")
    for f in [(1, 2, 5), (2, 3, 5), (3, 4, 5), (4, 1, 5)]:
        out.append("f " + " ".join("%d/%d/1" % (a, a) for a in f) + "\n")
    return "".join(out)


def uv_sphere_obj():
    out = ["# a UV sphere as modellers make it: pole fans, a seam, smooth normals\n"]
    nu, nv = 16, 8
    verts, uvs, nors = [], [], []
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu + 1):
            ph = 2 * math.pi * i / nu
            p = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            verts.append(p)
            nors.append(p)
            uvs.append((i / nu, 1 - j / nv))
    out += ["v %.6f %.6f %.6f\n" % p for p in verts]
    out += ["vt %.6f %.6f\n" % x for x in uvs]
    out += ["vn %.6f %.6f %.6f\n" % n for n in nors]
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i
            b, c, d = a + 1, a + nu + 2, a + nu + 1
            if j != 0:
                out.append("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a + 1, a + 1, a + 1, b + 1, b + 1, b + 1, c + 1, c + 1, c + 1))
            if j != nv - 1:
                out.append("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a + 1, a + 1, a + 1, c + 1, c + 1, c + 1, d + 1, d + 1, d + 1))
    return "".join(out)


# ---------------------------------------------------------------- glTF


def png_rgba(w, h, pixel):
    raw = b"".join(b"\x00" + b"".join(bytes(pixel(x, y)) for x in range(w)) for y in range(h))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def bumps(x, y):
    # A tangent-space normal map of round bumps, 32x32.
    dx, dy = math.sin(x / 32 * 4 * math.pi) * 0.4, math.cos(y / 32 * 4 * math.pi) * 0.4
    l = math.sqrt(dx * dx + dy * dy + 1)
    return (int(round((dx / l * 0.5 + 0.5) * 255)), int(round((dy / l * 0.5 + 0.5) * 255)), int(round((1 / l * 0.5 + 0.5) * 255)), 255)


class Gltf:
    """A glTF 2.0 document with one buffer, built accessor by accessor."""

    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0", "generator": "gsbump tests/corpus"}, "buffers": [], "bufferViews": [],
                    "accessors": [], "meshes": [], "nodes": [], "scenes": [{"nodes": []}], "scene": 0}

    def accessor(self, values, kind, comp=5126, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        fmt = {5126: "f", 5123: "H", 5125: "I"}[comp]
        n = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[kind]
        flat = [c for v in values for c in (v if n > 1 else (v,))]
        offset = len(self.bin)
        self.bin += struct.pack("<%d%s" % (len(flat), fmt), *flat)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(self.bin) - offset}
        if target:
            view["target"] = target
        self.doc["bufferViews"].append(view)
        acc = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": comp, "count": len(values), "type": kind}
        if kind == "VEC3" and comp == 5126:
            acc["min"] = [min(v[k] for v in values) for k in range(3)]
            acc["max"] = [max(v[k] for v in values) for k in range(3)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def primitive(self, pos, nor=None, uv=None, idx=None, mode=4, material=None):
        attrs = {"POSITION": self.accessor(pos, "VEC3", target=34962)}
        if nor:
            attrs["NORMAL"] = self.accessor(nor, "VEC3", target=34962)
        if uv:
            attrs["TEXCOORD_0"] = self.accessor(uv, "VEC2", target=34962)
        p = {"attributes": attrs, "mode": mode}
        if idx is not None:
            p["indices"] = self.accessor(idx, "SCALAR", 5123, target=34963)
        if material is not None:
            p["material"] = material
        return p

    def mesh(self, name, primitives):
        self.doc["meshes"].append({"name": name, "primitives": primitives})
        return len(self.doc["meshes"]) - 1

    def node(self, root=True, **kw):
        self.doc["nodes"].append(kw)
        if root:
            self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)
        return len(self.doc["nodes"]) - 1

    def normal_material(self, name):
        self.doc.setdefault("images", []).append(
            {"uri": "data:image/png;base64," + base64.b64encode(png_rgba(32, 32, bumps)).decode("ascii")})
        self.doc.setdefault("textures", []).append({"source": len(self.doc["images"]) - 1})
        self.doc.setdefault("materials", []).append({"name": name, "normalTexture": {"index": len(self.doc["textures"]) - 1}})
        return len(self.doc["materials"]) - 1

    def gltf(self):
        d = dict(self.doc)
        d["buffers"] = [{"byteLength": len(self.bin), "uri": "data:application/octet-stream;base64," + base64.b64encode(self.bin).decode("ascii")}]
        return json.dumps(d, indent=1, ensure_ascii=False)

    def glb(self):
        d = dict(self.doc)
        d["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(d, ensure_ascii=False).encode("utf-8")
        js += b" " * ((4 - len(js) % 4) % 4)
        bn = bytes(self.bin) + b"\0" * ((4 - len(self.bin) % 4) % 4)
        body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bn), 0x004E4942) + bn
        return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def wavy_grid(nx, ny, z0=0.0):
    v, t, q = grid(nx, ny, lambda u, w: (2 * u - 1, 2 * w - 1, z0 + 0.2 * math.sin(2 * u) * math.cos(2 * w)))
    nor = []
    for (x, y, z) in v:
        u, w = (x + 1) / 2, (y + 1) / 2
        dzdx, dzdy = 0.2 * math.cos(2 * u) * math.cos(2 * w), -0.2 * math.sin(2 * u) * math.sin(2 * w)
        l = math.sqrt(dzdx * dzdx + dzdy * dzdy + 1)
        nor.append((-dzdx / l, -dzdy / l, 1 / l))
    return v, nor, [(a, 1 - b) for a, b in t], q


def bumpy_panel(cells):
    """A document with the bump material, and a wavy grid's vertices and triangle indices."""
    g = Gltf()
    mat = g.normal_material("bumps")
    v, n, t, q = wavy_grid(cells, cells)
    return g, mat, v, n, t, [k for a, b, c, d in q for k in (a, b, c, a, c, d)]


def strips_fans():
    g = Gltf()
    mat = g.normal_material("bumps")
    # A strip: two rows of 9 vertices.
    pos, uv = [], []
    for i in range(9):
        for j in range(2):
            pos.append((i * 0.25 - 1, j * 0.8 - 0.9, 0.1 * math.sin(i)))
            uv.append((i / 8, 1 - j))
    strip = g.primitive(pos, [(0, 0, 1)] * len(pos), uv, list(range(len(pos))), mode=5, material=mat)
    # A fan: a centre and 12 rim vertices.
    fpos, fuv = [(0, 0.6, 0.2)], [(0.5, 0.5)]
    for k in range(13):
        a = 2 * math.pi * k / 12
        fpos.append((0.5 * math.cos(a), 0.6 + 0.5 * math.sin(a), 0))
        fuv.append((0.5 + 0.5 * math.cos(a), 0.5 - 0.5 * math.sin(a)))
    fan = g.primitive(fpos, [(0, 0, 1)] * len(fpos), fuv, None, mode=6, material=mat)
    g.node(mesh=g.mesh("strips and fans", [strip, fan]), name="strip_fan")
    return g.gltf()


def mirrored_nodes():
    g, mat, v, n, t, idx = bumpy_panel(6)
    m = g.mesh("panel", [g.primitive(v, n, t, idx, material=mat)])
    g.node(mesh=m, name="left", translation=[-1.1, 0, 0])
    g.node(mesh=m, name="right_mirrored", translation=[1.1, 0, 0], scale=[-1, 1, 1])
    return g.gltf()


def multi_primitive():
    g, mat, v, n, t, idx = bumpy_panel(5)
    textured = g.primitive(v, n, t, idx, material=mat)
    v2 = [(x, y - 2.2, z) for x, y, z in v]
    untextured = g.primitive(v2, n, None, idx, material=mat)
    g.node(mesh=g.mesh("two primitives", [textured, untextured]), name="parts")
    return g.glb()


def placed_scene():
    g, mat, v, n, t, idx = bumpy_panel(4)
    panel = g.mesh("panel", [g.primitive(v, n, t, idx, material=mat)])
    s = 0.5
    cube = [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]
    cpos, cnor, cuv, cidx = [], [], [], []
    for axis in range(6):
        for k, (x, y, z) in enumerate(cube):
            p = [(x, y, z), (z, x, y), (y, z, x), (x, -y, -z), (-z, x, -y), (y, -z, -x)][axis]
            nn = [(0, 0, 1), (1, 0, 0), (0, 1, 0), (0, 0, -1), (-1, 0, 0), (0, -1, 0)][axis]
            cpos.append(p)
            cnor.append(nn)
            cuv.append([(0, 1), (1, 1), (1, 0), (0, 0)][k])
        b = 4 * axis
        cidx += [b, b + 1, b + 2, b, b + 2, b + 3]
    box = g.mesh("box", [g.primitive(cpos, cnor, cuv, cidx, material=mat)])
    child = g.node(root=False, mesh=box, name="box_child", translation=[0.3, 0.2, 0.4], scale=[1, 0.5, 1.5])
    g.node(mesh=panel, name="panel_parent", rotation=[0, 0.258819, 0, 0.9659258], scale=[1.5, 1, 0.8], children=[child])
    g.node(mesh=box, name="box_alone", translation=[-1.6, -0.4, 0], rotation=[0.1830127, 0.1830127, 0.6830127, 0.6830127])
    return g.gltf()


def not_utf8_gltf():
    g = Gltf()
    v, n, t, q = wavy_grid(2, 2)
    idx = [k for a, b, c, d in q for k in (a, b, c, a, c, d)]
    g.node(mesh=g.mesh("TERRAIN_NAME", [g.primitive(v, n, t, idx)]), name="n")
    return g.gltf().encode("utf-8").replace(b"TERRAIN_NAME", "Terraindæk".encode("latin-1"))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_corpus.py DIR")
    root = sys.argv[1]
    good, refused = os.path.join(root, "good"), os.path.join(root, "refused")
    os.makedirs(good, exist_ok=True)
    os.makedirs(refused, exist_ok=True)
    files = {
        "box-no-texcoords.obj": box_obj(False),
        "box-flat-no-uv.obj": box_obj(True),
        "house-partial-uv.obj": house_obj(),
        "house.mtl": house_mtl(),
        "normals-mixed.obj": normals_mixed_obj(),
        "zero-nan-normals.obj": zero_nan_normals_obj(),
        "equal-texcoords.obj": equal_texcoords_obj(),
        "collapsed.obj": collapsed_obj(),
        "mirrored-seam.obj": mirrored_seam_obj(),
        "many-parts.obj": many_parts_obj(),
        "many-parts.mtl": many_parts_mtl(),
        "latin1-names.obj": latin1_obj(),
        "latin1-names.mtl": latin1_mtl(),
        "uv-sliver.obj": uv_sliver_obj(),
        "uv-sphere.obj": uv_sphere_obj(),
        "strips-fans.gltf": strips_fans(),
        "mirrored-nodes.gltf": mirrored_nodes(),
        "multi-primitive.glb": multi_primitive(),
        "placed-scene.gltf": placed_scene(),
    }
    for name, data in files.items():
        write(os.path.join(good, name), data)
    write(os.path.join(refused, "bad-index.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n")
    write(os.path.join(refused, "not-utf8.gltf"), not_utf8_gltf())
    write(os.path.join(refused, "empty.obj"), "# nothing but a comment\nv 0 0 0\n")


if __name__ == "__main__":
    main()
