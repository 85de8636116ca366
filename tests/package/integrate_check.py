#!/usr/bin/env python3
"""The integrator's example against gsbump render (package_test.cmake, mode integrate).

  integrate_check.py fixture DIR         write DIR/bumpy-sphere.obj, .mtl and its normal map (PNG)
  integrate_check.py diff A.png B.png N  exit 1 unless both are the same size and no channel of any
                                         pixel differs by more than N/255; prints the largest difference

The PNG reader handles what both programs write (8-bit RGBA, non-interlaced, any filter)."""
import math
import struct
import sys
import zlib


def png_rgba(w, h, pixel):
    raw = b"".join(b"\x00" + b"".join(bytes(pixel(x, y)) for x in range(w)) for y in range(h))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("%s: not a PNG" % path)
    at, idat, w, h = 8, b"", 0, 0
    while at < len(data):
        (n,) = struct.unpack(">I", data[at:at + 4])
        tag, body = data[at + 4:at + 8], data[at + 8:at + 8 + n]
        if tag == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if (depth, ctype, interlace) != (8, 6, 0):
                raise SystemExit("%s: not 8-bit RGBA non-interlaced" % path)
        elif tag == b"IDAT":
            idat += body
        at += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * 4, [], bytearray(w * 4)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, rows


def fixture(d):
    # A UV sphere with a seam and pole fans, smooth normals, and a normal map of round bumps.
    nu, nv = 24, 12
    out = ["mtllib bumpy-sphere.mtl\nusemtl bumps\n"]
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu + 1):
            ph = 2 * math.pi * i / nu
            p = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            out.append("v %.6f %.6f %.6f\nvn %.6f %.6f %.6f\nvt %.6f %.6f\n" % (p + p + (i / nu, 1 - j / nv)))
    for j in range(nv):
        for i in range(nu):
            a = j * (nu + 1) + i + 1
            b, c, e = a + 1, a + nu + 2, a + nu + 1
            if j != 0:
                out.append("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a, a, a, c, c, c, b, b, b))
            if j != nv - 1:
                out.append("f %d/%d/%d %d/%d/%d %d/%d/%d\n" % (a, a, a, e, e, e, c, c, c))
    open(d + "/bumpy-sphere.obj", "w").write("".join(out))
    open(d + "/bumpy-sphere.mtl", "w").write("newmtl bumps\nKd 0.8 0.7 0.6\nnorm bumps.png\n")

    def bumps(x, y):
        dx, dy = math.sin(x / 64 * 8 * math.pi) * 0.9, math.cos(y / 64 * 8 * math.pi) * 0.9
        l = math.sqrt(dx * dx + dy * dy + 1)
        return (round((dx / l * 0.5 + 0.5) * 255), round((dy / l * 0.5 + 0.5) * 255), round((1 / l * 0.5 + 0.5) * 255), 255)

    open(d + "/bumps.png", "wb").write(png_rgba(64, 64, bumps))


def diff(a, b, limit):
    wa, ha, ra = read_png(a)
    wb, hb, rb = read_png(b)
    if (wa, ha) != (wb, hb):
        print("%s is %dx%d, %s is %dx%d" % (a, wa, ha, b, wb, hb))
        return 1
    worst, where, over, lit = 0, (0, 0), 0, 0
    for y in range(ha):
        for x in range(wa):
            d = max(abs(ra[y][4 * x + c] - rb[y][4 * x + c]) for c in range(3))
            lit += max(ra[y][4 * x:4 * x + 3]) > 16
            over += d > limit
            if d > worst:
                worst, where = d, (x, y)
    print("largest difference %d/255 at (%d, %d); %d pixels over %d/255; %d pixels lit" % (worst, where[0], where[1], over, limit, lit))
    if lit < wa * ha // 10:
        print("fewer than a tenth of the pixels are lit: the pictures show nothing to compare")
        return 1
    return 1 if worst > limit else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "fixture":
        fixture(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "diff":
        sys.exit(diff(sys.argv[2], sys.argv[3], int(sys.argv[4])))
    else:
        raise SystemExit(__doc__)
