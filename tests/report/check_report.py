#!/usr/bin/python3
"""CTest checks of the LaTeX report (paper/), always on a temporary copy of paper/ and results/, so
the source tree is never written to.

    check_report.py inputs  SOURCE_ROOT   every \\input/\\include/\\includegraphics/\\bibliography target
                                          of paper/cdecom.tex (recursively) exists once the figures and
                                          generated files are made; lists every missing one
    check_report.py build   SOURCE_ROOT   scripts/build-paper builds the PDF in the copy, and the final
                                          log has no undefined reference or citation and no missing file
    check_report.py selftest SOURCE_ROOT  the two checks above do fail: on a small document with a
                                          missing \\input, and on one with an undefined \\ref

Exit status 0 on success, 1 on failure (with the reason on stdout).
"""
import os
import shutil
import subprocess
import sys
import tempfile

PRODUCTS = ("*.aux", "*.log", "*.fls", "*.fdb_latexmk", "*.out", "*.bbl", "*.blg", "*.toc", "*.synctex.gz",
            "cdecom.pdf", "generated", ".tmp-*")


def texinputs(root):
    sys.path.insert(0, os.path.join(root, "paper", "tools"))
    import texinputs as mod  # noqa: E402  (the report's own parser, shared with scripts/build-paper)
    return mod


def copy_tree(root, dest):
    shutil.copytree(os.path.join(root, "paper"), os.path.join(dest, "paper"),
                    ignore=shutil.ignore_patterns(*PRODUCTS))
    if os.path.isdir(os.path.join(root, "results")):
        shutil.copytree(os.path.join(root, "results"), os.path.join(dest, "results"))


def build_paper(root, tree, *extra):
    return subprocess.run([os.path.join(root, "scripts", "build-paper"), "--tree", tree, *extra],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def check_inputs(root):
    mod = texinputs(root)
    with tempfile.TemporaryDirectory(prefix="cdecom-report-") as tmp:
        copy_tree(root, tmp)
        r = build_paper(root, tmp, "--prepare-only")
        if r.returncode != 0:
            print(r.stdout)
            print("FAIL: scripts/build-paper --prepare-only exited with %d" % r.returncode)
            return 1
        main = os.path.join(tmp, "paper", "cdecom.tex")
        targets = list(mod.scan(main))
        missing = [t for t in targets if t[2] is None]
        print("%d input targets, %d missing" % (len(targets), len(missing)))
        for kind, t, found, first, where in missing:
            print("  missing: %s  (\\%s{%s} at paper/%s)" % (os.path.relpath(first, os.path.join(tmp, "paper")),
                                                             kind, t, where))
        if not targets:
            print("FAIL: no \\input or \\includegraphics found: the parser or the document is broken")
            return 1
        if missing:
            print("FAIL: the report reads files that do not exist (run scripts/reproduce to make results/)")
            return 1
    print("PASS")
    return 0


def check_build(root):
    mod = texinputs(root)
    with tempfile.TemporaryDirectory(prefix="cdecom-report-") as tmp:
        copy_tree(root, tmp)
        r = build_paper(root, tmp)
        print(r.stdout)
        if r.returncode != 0:
            print("FAIL: scripts/build-paper exited with %d" % r.returncode)
            return 1
        pdf = os.path.join(tmp, "paper", "cdecom.pdf")
        log = os.path.join(tmp, "paper", "cdecom.log")
        if not os.path.isfile(pdf) or os.path.getsize(pdf) < 10000:
            print("FAIL: no PDF was written")
            return 1
        problems = mod.log_problems(log)
        for what, item in problems:
            print("  %s: %s" % (what, item))
        if problems:
            print("FAIL: the final LaTeX pass has unresolved references or missing files")
            return 1
    print("PASS")
    return 0


SMALL = r"""\documentclass{article}
\begin{document}
Section~\ref{sec:a}. %s
\section{A}\label{sec:a}
%s
\end{document}
"""


def selftest(root):
    mod = texinputs(root)
    failures = 0
    with tempfile.TemporaryDirectory(prefix="cdecom-report-selftest-") as tmp:
        paper = os.path.join(tmp, "paper")
        os.makedirs(os.path.join(tmp, "results", "tables"))
        os.makedirs(paper)
        main = os.path.join(paper, "cdecom.tex")
        # 1. A missing table, a missing plot and a commented-out input: the first two must be reported.
        with open(main, "w") as f:
            f.write(SMALL % ("", "\\input{../results/tables/nothere.tex}\n"
                                 "\\includegraphics{../results/plots/nothere.png}\n"
                                 "% \\input{commented-out.tex}\n"))
        miss = sorted(os.path.basename(m[2]) for m in mod.missing_targets(main))
        if miss != ["nothere.png", "nothere.tex"]:
            print("FAIL: expected nothere.png and nothere.tex to be reported missing, got %s" % miss)
            failures += 1
        # 2. A present input is found, recursively.
        with open(os.path.join(tmp, "results", "tables", "t.tex"), "w") as f:
            f.write("\\input{inner}\n")
        with open(main, "w") as f:
            f.write(SMALL % ("", "\\input{../results/tables/t.tex}\n"))
        miss = [os.path.basename(m[2]) for m in mod.missing_targets(main)]
        if miss != ["inner.tex"]:
            print("FAIL: expected the nested inner.tex to be reported missing, got %s" % miss)
            failures += 1
        # 3. An undefined reference must be caught in the log of a real LaTeX run.
        with open(main, "w") as f:
            f.write(SMALL % ("See~\\ref{sec:nowhere} and~\\cite{nobody}.", ""))
        subprocess.run(["latexmk", "-pdf", "-interaction=nonstopmode", "cdecom.tex"], cwd=paper,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        log = os.path.join(paper, "cdecom.log")
        kinds = {w for w, _ in mod.log_problems(log)} if os.path.isfile(log) else set()
        if "undefined reference" not in kinds or "undefined citation" not in kinds:
            print("FAIL: an undefined \\ref and \\cite were not detected in the log (found: %s)" % sorted(kinds))
            failures += 1
        # 4. A clean document passes.
        with open(main, "w") as f:
            f.write(SMALL % ("", "Text."))
        subprocess.run(["latexmk", "-C", "cdecom.tex"], cwd=paper, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        subprocess.run(["latexmk", "-pdf", "-interaction=nonstopmode", "cdecom.tex"], cwd=paper,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if mod.log_problems(log):
            print("FAIL: a clean document was reported: %s" % mod.log_problems(log))
            failures += 1
    print("PASS" if failures == 0 else "%d self-test failure(s)" % failures)
    return 1 if failures else 0


def main(argv):
    if len(argv) != 3 or argv[1] not in ("inputs", "build", "selftest"):
        sys.stderr.write(__doc__)
        return 2
    root = os.path.abspath(argv[2])
    if shutil.which("latexmk") is None and argv[1] != "inputs":
        print("FAIL: latexmk is not installed (scripts/setup installs TeX Live)")
        return 1
    return {"inputs": check_inputs, "build": check_build, "selftest": selftest}[argv[1]](root)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
