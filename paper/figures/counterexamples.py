#!/usr/bin/python3
"""Figures of the model and of the counterexamples to the 2012 paper's algorithm (paper §2, §3).

Everything here is geometry: the coordinates of each scenario are the ones of the flaw catalogue, the
paper's steps (Procedure 1, Procedure 3, Algorithm 2's cap rule, Algorithm 3's Case 3) are re-evaluated
literally in Python in the reading the C++ port uses (core/src/paper/), and the true distances are
computed by dense sampling of the arc against the triangle. The script writes one PDF per figure and
a macro file with the computed values that the text quotes, so no value is typed by hand.

Usage: counterexamples.py OUTDIR
"""
import logging
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
logging.getLogger("fontTools").setLevel(logging.ERROR)  # font-subsetting chatter about timestamps
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

plt.rcParams.update({
    "font.size": 9, "font.family": "serif", "font.serif": ["STIXGeneral", "DejaVu Serif"],
    "mathtext.fontset": "stix", "axes.titlesize": 9, "legend.fontsize": 7.5,
    "pdf.fonttype": 42, "svg.hashsalt": "cdecom", "savefig.bbox": "tight", "savefig.pad_inches": 0.02,
})

W = 0.1                      # tube radius of the default section
KAPPA, S = 1.0, math.pi / 2  # default section: centre (-1, 0, 0), arc (cos t - 1, 0, sin t)
C = np.array([-1.0, 0.0, 0.0])
Y = np.array([0.0, 1.0, 0.0])
ARM = "black"
TUBE = "#9ecae1"
FACE = "#fdae6b"
PAPER = "#d62728"
TRUE = "#2ca02c"


def arc_point(theta):
    return np.array([math.cos(theta) - 1.0, 0.0, math.sin(theta)])


def point_segment(p, a, b):
    d = b - a
    t = np.clip(np.dot(p - a, d) / np.dot(d, d), 0.0, 1.0)
    q = a + t * d
    return np.linalg.norm(p - q), q


def point_triangle(p, tri):
    """Exact point-triangle distance (projection if inside, else nearest edge point)."""
    a, b, c = tri
    n = np.cross(b - a, c - a)
    n = n / np.linalg.norm(n)
    h = np.dot(p - a, n)
    f = p - h * n
    inside = all(np.dot(np.cross(v1 - v0, f - v0), n) >= 0 for v0, v1 in ((a, b), (b, c), (c, a)))
    if inside:
        return abs(h), f
    best = min((point_segment(p, v0, v1) for v0, v1 in ((a, b), (b, c), (c, a))), key=lambda r: r[0])
    return best


def arc_triangle_distance(tri, theta_max=S, n=20001):
    """Round-model backbone distance by dense sampling (error below 1e-8 for these scenes)."""
    best = (math.inf, None, None)
    for t in np.linspace(0.0, theta_max, n):
        p = arc_point(t)
        d, q = point_triangle(p, tri)
        if d < best[0]:
            best = (d, t, q)
    # refine around the best sample
    d0, t0, _ = best
    h = theta_max / (n - 1)
    for t in np.linspace(max(0, t0 - h), min(theta_max, t0 + h), 2001):
        p = arc_point(t)
        d, q = point_triangle(p, tri)
        if d < best[0]:
            best = (d, t, q)
    return best


def on_arc(p):
    th = math.atan2(p[2] - C[2], p[0] - C[0]) % (2 * math.pi)
    return th <= S + 1e-15


def plane_of(tri):
    n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    return n / np.linalg.norm(n), tri[0]


def procedure1(tri):
    """Procedure 1 as written: q' = proj_Q(c), p' = proj_P(q'), p on the ray c -> p', q = proj_Q(p)."""
    n, v0 = plane_of(tri)
    h_c = np.dot(C - v0, n)
    qp = C - h_c * n
    pp = qp - np.dot(qp - C, Y) * Y
    direction = (pp - C) / np.linalg.norm(pp - C)
    p = C + 1.0 / KAPPA * direction
    q = p - np.dot(p - v0, n) * n
    return dict(qprime=qp, pprime=pp, p=p, q=q, d=abs(np.dot(p - v0, n)), h_c=h_c, n=n)


