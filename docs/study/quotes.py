#!/usr/bin/env python3
"""Keeps the shader code quoted in docs/study/*.md identical to shaders/.

A quote is written as

    <!-- quote shaders/FILE -->
    ```glsl
    (the whole file)
    ```
    <!-- end quote -->

  quotes.py --check  ROOT   exit 1 naming every quote that differs from its file, every
                            missing page and every image a page shows that is not there
  quotes.py --update ROOT   rewrite the quotes from shaders/ (after a shader changed)
"""
import pathlib
import re
import sys

PAGES = ["index.md", "vertex.md", "geometry.md", "fragment.md"]
QUOTE = re.compile(r"<!-- quote (\S+) -->\n```glsl\n(.*?)```\n<!-- end quote -->", re.S)
IMAGE = re.compile(r"!\[[^\]]*\]\(([^)]+)\)")


def main() -> int:
    if len(sys.argv) != 3 or sys.argv[1] not in ("--check", "--update"):
        print(__doc__)
        return 2
    update = sys.argv[1] == "--update"
    root = pathlib.Path(sys.argv[2])
    study = root / "docs" / "study"
    problems, quotes = [], 0
    for name in PAGES:
        page = study / name
        if not page.is_file():
            problems.append(f"docs/study/{name} is missing")
            continue
        text = page.read_text()

        def replace(m: re.Match) -> str:
            nonlocal quotes
            quotes += 1
            src = root / m.group(1)
            if not src.is_file():
                problems.append(f"docs/study/{name} quotes {m.group(1)}, which does not exist")
                return m.group(0)
            code = src.read_text()
            if not code.endswith("\n"):
                code += "\n"
            if code != m.group(2):
                if update:
                    print(f"updated the quote of {m.group(1)} in docs/study/{name}")
                else:
                    problems.append(f"docs/study/{name}: the quote of {m.group(1)} differs from the file "
                                    f"(run: python3 docs/study/quotes.py --update .)")
            return f"<!-- quote {m.group(1)} -->\n```glsl\n{code}```\n<!-- end quote -->"

        new = QUOTE.sub(replace, text)
        if update and new != text:
            page.write_text(new)
        for img in IMAGE.findall(text):
            if not (study / img).is_file():
                problems.append(f"docs/study/{name} shows {img}, which is not there")
    if quotes == 0:
        problems.append("no shader quotes found in docs/study")
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print(f"ok: {quotes} quotes in {len(PAGES)} pages match shaders/, every image is there")
    return 1 if problems and not update else 0


if __name__ == "__main__":
    sys.exit(main())
