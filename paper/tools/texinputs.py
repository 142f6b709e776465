#!/usr/bin/python3
"""What the report reads, and whether it is all there.

    texinputs.py inputs MAIN.tex         list every \\input/\\include/\\includegraphics/\\bibliography
                                          target (recursively), one per line: STATUS PATH (FROM:LINE)
    texinputs.py check MAIN.tex          the same, exit 1 listing the missing targets
    texinputs.py log MAIN.log            exit 1 on undefined references or citations, a multiply
                                          defined label, or a missing file mentioned in the log

Paths are resolved as TeX resolves them: relative to the directory of MAIN.tex (latexmk runs there).
Comments (an unescaped %) are ignored. Used by scripts/build-paper and tests/report/.
"""
import os
import re
import sys

INPUT_RE = re.compile(r"\\(input|include|includegraphics|bibliography|InputIfFileExists)\s*(\[[^\]]*\])?\s*\{([^}]*)\}")
GRAPHICS_EXT = (".pdf", ".png", ".jpg", ".jpeg")


def strip_comments(line):
    out = []
    i = 0
    while i < len(line):
        ch = line[i]
        if ch == "\\" and i + 1 < len(line):
            out.append(line[i:i + 2])
            i += 2
            continue
        if ch == "%":
            break
        out.append(ch)
        i += 1
    return "".join(out)


def candidates(kind, target, base):
    p = os.path.normpath(os.path.join(base, target))
    if kind in ("input", "include", "InputIfFileExists"):
        return [p] if os.path.splitext(p)[1] else [p + ".tex", p]
    if kind == "includegraphics":
        return [p] if os.path.splitext(p)[1].lower() in GRAPHICS_EXT else [p + e for e in GRAPHICS_EXT]
    if kind == "bibliography":
        return [p if p.endswith(".bib") else p + ".bib"]
    return [p]


def scan(main):
    """Yields (kind, target, resolved_path_or_None, first_candidate, where) for every target, recursively."""
    main = os.path.abspath(main)
    base = os.path.dirname(main)
    seen = set()
    todo = [main]
    while todo:
        f = todo.pop(0)
        if f in seen:
            continue
        seen.add(f)
        try:
            with open(f, encoding="utf-8") as fh:
                lines = fh.readlines()
        except OSError:
            continue
        for n, raw in enumerate(lines, start=1):
            line = strip_comments(raw)
            for m in INPUT_RE.finditer(line):
                kind, target = m.group(1), m.group(3).strip()
                if "#" in target or "\\" in target:   # inside a macro definition: not a file name
                    continue
                for t in (target.split(",") if kind == "bibliography" else [target]):
                    t = t.strip()
                    cands = candidates(kind, t, base)
                    found = next((c for c in cands if os.path.isfile(c)), None)
                    where = "%s:%d" % (os.path.relpath(f, base), n)
                    yield kind, t, found, cands[0], where
                    if found and kind in ("input", "include", "InputIfFileExists") and found.endswith(".tex"):
                        todo.append(found)


def missing_targets(main):
    return [(kind, t, first, where) for kind, t, found, first, where in scan(main) if found is None]


LOG_PROBLEMS = [
    (re.compile(r"LaTeX Warning: Reference `([^']*)' on page \d+ undefined"), "undefined reference"),
    (re.compile(r"LaTeX Warning: Citation `([^']*)' on page \d+ undefined"), "undefined citation"),
    (re.compile(r"LaTeX Warning: Label `([^']*)' multiply defined"), "label defined twice"),
    (re.compile(r"LaTeX Warning: File `([^']*)' not found"), "file not found"),
    (re.compile(r"Package natbib Warning: Citation `([^']*)' on page \d+ undefined"), "undefined citation"),
    (re.compile(r"LaTeX Warning: (There were undefined references)"), "undefined references"),
    (re.compile(r"LaTeX Warning: (Reference .* undefined)"), "undefined reference"),
    (re.compile(r"^! (.*)$"), "TeX error"),
    (re.compile(r"^(\S+\.tex:\d+: .*)$"), "TeX error"),   # the -file-line-error form
]


def log_problems(log):
    with open(log, encoding="latin-1") as f:
        text = f.read()
    found = []
    for rx, what in LOG_PROBLEMS:
        for m in (re.finditer(rx.pattern, text, re.M) if rx.pattern.startswith("^") else rx.finditer(text)):
            item = (what, m.group(1))
            if item not in found:
                found.append(item)
    return found


def main(argv):
    if len(argv) != 3 or argv[1] not in ("inputs", "check", "log"):
        sys.stderr.write(__doc__)
        return 2
    cmd, path = argv[1], argv[2]
    if cmd == "log":
        probs = log_problems(path)
        for what, item in probs:
            print("%s: %s: %s" % (os.path.basename(path), what, item))
        return 1 if probs else 0
    if not os.path.isfile(path):
        print("missing main file: %s" % path)
        return 1
    base = os.path.dirname(os.path.abspath(path))
    if cmd == "inputs":
        for kind, t, found, first, where in scan(path):
            print("%s %s (%s)" % ("ok     " if found else "MISSING", os.path.relpath(found or first, base), where))
        return 0
    miss = missing_targets(path)
    for kind, t, first, where in miss:
        print("missing: %s  (\\%s{%s} at %s)" % (os.path.relpath(first, base), kind, t, where))
    if miss:
        print("%d input(s) of %s are missing" % (len(miss), os.path.basename(path)))
    return 1 if miss else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