def to2d(p):
    return np.array([p[0] - C[0], p[2] - C[2]])


def from2d(u):
    return np.array([u[0] + C[0], 0.0, u[1] + C[2]])


def endpoints_to_edge(e0, e1):
    return min((point_segment(p, e0, e1) + (p,) for p in (arc_point(0), arc_point(S))), key=lambda r: r[0])


def procedure3_edge(e0, e1):
    """Procedure 3 for one edge in the port's reading; returns (d, p on circle, q on edge, branch)."""
    r = 1.0 / KAPPA
    A, B = to2d(e0), to2d(e1)
    D = B - A
    dd = np.dot(D, D)
    cands = []
    bq, cq = np.dot(A, D), np.dot(A, A) - r * r
    disc = bq * bq - dd * cq
    if disc >= 0:
        for t in ((-bq - math.sqrt(disc)) / dd, (-bq + math.sqrt(disc)) / dd):
            if 0 <= t <= 1:
                p = from2d(A + t * D)
                if on_arc(p):
                    d, q = point_segment(p, e0, e1)
                    cands.append((d, p, q, "6(a)"))
                else:
                    d, q, p2 = endpoints_to_edge(e0, e1)
                    cands.append((d, p2, q, "6(b)"))
    if cands:
        return min(cands, key=lambda c: c[0])
    pp = A - (np.dot(A, D) / dd) * D
    inside = np.linalg.norm(pp) < r
    p = from2d(r * pp / np.linalg.norm(pp))
    if not on_arc(p):
        d, q, p2 = endpoints_to_edge(e0, e1)
        return (d, p2, q, "6(e)")
    if not inside:
        d, q = point_segment(p, e0, e1)
        return (d, p, q, "6(c)")
    best = None
    for v in (e0, e1):
        u = to2d(v)
        ppp = from2d(r * u / np.linalg.norm(u))
        d = np.linalg.norm(ppp - v)
        if best is None or d < best[0]:
            best = (d, ppp, v, "6(d)")
    return best


def draw_tube_xz(ax, theta_max=S, label=True):
    """The flat-cap section in its plane P_i (y = 0): annular sector between rho = r - w and r + w."""
    t = np.linspace(0, theta_max, 200)
    outer = np.c_[C[0] + (1 + W) * np.cos(t), (1 + W) * np.sin(t)]
    inner = np.c_[C[0] + (1 - W) * np.cos(t), (1 - W) * np.sin(t)][::-1]
    poly = np.vstack([outer, inner])
    ax.fill(poly[:, 0], poly[:, 1], color=TUBE, alpha=0.7, lw=0, label="section $\\cap P_i$" if label else None)
    ax.plot(C[0] + np.cos(t), np.sin(t), color=ARM, lw=1.2, label="backbone" if label else None)


def save(fig, path):
    # fixed metadata: the same inputs give the same PDF bytes
    fig.savefig(path, metadata={"CreationDate": None, "ModDate": None})


def finish(ax, out, name, fig):
    ax.set_aspect("equal")
    ax.set_xlabel("$x_i$ (m)")
    ax.set_ylabel("$z_i$ (m)")
    save(fig, os.path.join(out, name + ".pdf"))
    plt.close(fig)


def fmt(v, digits=4):
    return ("%.*g" % (digits, v))


