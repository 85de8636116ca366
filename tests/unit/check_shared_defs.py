#!/usr/bin/env python3
"""shaders/shared.defs is the only place its values are written (CTest unit.shared_defs_*).

usage: check_shared_defs.py single-source SOURCE_DIR
       check_shared_defs.py up-to-date SOURCE_DIR GENERATED_DIR
       check_shared_defs.py refuses SOURCE_DIR

single-source: no file under src/, include/ or shaders/ defines a name of shared.defs
  (C++ 'kName =' or 'kName{', GLSL 'const ... kName =', '#define kName'), binds a texture
  unit, an attribute location or a transform-feedback offset by a literal number, or
  writes one of the old literal forms of the epsilons. A value changed by hand in one
  language is therefore a failure here, and the only way to change one is the table,
  which regenerates both languages.
up-to-date: the generated header and GLSL includes in GENERATED_DIR are what the
  generator makes from the table now.
refuses: the generator rejects a real that float32 cannot hold, a duplicate name, a
  flag that is not one bit, and an unknown kind, each naming the line.
"""
import os
import re
import subprocess
import sys
import tempfile

PREFIX = {"flag": "kFlag", "real": "k", "axis": "k", "unit": "kUnit", "location": "kAttrib", "binding": "kBinding"}
# Programs of their own, outside the paths and the shared attribute layout: the debug overlay's text quads.
LITERAL_LAYOUT_ALLOWED = {"shaders/debug_overlay.vert"}


def names(source_dir):
    out = []
    with open(os.path.join(source_dir, "shaders", "shared.defs"), encoding="utf-8") as f:
        for raw in f:
            fields = raw.split("#", 1)[0].split()
            if len(fields) >= 3 and fields[0] in PREFIX:
                out.append(PREFIX[fields[0]] + fields[1])
    if len(out) < 20:
        sys.exit(f"expected the entries of shared.defs, found {len(out)}")
    return out


def files(source_dir):
    for top in ("src", "include", "shaders"):
        for root, _, entries in os.walk(os.path.join(source_dir, top)):
            for e in entries:
                if e.endswith((".h", ".cpp", ".glsl", ".vert", ".geom", ".frag")):
                    path = os.path.join(root, e)
                    yield os.path.relpath(path, source_dir), path


def single_source(source_dir):
    defined = names(source_dir)
    definition = re.compile(r"(#\s*define\s+(%s)\b)|\b(%s)\s*(\[\d*\]\s*)?(=[^=]|\{)" % ("|".join(defined), "|".join(defined)))
    literal = [
        (re.compile(r"layout\s*\([^)]*\bbinding\s*=\s*\d"), "a literal binding"),
        (re.compile(r"layout\s*\([^)]*\blocation\s*=\s*\d[^)]*\)\s*in\b"), "a literal attribute location"),
        (re.compile(r"xfb_(offset|buffer)\s*=\s*\d"), "a literal transform-feedback layout"),
        (re.compile(r"glBindTextureUnit\(\s*\d"), "a literal texture unit"),
        (re.compile(r"glBindBufferBase\(\s*GL_TRANSFORM_FEEDBACK_BUFFER\s*,\s*\d"), "a literal feedback binding"),
        (re.compile(r"1\.0\s*/\s*(262144|1024)\.0|1\.17549435e-38"), "a literal copy of an epsilon"),
    ]
    bad = []
    count = 0
    for rel, path in files(source_dir):
        count += 1
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                code = line.split("//", 1)[0]
                m = definition.search(code)
                if m and not re.search(r"\b(==|!=|<=|>=)", code[m.start():m.end() + 1]):
                    bad.append(f"{rel}:{n}: defines {m.group(2) or m.group(3)}, which shaders/shared.defs owns: {line.strip()}")
                for pattern, what in literal:
                    if pattern.search(code) and rel not in LITERAL_LAYOUT_ALLOWED:
                        bad.append(f"{rel}:{n}: {what} (use shared.defs' name): {line.strip()}")
    if count < 50:
        sys.exit(f"expected the sources under {source_dir}, found {count} files")
    if bad:
        sys.exit("values of shaders/shared.defs written by hand:\n" + "\n".join(bad))
    print(f"{count} files, {len(defined)} shared names, each defined only by shaders/shared.defs")


def generate(source_dir, defs, out):
    gen = os.path.join(source_dir, "cmake", "gen_shared_defs.py")
    return subprocess.run([sys.executable, gen, defs, os.path.join(out, "gsbump", "core", "shared_defs.h"),
                           os.path.join(out, "shaders")], capture_output=True, text=True)


def up_to_date(source_dir, generated_dir):
    with tempfile.TemporaryDirectory() as tmp:
        r = generate(source_dir, os.path.join(source_dir, "shaders", "shared.defs"), tmp)
        if r.returncode != 0:
            sys.exit(r.stderr)
        for rel in ("gsbump/core/shared_defs.h", "shaders/lib/shared_defs.glsl", "shaders/lib/capture_record.glsl"):
            with open(os.path.join(tmp, rel), encoding="utf-8") as a, open(os.path.join(generated_dir, rel), encoding="utf-8") as b:
                if a.read() != b.read():
                    sys.exit(f"{generated_dir}/{rel} is not what shaders/shared.defs generates")
    print("the generated header and includes match shaders/shared.defs")


def refuses(source_dir):
    cases = [("real  Third  0.1", "not exactly representable in float32"),
             ("real  A  2^-10\nreal  A  2^-11", "defined twice"),
             ("flag  Two  3  two  not one bit", "single bit"),
             ("colour  Red  1", "KIND one of")]
    with tempfile.TemporaryDirectory() as tmp:
        for text, expected in cases:
            defs = os.path.join(tmp, "bad.defs")
            with open(defs, "w", encoding="utf-8") as f:
                f.write("binding CaptureBuffer 0\n" + text + "\n")
            r = generate(source_dir, defs, os.path.join(tmp, "out"))
            if r.returncode == 0 or expected not in r.stderr or "bad.defs:" not in r.stderr:
                sys.exit(f"'{text}': expected a refusal naming the line and saying '{expected}', got rc {r.returncode}: {r.stderr}")
    print(f"{len(cases)} malformed tables refused")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "single-source":
        single_source(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "up-to-date":
        up_to_date(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "refuses":
        refuses(sys.argv[2])
    else:
        sys.exit(__doc__)
