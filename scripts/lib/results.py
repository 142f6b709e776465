"""Shared helpers for every generated table: atomic writes, CSV + Markdown + LaTeX, provenance."""
import csv as csv_module
import datetime
import io
import hashlib
import json
import os
import platform
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def write_atomically(path, text):
    """Temporary file beside the target, then rename: an interrupted run never leaves half a file."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix=".tmp-")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def save_figure(fig, plots, stem):
    """PLOTS/STEM.png and PLOTS/STEM.svg of a matplotlib figure, each written atomically."""
    os.makedirs(plots, exist_ok=True)
    for ext in ("png", "svg"):
        buf = io.BytesIO() if ext == "png" else io.StringIO()
        fig.savefig(buf, format=ext, dpi=130 if ext == "png" else None, bbox_inches="tight")
        fd, tmp = tempfile.mkstemp(dir=plots, prefix=".tmp-")
        with os.fdopen(fd, "wb" if ext == "png" else "w") as f:
            f.write(buf.getvalue())
        os.replace(tmp, os.path.join(plots, stem + "." + ext))


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


# What a run generates (never counted as a change to the sources it ran from).
GENERATED_PATHS = ["results", "paper/cdecom.pdf"]


def source_state():
    """(revision, dirty): the checked-out commit and whether anything outside the generated outputs
    differs from it (tracked changes or untracked, unignored files)."""
    try:
        rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        status = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "."] +
                                [":(exclude)%s" % p for p in GENERATED_PATHS],
                                capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown", True
    return rev, bool(status)


def load_average():
    try:
        with open("/proc/loadavg") as f:
            return [float(x) for x in f.read().split()[:3]]
    except (OSError, ValueError):
        return None


def provenance(build_dir, datasets=None, extra=None):
    """The sidecar of a table: git revision, date, machine, compiler, libraries, dataset checksums."""
    rev, dirty = source_state()
    meta = {
        "git_revision": rev + ("-dirty" if dirty else ""),
        "git_dirty": dirty,
        "allow_dirty": os.environ.get("CDECOM_ALLOW_DIRTY") == "1",
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "cpu_model": cpu_model(),
        "cores": os.cpu_count(),
        "load_average_at_write": load_average(),
    }
    try:
        with open(os.path.join(build_dir, "provenance.json")) as f:
            meta.update(json.load(f))
    except OSError:
        meta["build"] = "unknown (no provenance.json in %s)" % build_dir
    if datasets:
        meta["datasets_sha256"] = {os.path.basename(p): sha256(p) for p in datasets}
    if extra:
        meta.update(extra)
    return meta


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sha256_of_files(paths):
    h = hashlib.sha256()
    for p in paths:
        h.update(os.path.basename(p).encode() + b"\0" + sha256(p).encode())
    return h.hexdigest()


def _tex_escape(s):
    return str(s).replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("%", r"\%").replace("&", r"\&").replace("#", r"\#")


def write_table(stem, columns, rows, meta, caption):
    """Writes STEM.csv (source of truth), STEM.md, STEM.tex and STEM.meta.json, each atomically."""
    buf = io.StringIO()
    writer = csv_module.writer(buf, lineterminator="\n")  # quotes cells with commas or quotes
    writer.writerow(columns)
    writer.writerows([[str(v) for v in r] for r in rows])
    csv = buf.getvalue()
    md = "| " + " | ".join(columns) + " |\n|" + "---|" * len(columns) + "\n"
    md += "".join("| " + " | ".join(str(v) for v in r) + " |\n" for r in rows)
    tex = "\\begin{tabular}{" + "l" * len(columns) + "}\n\\hline\n"
    tex += " & ".join(_tex_escape(c) for c in columns) + " \\\\\n\\hline\n"
    tex += "".join(" & ".join(_tex_escape(v) for v in r) + " \\\\\n" for r in rows) + "\\hline\n\\end{tabular}\n"
    write_atomically(stem + ".csv", csv)
    write_atomically(stem + ".md", "<!-- generated; do not edit -->\n\n**" + caption + "**\n\n" + md)
    write_atomically(stem + ".tex", "% generated; do not edit\n" + tex)
    write_atomically(stem + ".meta.json", json.dumps(dict(meta, caption=caption, columns=columns), indent=2) + "\n")