# --------------------------------------------------------------------------------------------------
def fig_model(out, macros):
    """Conventions: frame, centre at -x/kappa, fan-shaped cross-section cs_i, planes H_{i-1}, H_i."""
    fig, ax = plt.subplots(figsize=(3.3, 3.0))
    th = math.radians(70)
    t = np.linspace(0, th, 200)
    outer = np.c_[C[0] + (1 + W * 2) * np.cos(t), (1 + W * 2) * np.sin(t)]
    inner = np.c_[C[0] + (1 - W * 2) * np.cos(t), (1 - W * 2) * np.sin(t)][::-1]
    poly = np.vstack([outer, inner])
    ax.fill(poly[:, 0], poly[:, 1], color=TUBE, alpha=0.7, lw=0)
    ax.plot(C[0] + np.cos(t), np.sin(t), color=ARM, lw=1.5)
    # in P_i the end planes H_{i-1}, H_i appear as the rays L_{i,1}, L_{i,2} bounding cs_i
    ax.plot([C[0], C[0] + 1.4], [0, 0], "k--", lw=0.6)
    ax.plot([C[0], C[0] + 1.4 * math.cos(th)], [0, 1.4 * math.sin(th)], "k--", lw=0.6)
    ax.text(C[0] + 0.55, -0.07, "$L_{i,1} \\subset H_{i-1}$", fontsize=8, ha="center", va="top")
    ax.text(C[0] + 1.42 * math.cos(th), 1.42 * math.sin(th), "$L_{i,2} \\subset H_i$", fontsize=8,
            ha="center", va="bottom")
    # frame at the base
    ax.annotate("", (0, 0.32), (0, 0), arrowprops=dict(arrowstyle="->", lw=1))
    ax.annotate("", (0.3, 0), (0, 0), arrowprops=dict(arrowstyle="->", lw=1))
    ax.text(0.31, 0.0, "$x_i$", va="center")
    ax.text(0.03, 0.32, "$z_i$", ha="left")
    ax.text(0.02, -0.07, "$o_i = p_{i-1}$", fontsize=8, va="top")
    ax.plot([C[0]], [0], "ko", ms=3)
    ax.text(C[0], -0.07, "$c_i$", fontsize=8, ha="center", va="top")
    # polar coordinates
    ang = np.linspace(0, th, 50)
    ax.plot(C[0] + 0.25 * np.cos(ang), 0.25 * np.sin(ang), color="gray", lw=0.6)
    ax.text(C[0] + 0.27 * math.cos(th / 2), 0.27 * math.sin(th / 2), "$\\Theta_i = \\kappa_i s_i$", fontsize=7)
    ax.annotate("", (C[0] + (1 + 2 * W) * math.cos(0.55), (1 + 2 * W) * math.sin(0.55)),
                (C[0] + (1 - 2 * W) * math.cos(0.55), (1 - 2 * W) * math.sin(0.55)),
                arrowprops=dict(arrowstyle="<->", lw=0.7))
    ax.text(C[0] + (1 + 2.6 * W) * math.cos(0.6), (1 + 2.6 * W) * math.sin(0.6), "$2w_i$", fontsize=8)
    ax.set_xlim(-1.15, 0.62)
    ax.set_ylim(-0.2, 1.5)
    ax.set_aspect("equal")
    ax.axis("off")
    save(fig, os.path.join(out, "model_section.pdf"))
    plt.close(fig)


