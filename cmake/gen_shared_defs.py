#!/usr/bin/env python3
"""Writes the C++ header and the GLSL includes of shaders/shared.defs (see that file).

usage: gen_shared_defs.py DEFS HEADER GLSL_DIR

HEADER is the C++ header (gsbump/core/shared_defs.h); GLSL_DIR receives lib/shared_defs.glsl
and lib/capture_record.glsl. A file is rewritten only when its text changes. A malformed
entry, a duplicate name or a real that float32 cannot hold exactly is an error naming
the line.
"""
import os
import re
import struct
import sys
from decimal import Decimal, getcontext

getcontext().prec = 200  # enough for the exact decimal of any float32

KINDS = ("flag", "real", "axis", "unit", "location", "binding", "capture")
PREFIX = {"flag": "kFlag", "real": "k", "unit": "kUnit", "location": "kAttrib", "binding": "kBinding"}
CAPTURE_TYPES = {"vec3": 3, "float": 1, "vec3[lights]": 3}


def fail(path, line_no, message):
    sys.exit(f"{path}:{line_no}: {message}")


def parse_real(text):
    m = re.fullmatch(r"2\^(-?\d+)", text)
    value = Decimal(2) ** int(m.group(1)) if m else Decimal(text)
    as_float = struct.unpack("f", struct.pack("f", float(value)))[0]
    return value, Decimal(as_float) == value


def exact_decimal(value):
    """The exact decimal of a dyadic rational, as a literal both C++ and GLSL parse."""
    if value == 0:
        return "0.0"
    v = value.normalize()
    text = format(v, "f") if Decimal("1e-4") <= abs(v) < Decimal("1e7") else format(v, "e")
    return text if "." in text or "e" in text else text + ".0"


def affine(fixed, per, var, scale=1):
    """'a + b * var' without the zero terms."""
    a, b = scale * fixed, scale * per
    return str(a) if b == 0 else (f"{b} * {var}" if a == 0 else f"{a} + {b} * {var}")


def read_entries(path):
    entries, names = [], set()
    with open(path, encoding="utf-8") as f:
        for line_no, raw in enumerate(f, 1):
            line = raw.split("#", 1)[0].strip()
            if not line:
                continue
            fields = line.split(None, 3)
            if len(fields) < 3 or fields[0] not in KINDS:
                fail(path, line_no, f"expected KIND NAME VALUE [text] with KIND one of {', '.join(KINDS)}: '{line}'")
            kind, name, value = fields[:3]
            text = fields[3] if len(fields) > 3 else ""
            if not re.fullmatch(r"[A-Za-z][A-Za-z0-9]*", name):
                fail(path, line_no, f"name '{name}' must be letters and digits")
            if (kind, name) in names:
                fail(path, line_no, f"{kind} '{name}' is defined twice")
            names.add((kind, name))
            e = {"kind": kind, "name": name, "text": text}
            if kind == "real":
                try:
                    e["value"], exact = parse_real(value)
                except ArithmeticError:
                    fail(path, line_no, f"'{value}' is not 2^k or a decimal number")
                if not exact:
                    fail(path, line_no, f"{name} = {value} is not exactly representable in float32")
            elif kind == "axis":
                parts = value.split(",")
                try:
                    vals = [parse_real(x) for x in parts]
                except ArithmeticError:
                    fail(path, line_no, f"axis {name}: '{value}' must be x,y,z")
                if len(vals) != 3 or not all(ok for _, ok in vals):
                    fail(path, line_no, f"axis {name}: '{value}' must be three float32 numbers x,y,z")
                e["value"] = [v for v, _ in vals]
            elif kind == "capture":
                if value not in CAPTURE_TYPES:
                    fail(path, line_no, f"capture type '{value}' must be one of {', '.join(CAPTURE_TYPES)}")
                e["type"] = value
            else:
                if not re.fullmatch(r"\d+", value):
                    fail(path, line_no, f"{kind} {name}: '{value}' must be a non-negative integer")
                e["value"] = int(value)
                if kind == "flag":
                    if e["value"] & (e["value"] - 1) or e["value"] == 0:
                        fail(path, line_no, f"flag {name} = {value} must be a single bit")
                    label = text.split(None, 1)
                    if not label:
                        fail(path, line_no, f"flag {name} needs its report name")
                    e["label"] = label[0]
                    e["text"] = label[1] if len(label) > 1 else ""
            entries.append(e)
    flags = [e["value"] for e in entries if e["kind"] == "flag"]
    if len(set(flags)) != len(flags):
        sys.exit(f"{path}: two flags share a bit")
    return entries


def of(entries, kind):
    return [e for e in entries if e["kind"] == kind]


def capture_offsets(entries):
    """(name, type, fixed float offset, offset per light) of each capture field, and the record size."""
    fixed, per_light, out = 0, 0, []
    for e in of(entries, "capture"):
        out.append((e["name"], e["type"], fixed, per_light))
        if e["type"] == "vec3[lights]":
            per_light += 3
        else:
            fixed += CAPTURE_TYPES[e["type"]]
    return out, fixed, per_light


def comment(text):
    return f"  // {text}" if text else ""


