#!/usr/bin/env python3
"""The page `gsbump study` writes, opened in a real browser (Debian's chromium, headless).
Python 3 standard library only.

    study_page_test.py GSBUMP [CHROMIUM]

1. `gsbump study --scene torus --out DIR --size 128x128` into a temporary folder.
2. Every <img> of DIR/index.html has loaded in chromium: complete, naturalWidth > 0 and
   the natural size equal to the size the PNG file's header gives. A check script runs at
   the page's `load` event (after every image has loaded or failed) and writes what it
   saw into the DOM, which `--dump-dom` prints; it runs in a copy of the page in the same
   folder, so the images resolve exactly as they do for index.html itself.
3. A screenshot of index.html at 1024x768 is a PNG of that size, not of one colour, and
   every image that lies wholly inside the window shows on it: its area of the screenshot
   is not of one colour where the image file itself is not.
4. The check can fail: with one image file deleted from a copy of the folder, the same
   check reports exactly that image as not loaded.

Runs as root in CI (hence --no-sandbox), with no display (headless) and no network (the
page and its images are local files; background networking is off).
"""
import html
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib
from html.parser import HTMLParser

WINDOW = (1024, 768)
CHECK_ID = "gsbump-image-check"
# Runs at `load`: by then every <img> has either loaded or failed.
CHECK_SCRIPT = """<script>
window.addEventListener('load', () => {
  const seen = Array.from(document.images).map(i => {
    const r = i.getBoundingClientRect();
    return {src: i.getAttribute('src'), complete: i.complete, w: i.naturalWidth, h: i.naturalHeight,
            rect: [r.left, r.top, r.right, r.bottom]};
  });
  const out = document.createElement('pre');
  out.id = '%s';
  out.style.display = 'none';
  out.textContent = JSON.stringify(seen);
  document.body.appendChild(out);
});
</script>
""" % CHECK_ID

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