def fig_flaw1(out, macros):
    """#1: straight section, tilted face plane x + z = 1.07 cutting the tip disc's rim."""
    c0 = 1.07
    tri = [np.array(v) for v in ((-1, -1, c0 + 1), (1, -1, c0 - 1), (0, 2, c0))]
    n, v0 = plane_of(tri)
    tip = np.array([0.0, 0.0, 1.0])
    d_axis = abs(np.dot(tip - v0, n))           # Alg 2: distance from the axis segment to Q_j (at p = tip)
    q = tip - np.dot(tip - v0, n) * n           # foot q on Q_j, beyond H_1 (z = 1)
    rim = np.array([W, 0.0, 1.0])
    depth = np.dot(rim - v0, n)                 # the rim point lies on the far side of Q_j
    fig, ax = plt.subplots(figsize=(3.2, 2.6))
    ax.fill([-W, W, W, -W], [0, 0, 1, 1], color=TUBE, alpha=0.7, lw=0, label="section $\\cap\\,\\{y=0\\}$")
    ax.plot([0, 0], [0, 1], color=ARM, lw=1.2, label="backbone")
    # the part of the tube beyond the plane (x + z > c0)
    xs = np.array([c0 - 1, W, W])
    zs = np.array([1, 1, c0 - W])
    ax.fill(xs, zs, color=PAPER, alpha=0.8, lw=0, label="tube beyond $Q_j$: a collision")
    xx = np.linspace(-0.05, 0.2, 10)
    ax.plot(xx, c0 - xx, color="#e6550d", lw=1.4, label="face plane $Q_j$: $x+z=%s$" % fmt(c0, 3))
    ax.axhline(1, color="gray", lw=0.7, ls="--")
    ax.text(-0.2, 1.005, "$H_1$", color="gray", fontsize=8, va="bottom")
    ax.plot(*tip[[0, 2]], "ko", ms=3)
    ax.plot(*q[[0, 2]], "o", color=PAPER, ms=3)
    ax.annotate("", q[[0, 2]], tip[[0, 2]], arrowprops=dict(arrowstyle="-", color=PAPER, lw=0.8))
    ax.text(tip[0] - 0.015, tip[2] - 0.035, "$p=p_1$", fontsize=8, ha="right")
    ax.text(q[0] + 0.01, q[2] + 0.005, "$q$ (beyond $H_1$)", fontsize=8, color=PAPER)
    ax.set_xlim(-0.22, 0.24)
    ax.set_ylim(0.78, 1.12)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=2, frameon=False)
    finish(ax, out, "flaw1_tilted_cap", fig)
    macros["FlawOneOffset"] = fmt(c0, 3)
    macros["FlawOneAxisDist"] = fmt(d_axis, 3)
    macros["FlawOneRimDepth"] = fmt(depth, 3)
    macros["FlawOneFootZ"] = fmt(q[2], 4)


def fig_flaw2(out, macros):
    """#2: Algorithm 3 Case 3 tests only the point of l nearest to c_i."""
    tri = [np.array(v, float) for v in ((-3, -1, 0.5), (1, -1, 0.5), (-1, 2, 0.5))]
    # l = f_j ∩ P_i (y = 0)
    pts = []
    for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
        if (a[1] <= 0 <= b[1]) or (b[1] <= 0 <= a[1]):
            if a[1] != b[1]:
                t = -a[1] / (b[1] - a[1])
                pts.append(a + t * (b - a))
    v1, v2 = pts
    rho = [np.linalg.norm(to2d(v)) for v in (v1, v2)]
    # nearest point of l to c
    d = v2 - v1
    t = np.clip(np.dot(C - v1, d) / np.dot(d, d), 0, 1)
    qn = v1 + t * d
    rho_q = np.linalg.norm(to2d(qn))
    theta_q = math.degrees(math.atan2(*to2d(qn)[::-1]))
    # where the backbone pierces the face (arc at z = 0.5 -> sin(theta) = 0.5)
    th_pierce = math.asin(0.5)
    pierce_inside = point_triangle(arc_point(th_pierce), tri)[0] < 1e-12
    fig, ax = plt.subplots(figsize=(3.4, 2.2))
    draw_tube_xz(ax)
    ax.plot([v1[0], v2[0]], [v1[2], v2[2]], color="#e6550d", lw=1.6, label="$l = f_j \\cap P_i$")
    ax.plot([C[0], qn[0]], [C[2], qn[2]], color=PAPER, lw=0.8, ls="--")
    ax.plot(*qn[[0, 2]], "o", color=PAPER, ms=3.5, label="Case 3's test point $q$ (in the hole)")
    pierce = arc_point(th_pierce)
    ax.plot(*pierce[[0, 2]], "*", color=TRUE, ms=9, label="true crossing, $d = 0$")
    ax.plot(*C[[0, 2]], "k+", ms=6)
    ax.text(C[0], C[2] - 0.12, "$c_i$", ha="center", fontsize=8)
    for v in (v1, v2):
        ax.plot(*v[[0, 2]], "o", color="#e6550d", ms=3)
    ax.text(v1[0], v1[2] + 0.06, "$v_1$", fontsize=8)
    ax.text(v2[0], v2[2] + 0.06, "$v_2$", fontsize=8)
    ax.set_xlim(-2.5, 0.55)
    ax.set_ylim(-0.2, 1.2)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.42), ncol=2, frameon=False)
    finish(ax, out, "flaw2_case3_annulus", fig)
    macros["FlawTwoRhoEnds"] = fmt(min(rho), 3)
    macros["FlawTwoRhoQ"] = fmt(rho_q, 3)
    macros["FlawTwoThetaQ"] = fmt(theta_q, 3)
    macros["FlawTwoPierceDeg"] = fmt(math.degrees(th_pierce), 3)
    assert pierce_inside, "the backbone must pierce the face in scenario #2"
    macros["FlawTwoTrueDist"] = "0"
    macros["FlawTwoProcOne"] = fmt(procedure1(tri)["d"], 3)