def cpp_header(entries, source):
    caps, fixed, per_light = capture_offsets(entries)
    lines = [f"// Generated from {source} by cmake/gen_shared_defs.py. Do not edit: change {source}.",
             "// The GLSL side is lib/shared_defs.glsl, generated from the same entries.",
             "#pragma once", "", "#include <cstddef>", "", "namespace gsb {", "",
             "// Frame fallback bits, set per corner by the robust formulations (core/tangent_frame.h).",
             "enum FrameFlag : int {", "  kFlagNone = 0,"]
    lines += [f"  kFlag{e['name']} = {e['value']},{comment(e['text'])}" for e in of(entries, "flag")]
    lines += ["};", "", "struct FrameFlagName {", "  int bit;", "  const char* name;", "};",
              "inline constexpr FrameFlagName kFrameFlagNames[] = {"]
    lines += [f"    {{kFlag{e['name']}, \"{e['label']}\"}}," for e in of(entries, "flag")]
    lines += ["};", "", "// Exactly representable in float32: T(k) is the same number for float and double."]
    lines += [f"constexpr double k{e['name']} = {exact_decimal(e['value'])};{comment(e['text'])}" for e in of(entries, "real")]
    lines += [f"constexpr double k{e['name']}[3] = {{{', '.join(exact_decimal(v) for v in e['value'])}}};{comment(e['text'])}"
              for e in of(entries, "axis")]
    lines += ["", "// Texture units (the shaders' layout(binding = ...))."]
    lines += [f"constexpr unsigned kUnit{e['name']} = {e['value']};{comment(e['text'])}" for e in of(entries, "unit")]
    lines += ["", "// Vertex attribute locations (the shaders' layout(location = ...))."]
    lines += [f"constexpr unsigned kAttrib{e['name']} = {e['value']};{comment(e['text'])}" for e in of(entries, "location")]
    lines += ["", "// Buffer binding points."]
    lines += [f"constexpr unsigned kBinding{e['name']} = {e['value']};{comment(e['text'])}" for e in of(entries, "binding")]
    ints = [(PREFIX[e["kind"]] + e["name"]) for e in entries if e["kind"] in ("flag", "unit", "location", "binding")]
    lines += ["", "// Every shared value by its name in both languages, for tests that read it from GLSL.",
              "struct SharedReal {", "  const char* name;", "  double value;", "};",
              "inline constexpr SharedReal kSharedReals[] = {"]
    lines += [f"    {{\"k{e['name']}\", k{e['name']}}}," for e in of(entries, "real")]
    lines += ["};", "struct SharedInt {", "  const char* name;", "  int value;", "};",
              "inline constexpr SharedInt kSharedInts[] = {"]
    lines += [f"    {{\"{n}\", int({n})}}," for n in ints]
    lines += ["};"]
    lines += ["", "// The transform-feedback record of one captured corner, in floats, for `lights` lights",
              "// (lib/capture_record.glsl declares the same fields at 4 bytes per float).",
              "struct CaptureLayout {"]
    lines += [f"  std::size_t {name};" for name, _, _, _ in caps]
    lines += ["  std::size_t floats;  // the record's size", "};",
              "constexpr CaptureLayout captureLayout(std::size_t lights) {"]
    init = ", ".join(affine(f, p, "lights") for _, _, f, p in caps)
    lines += [f"  return {{{init}, {affine(fixed, per_light, 'lights')}}};", "}", "", "}  // namespace gsb", ""]
    return "\n".join(lines)


def glsl_defs(entries, source):
    lines = [f"// Generated from {source} by cmake/gen_shared_defs.py. Do not edit: change {source}.",
             "// The C++ side is gsbump/core/shared_defs.h, generated from the same entries.", ""]
    lines += [f"const int kFlag{e['name']} = {e['value']};{comment(e['text'])}" for e in of(entries, "flag")]
    lines.append("")
    lines += [f"const float k{e['name']} = {exact_decimal(e['value'])};{comment(e['text'])}" for e in of(entries, "real")]
    lines += [f"const vec3 k{e['name']} = vec3({', '.join(exact_decimal(v) for v in e['value'])});{comment(e['text'])}"
              for e in of(entries, "axis")]
    lines.append("")
    lines += [f"#define kUnit{e['name']} {e['value']}{comment(e['text'])}" for e in of(entries, "unit")]
    lines.append("")
    lines += [f"#define kAttrib{e['name']} {e['value']}{comment(e['text'])}" for e in of(entries, "location")]
    lines.append("")
    lines += [f"#define kBinding{e['name']} {e['value']}{comment(e['text'])}" for e in of(entries, "binding")]
    return "\n".join(lines) + "\n"


def glsl_capture(entries, source):
    caps, _, _ = capture_offsets(entries)
    if not any(e["kind"] == "binding" and e["name"] == "CaptureBuffer" for e in entries):
        sys.exit(f"{source}: the capture record needs 'binding CaptureBuffer N'")
    lines = [f"// Generated from {source} by cmake/gen_shared_defs.py. Do not edit: change {source}.",
             "// The transform-feedback outputs of one captured corner, in primitive order: record",
             "// 3*i + c is corner c of triangle i (C++: captureLayout() in gsbump/core/shared_defs.h).",
             '#include "lib/shared_defs.glsl"', ""]
    for name, typ, fixed, per_light in caps:
        offset = affine(fixed, per_light, "GSB_LIGHT_COUNT", 4)
        decl = f"vec3 cap_{name}[GSB_LIGHT_COUNT]" if typ == "vec3[lights]" else f"{typ} cap_{name}"
        lines.append(f"layout(xfb_buffer = kBindingCaptureBuffer, xfb_offset = {offset}) out {decl};")
    return "\n".join(lines) + "\n"


def write_if_changed(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except FileNotFoundError:
        pass
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    defs, header, glsl_dir = sys.argv[1:]
    entries = read_entries(defs)
    source = "shaders/" + os.path.basename(defs)
    write_if_changed(header, cpp_header(entries, source))
    write_if_changed(os.path.join(glsl_dir, "lib", "shared_defs.glsl"), glsl_defs(entries, source))
    write_if_changed(os.path.join(glsl_dir, "lib", "capture_record.glsl"), glsl_capture(entries, source))


if __name__ == "__main__":
    main()