class ImgSources(HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.srcs.append(dict(attrs).get("src"))


def page_images(page):
    p = ImgSources()
    with open(page, encoding="utf-8") as f:
        p.feed(f.read())
    return p.srcs


def read_png(path):
    """(width, height, rows of (r, g, b, a) tuples) of an 8-bit, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG (bad signature)")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
        pos += 12 + length
    if ihdr is None:
        raise ValueError(path + ": no IHDR chunk")
    w, h, depth, ctype, _, _, interlace = ihdr
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(ctype)
    if depth != 8 or channels is None or interlace:
        raise ValueError("%s: PNG depth %d colour type %d interlace %d is not read here" % (path, depth, ctype, interlace))
    raw = zlib.decompress(idat)
    stride = w * channels
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ftype = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif ftype != 0:
                raise ValueError("%s: bad filter type %d in row %d" % (path, ftype, y))
        px = []
        for x in range(w):
            v = tuple(line[x * channels:(x + 1) * channels])
            px.append({1: lambda v: (v[0], v[0], v[0], 255), 2: lambda v: (v[0], v[0], v[0], v[1]),
                       3: lambda v: v + (255,), 4: lambda v: v}[channels](v))
        rows.append(px)
        prev = line
    return w, h, rows


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise ValueError(path + ": not a PNG")
    return struct.unpack(">II", head[16:24])


def colours(rows, box=None):
    x0, y0, x1, y1 = box if box else (0, 0, len(rows[0]), len(rows))
    return {rows[y][x] for y in range(y0, y1) for x in range(x0, x1)}


def chromium(browser, profile, *args):
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
           "--disable-extensions", "--disable-background-networking", "--disable-sync", "--disable-dev-shm-usage",
           "--force-device-scale-factor=1", "--hide-scrollbars", "--user-data-dir=" + profile,
           "--window-size=%d,%d" % WINDOW] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


def check_images(browser, folder, profile):
    """What the browser saw of each <img> of folder/index.html, as the check script wrote it."""
    with open(os.path.join(folder, "index.html"), encoding="utf-8") as f:
        page = f.read()
    if "</body>" not in page:
        raise ValueError("index.html has no </body>")
    probe = os.path.join(folder, "browser-check.html")
    with open(probe, "w", encoding="utf-8") as f:
        f.write(page.replace("</body>", CHECK_SCRIPT + "</body>", 1))
    r = chromium(browser, profile, "--virtual-time-budget=10000", "--dump-dom", "file://" + os.path.abspath(probe))
    os.remove(probe)
    m = re.search(r'<pre id="%s"[^>]*>(.*?)</pre>' % CHECK_ID, r.stdout, re.S)
    if r.returncode != 0 or not m:
        raise RuntimeError("chromium --dump-dom (exit %d) printed no check result; stderr:\n%s" % (r.returncode, r.stderr[-3000:]))
    return json.loads(html.unescape(m.group(1)))


def not_loaded(seen):
    return [s["src"] for s in seen if not (s["complete"] and s["w"] > 0 and s["h"] > 0)]


def main():
    if len(sys.argv) not in (2, 3):
        print(__doc__)
        return 2
    gsbump = sys.argv[1]
    browser = sys.argv[2] if len(sys.argv) == 3 else shutil.which("chromium")
    if not browser or not os.access(browser, os.X_OK):
        print("FAIL: chromium not found (bash scripts/bootstrap.sh test installs Debian's chromium)")
        return 1
    tmp = tempfile.mkdtemp(prefix="gsbump-study-page-")
    try:
        study = os.path.join(tmp, "study")
        r = subprocess.run([gsbump, "study", "--scene", "torus", "--out", study, "--size", "128x128"],
                           capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            fail("gsbump study exited %d: %s" % (r.returncode, r.stderr))
            return 1
        srcs = page_images(os.path.join(study, "index.html"))
        pngs = sorted(f for f in os.listdir(study) if f.endswith(".png"))
        if len(srcs) < 2 or sorted(srcs) != pngs:
            fail("index.html shows %s, the folder holds %s" % (sorted(srcs), pngs))

        # 2. Every image loaded, at the size of its file.
        seen = check_images(browser, study, os.path.join(tmp, "profile"))
        if [s["src"] for s in seen] != srcs:
            fail("the browser saw images %s, index.html has %s" % ([s["src"] for s in seen], srcs))
        for s in seen:
            if s["src"] in not_loaded(seen):
                fail("%s did not load (complete %s, naturalWidth %d)" % (s["src"], s["complete"], s["w"]))
            elif (s["w"], s["h"]) != png_size(os.path.join(study, s["src"])):
                fail("%s loaded as %dx%d, its file is %dx%d" % ((s["src"], s["w"], s["h"]) + png_size(os.path.join(study, s["src"]))))
                s["w"] = 0  # not what the page meant to show
        print("browser: %d of %d images loaded" % (len(seen) - len(not_loaded(seen)), len(seen)))

        # 3. A screenshot of the page as it is.
        shot = os.path.join(tmp, "screenshot.png")
        r = chromium(browser, os.path.join(tmp, "profile"), "--screenshot=" + shot, "file://" + os.path.join(study, "index.html"))
        if not os.path.isfile(shot):
            fail("chromium --screenshot (exit %d) wrote no file; stderr:\n%s" % (r.returncode, r.stderr[-3000:]))
            return 1
        w, h, rows = read_png(shot)
        if (w, h) != WINDOW:
            fail("screenshot is %dx%d, the window %dx%d" % (w, h, WINDOW[0], WINDOW[1]))
        if len(colours(rows)) < 2:
            fail("screenshot is blank: one colour %s" % (rows[0][0],))
        shown = 0
        for s in seen:
            if s["src"] in not_loaded(seen):
                continue  # reported above
            left, top, right, bottom = s["rect"]
            if left < 0 or top < 0 or right > w or bottom > h or right - left < 4 or bottom - top < 4:
                continue  # not wholly in the window
            # One pixel in from each side: the edge pixels may blend with the background.
            box = (int(left) + 1, int(top) + 1, int(right) - 1, int(bottom) - 1)
            _, _, img = read_png(os.path.join(study, s["src"]))
            if len(colours(img)) < 2:
                continue  # a uniform image would look the same as a missing one
            shown += 1
            if len(colours(rows, box)) < 2:
                fail("%s is not on the screenshot: its area %s is one colour %s" % (s["src"], box, rows[box[1]][box[0]]))
        if shown == 0:
            fail("no non-uniform image lies wholly inside the %dx%d screenshot" % WINDOW)
        print("screenshot: %dx%d, %d colours, %d images checked on it" % (w, h, len(colours(rows)), shown))

        # 4. The check can fail: one image file deleted.
        broken = os.path.join(tmp, "broken")
        shutil.copytree(study, broken)
        victim = srcs[len(srcs) // 2]
        os.remove(os.path.join(broken, victim))
        missing = not_loaded(check_images(browser, broken, os.path.join(tmp, "profile")))
        if missing != [victim]:
            fail("with %s deleted the check reported %s as not loaded" % (victim, missing))
        else:
            print("fault: with %s deleted, the check reports exactly it as not loaded" % victim)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("all ok" if not failures else "%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