def fig_flaw4a(out, macros):
    """#4a: Procedure 1 returns the far-side extreme point when cir_i crosses Q_j."""
    tri = [np.array(v) for v in ((-0.99, 0.084, 0.98), (-0.95, 0.1, 1.02), (-1.03, 0.068, 1.02))]
    pr = procedure1(tri)
    n, v0 = pr["n"], tri[0]
    d_true, t_true, _ = arc_triangle_distance(tri)
    # signed height of the full circle above Q_j
    t = np.linspace(0, 2 * math.pi, 721)
    h = np.array([np.dot(C + np.array([math.cos(a), 0, math.sin(a)]) - v0, n) for a in t])
    cross = [math.degrees(t[k] + (t[k + 1] - t[k]) * h[k] / (h[k] - h[k + 1]))
             for k in range(len(t) - 1) if h[k] * h[k + 1] < 0]
    p_theta = math.degrees(math.atan2(pr["p"][2] - C[2], pr["p"][0] - C[0])) % 360
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(6.4, 3.0), gridspec_kw=dict(width_ratios=[1, 1.25]))
    # (a) plane P_i: the circle, the arc, the trace of Q_j, Procedure 1's points and the face
    tt = np.linspace(0, 2 * math.pi, 400)
    ax.plot(C[0] + np.cos(tt), np.sin(tt), color="gray", lw=0.6, ls=":", label="cir$_i$")
    draw_tube_xz(ax, label=False)
    ax.plot(C[0] + np.cos(np.linspace(0, S, 100)), np.sin(np.linspace(0, S, 100)), color=ARM, lw=1.4,
            label="seg$_i$")
    # trace of Q_j in y = 0: n_x x + n_z z = n.v0
    k = np.dot(n, v0)
    if abs(n[2]) < 1e-12:  # Q_j contains the z direction: its trace is the line x = k / n_x
        ax.plot([k / n[0]] * 2, [-1.2, 1.3], color="#e6550d", lw=1.0, label="$Q_j \\cap P_i$")
    else:
        xs = np.linspace(-2.2, 0.3, 2)
        ax.plot(xs, (k - n[0] * xs) / n[2], color="#e6550d", lw=1.0, label="$Q_j \\cap P_i$")
    f2 = np.array([[v[0], v[2]] for v in tri])
    ax.fill(f2[:, 0], f2[:, 1], color="#e6550d", lw=0)
    ax.plot(*pr["pprime"][[0, 2]], "s", color=PAPER, ms=3, label="$p'$")
    ax.plot(*pr["p"][[0, 2]], "o", color=PAPER, ms=4, label="Procedure 1's $p$")
    ax.plot([C[0], pr["p"][0]], [C[2], pr["p"][2]], color=PAPER, lw=0.7, ls="--")
    tip = arc_point(t_true)
    ax.plot(*tip[[0, 2]], "*", color=TRUE, ms=8, label="true nearest (tip)")
    for cdeg in cross:
        pc = C + np.array([math.cos(math.radians(cdeg)), 0, math.sin(math.radians(cdeg))])
        ax.plot(pc[0], pc[2], "x", color="#e6550d", ms=5)
    ax.plot(*C[[0, 2]], "k+", ms=6)
    ax.set_xlim(-2.3, 0.4)
    ax.set_ylim(-1.25, 1.35)
    ax.set_aspect("equal")
    ax.set_xlabel("$x_i$ (m)")
    ax.set_ylabel("$z_i$ (m)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.25), frameon=False, ncol=2)
    ax.set_title("(a) in the plane $P_i$")
    # (b) height of cir_i above Q_j against the polar angle
    bx.axvspan(0, 90, color=TUBE, alpha=0.6, lw=0, label="arc range $[0, \\Theta_i]$")
    bx.plot(np.degrees(t), h, color=ARM, lw=1.0, label="height of cir$_i$ above $Q_j$")
    bx.axhline(0, color="#e6550d", lw=0.8)
    bx.axhline(W, color="gray", lw=0.6, ls="--")
    bx.axhline(-W, color="gray", lw=0.6, ls="--")
    bx.text(362, W, "$\\pm w$", fontsize=7, va="center")
    ph = np.dot(pr["p"] - v0, n)
    bx.plot([p_theta], [ph], "o", color=PAPER, ms=4, label="Procedure 1: $|h(p)|$ = %s" % fmt(pr["d"], 3))
    for cdeg in cross:
        bx.plot([cdeg], [0], "x", color="#e6550d", ms=5)
    bx.set_xlim(0, 360)
    bx.set_xticks([0, 90, 180, 270, 360])
    bx.set_xlabel("polar angle $\\theta$ about $c_i$ (deg)")
    bx.set_ylabel("height (m)")
    bx.legend(loc="upper center", bbox_to_anchor=(0.5, -0.25), frameon=False, ncol=2)
    bx.set_title("(b) cir$_i$ crosses $Q_j$: the true minimum is 0")
    fig.tight_layout()
    save(fig, os.path.join(out, "flaw4a_procedure1.pdf"))
    plt.close(fig)
    macros["FlawFourProcOne"] = fmt(pr["d"], 3)
    macros["FlawFourTrueDist"] = fmt(d_true, 3)
    macros["FlawFourCrossDeg"] = "%.0f" % min(c for c in cross if c > 90)
    macros["FlawFourPDeg"] = fmt(p_theta, 3)


def fig_flaw6(out, macros):
    """#6: Procedure 3 measures edges through their projection onto P_i."""
    tri = [np.array(v) for v in ((-0.3, 0.05, 0.7), (-1.4, 0.2, 0.0), (-0.6, 0.5, -0.9))]
    pr1 = procedure1(tri)
    edges = [(tri[k], tri[(k + 1) % 3]) for k in range(3)]
    res = [procedure3_edge(a, b) for a, b in edges]
    best = min(res, key=lambda r: r[0])
    d_true, t_true, q_true = arc_triangle_distance(tri)
    fig, ax = plt.subplots(figsize=(3.4, 3.1))
    tt = np.linspace(0, 2 * math.pi, 400)
    ax.plot(C[0] + np.cos(tt), np.sin(tt), color="gray", lw=0.6, ls=":")
    draw_tube_xz(ax)
    f2 = np.array([[v[0], v[2]] for v in tri] + [[tri[0][0], tri[0][2]]])
    ax.fill(f2[:-1, 0], f2[:-1, 1], color=FACE, alpha=0.35, lw=0)
    ax.plot(f2[:, 0], f2[:, 1], color="#e6550d", lw=1.0, label="edges projected onto $P_i$")
    for v, name in zip(tri, ("$V_0$", "$V_1$", "$V_2$")):
        left = v[0] < -1.0  # keep the label off the centre marker
        ax.text(v[0] + (-0.04 if left else 0.03), v[2] + (0.08 if left else 0), "%s ($y$=%s)" % (name, fmt(v[1], 2)),
                fontsize=7, va="center", ha="right" if left else "left")
    ax.plot([best[1][0], best[2][0]], [best[1][2], best[2][2]], color=PAPER, lw=1.2,
            label="Procedure 3: %s" % fmt(best[0], 3))
    ax.plot(*best[1][[0, 2]], "o", color=PAPER, ms=3)
    pa = arc_point(t_true)
    ax.plot([pa[0], q_true[0]], [pa[2], q_true[2]], color=TRUE, lw=2)
    ax.plot(*pa[[0, 2]], "*", color=TRUE, ms=8, label="true: %s (arc at %s$^\\circ$)" % (
        fmt(d_true, 3), fmt(math.degrees(t_true), 3)))
    ax.plot(*C[[0, 2]], "k+", ms=6)
    ax.set_xlim(-1.9, 0.45)
    ax.set_ylim(-1.05, 1.25)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=1, frameon=False)
    finish(ax, out, "flaw6_procedure3", fig)
    macros["FlawSixProcOne"] = fmt(pr1["d"], 3)
    macros["FlawSixProcThree"] = fmt(best[0], 3)
    macros["FlawSixTrueDist"] = fmt(d_true, 3)
    macros["FlawSixTrueDeg"] = fmt(math.degrees(t_true), 3)


def fig_subarcs(out, macros):
    """§4: a 200-degree section split into sub-arcs of at most 90 degrees, their wedges and Bezier data."""
    theta = math.radians(200)
    m = max(1, math.ceil(theta / (math.pi / 2)))
    fig, ax = plt.subplots(figsize=(3.3, 3.0))
    tt = np.linspace(0, theta, 300)
    ax.fill(np.r_[C[0] + 1.1 * np.cos(tt), C[0] + 0.9 * np.cos(tt[::-1])],
            np.r_[1.1 * np.sin(tt), 0.9 * np.sin(tt[::-1])], color=TUBE, alpha=0.7, lw=0)
    ax.plot(C[0] + np.cos(tt), np.sin(tt), color=ARM, lw=1.3)
    colors = ["#e6550d", "#31a354", "#756bb1", "#3182bd"]
    for j in range(m):
        a0, a1 = j * theta / m, (j + 1) * theta / m
        half = (a1 - a0) / 2
        b0 = np.array([C[0] + math.cos(a0), math.sin(a0)])
        b2 = np.array([C[0] + math.cos(a1), math.sin(a1)])
        t0 = np.array([-math.sin(a0), math.cos(a0)])
        ell = 1.0 * (a1 - a0)
        b1 = b0 + (ell / 2) * (math.tan(half) / half) * t0
        col = colors[j % len(colors)]
        ax.plot([b0[0], b1[0], b2[0]], [b0[1], b1[1], b2[1]], "--", color=col, lw=0.8)
        ax.plot([b0[0], b1[0], b2[0]], [b0[1], b1[1], b2[1]], "o", color=col, ms=3)
        for a in (a0, a1):
            ax.plot([C[0], C[0] + 1.35 * math.cos(a)], [0, 1.35 * math.sin(a)], color="gray", lw=0.5)
        am = (a0 + a1) / 2
        ax.text(C[0] + 0.6 * math.cos(am), 0.6 * math.sin(am), "$W_%d$" % (j + 1), ha="center",
                va="center", fontsize=8, color=col)
    ax.plot(*C[[0, 2]], "k+", ms=6)
    ax.text(C[0] + 0.04, -0.12, "torus axis", fontsize=7)
    ax.set_aspect("equal")
    ax.axis("off")
    save(fig, os.path.join(out, "exact_subarcs.pdf"))
    plt.close(fig)
    macros["SubarcExampleDeg"] = fmt(math.degrees(theta), 3)
    macros["SubarcExampleCount"] = str(m)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                             "generated")
    os.makedirs(out, exist_ok=True)
    macros = {}
    for f in (fig_model, fig_flaw1, fig_flaw2, fig_flaw4a, fig_flaw6, fig_subarcs):
        f(out, macros)
    lines = ["% generated by paper/figures/counterexamples.py; do not edit"]
    for k, v in sorted(macros.items()):
        lines.append("\\newcommand{\\%s}{%s}" % (k, v))
    tmp = os.path.join(out, ".flawvalues.tex.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, os.path.join(out, "flawvalues.tex"))
    for k, v in sorted(macros.items()):
        print("%s = %s" % (k, v))


if __name__ == "__main__":
    main()
