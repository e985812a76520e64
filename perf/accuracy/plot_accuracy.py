# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The resection authors.
"""Plots of the P3P accuracy suite (perf/accuracy/accuracy_p3p.cpp) and the refresh of doc/accuracy.md.

Usage (Debian's interpreter, which has numpy; matplotlib is the package python3-matplotlib):
    /usr/bin/python3 perf/accuracy/plot_accuracy.py DIR [--doc doc/accuracy.md]

Reads DIR/p3p_accuracy.csv, DIR/p3p_cdf.csv, DIR/p3p_tables.md and DIR/p3p_run.txt (written by
accuracy_p3p --out DIR) and writes into DIR:
    p3p_error_cdf.png        CDF of the rotation error and tails (1 - CDF) of the rotation and
                             translation error of the best solution, per solver, one column per
                             noise level (General family)
    p3p_danger_cylinder.png  failure rate and median error vs the distance rho to the danger
                             cylinder, per solver, noise-free and at the largest noise level
    p3p_families.png         success rate per degenerate family and solver (noise-free)
With --doc, every block between <!-- BEGIN generated: NAME --> and <!-- END generated: NAME -->
of that Markdown file is replaced by DIR/NAME (e.g. p3p_tables.md, p3p_run.txt,
relative_tables.md), so the page always shows the tables of the last run.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter  # noqa: E402

# Labels and styles, one per solver key of accuracy_p3p.
SOLVERS = [
    ("resection_solveP3P", "cv::resection::solveP3P", "#1f77b4", "-"),
    ("resection_core", "resection core (kernel)", "#17becf", "--"),
    ("resection_core_approx", "resection core + approximate", "#8c564b", "-"),
    ("cv_P3P", "cv::solveP3P P3P", "#d62728", "-"),
    ("cv_AP3P", "cv::solveP3P AP3P", "#ff7f0e", "-."),
    ("opengv_kneip", "OpenGV p3p_kneip", "#2ca02c", "-"),
    ("opengv_gao", "OpenGV p3p_gao", "#9467bd", ":"),
]
LABEL = {k: lab for k, lab, _, _ in SOLVERS}
COLOR = {k: c for k, _, c, _ in SOLVERS}
STYLE = {k: s for k, _, _, s in SOLVERS}

BEGIN_PREFIX = "<!-- BEGIN generated:"
END_PREFIX = "<!-- END generated:"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(s):
    return float(s) if s not in ("", "nan") else math.nan


def present(keys):
    return [k for k, _, _, _ in SOLVERS if k in keys]


def plot_cdf(cdf_rows, out_png):
    """Row 1: CDF of the rotation error; rows 2-3: its tail 1 - CDF (log scale) for the rotation
    and the translation error, where the solvers differ."""
    rows = [r for r in cdf_rows if r["family"] == "General"]
    noises = sorted({float(r["noise_px"]) for r in rows})
    keys = present({r["solver"] for r in rows})
    panels = [
        ("rot_rad", "rotation error (rad)", False),
        ("rot_rad", "rotation error (rad)", True),
        ("trans_rel", "station error / scene scale", True),
    ]
    fig, axes = plt.subplots(len(panels), len(noises), figsize=(5.2 * len(noises), 12.5),
                             squeeze=False)
    for col, sigma in enumerate(noises):
        for row, (field, what, tail) in enumerate(panels):
            ax = axes[row][col]
            for k in keys:
                pts = [
                    (number(r[field]), float(r["quantile"]))
                    for r in rows
                    if r["solver"] == k and float(r["noise_px"]) == sigma
                ]
                pts = [(x, q) for x, q in pts if math.isfinite(x) and x > 0.0]
                if not pts:
                    continue
                ys = [1.0 - q for _, q in pts] if tail else [q for _, q in pts]
                ax.plot([x for x, _ in pts], ys, STYLE[k], color=COLOR[k], label=LABEL[k],
                        linewidth=1.6)
            ax.set_xscale("log")
            if tail:
                ax.set_yscale("log")
                ax.set_ylim(1e-5, 1.0)
                ylabel = "fraction of instances with error > x"
            else:
                ax.set_ylim(0.0, 1.0)
                ylabel = "fraction of instances with error <= x"
            ax.grid(True, which="major", alpha=0.35)
            ax.set_xlabel(what + ", best solution")
            if col == 0:
                ax.set_ylabel(ylabel)
            ax.set_title("General, noise %g px%s" % (sigma, " (tail)" if tail else ""))
            if col == 0 and row == 1:
                ax.legend(loc="lower left", fontsize=8)
    fig.suptitle(
        "P3P errors on the same 10^6-instance General sets, per noise level: CDF (top) and tails "
        "(log scale); an instance without a solution counts as infinite error",
        fontsize=11,
    )
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(out_png, dpi=100)
    plt.close(fig)


def plot_cylinder(rows, out_png):
    rows = [r for r in rows if r["group"] == "cylinder"]
    noises = sorted({float(r["noise_px"]) for r in rows})
    keys = present({r["solver"] for r in rows})
    rhos = sorted({number(r["rho"]) for r in rows})
    positive = [x for x in rhos if x > 0.0]
    zero_at = min(positive) / 100.0 if positive else 1e-12  # where rho = 0 is drawn

    def xpos(rho):
        return rho if rho > 0.0 else zero_at

    fig, axes = plt.subplots(2, len(noises), figsize=(6.2 * len(noises), 8.5), squeeze=False)
    for col, sigma in enumerate(noises):
        sub = [r for r in rows if float(r["noise_px"]) == sigma]
        tau = number(sub[0]["tolerance"]) if sub else math.nan
        count = sub[0]["instances"] if sub else "?"
        for k in keys:
            pts = sorted(
                (number(r["rho"]), 1.0 - number(r["success_rate"]), number(r["median_err"]))
                for r in sub
                if r["solver"] == k
            )
            xs = [xpos(p[0]) for p in pts]
            axes[0][col].plot(
                xs, [100.0 * p[1] for p in pts], STYLE[k], marker="o", markersize=3.5,
                color=COLOR[k], label=LABEL[k], linewidth=1.5,
            )
            med = [(x, p[2]) for x, p in zip(xs, pts) if math.isfinite(p[2]) and p[2] > 0.0]
            axes[1][col].plot(
                [m[0] for m in med], [m[1] for m in med], STYLE[k], marker="o", markersize=3.5,
                color=COLOR[k], label=LABEL[k], linewidth=1.5,
            )
        for row in range(2):
            ax = axes[row][col]
            ax.set_xscale("log")
            ticks = [zero_at] + [10.0**e for e in range(int(math.floor(math.log10(min(positive)))), 1)
                                 if positive]
            ax.xaxis.set_major_locator(FixedLocator(ticks))
            ax.xaxis.set_major_formatter(
                FuncFormatter(lambda v, _p: "0" if v == zero_at else "$10^{%d}$" % round(math.log10(v)))
            )
            ax.xaxis.set_minor_locator(FixedLocator([]))
            ax.grid(True, which="major", alpha=0.35)
            ax.set_xlabel("relative distance rho of the station from the danger cylinder")
        axes[0][col].set_ylabel("failure rate (%%): best solution not within tau = %.3g" % tau)
        axes[0][col].set_title("noise %g px, %s instances per point" % (sigma, count))
        axes[1][col].set_yscale("log")
        axes[1][col].set_ylabel("median error of the best solution")
        axes[0][col].legend(fontsize=8)
    fig.suptitle("P3P near the danger cylinder (DangerCylinder family, fixed rho, both sides)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def plot_families(rows, out_png):
    rows = [r for r in rows if r["group"] == "family"]
    families = []
    for r in rows:
        if r["family"] not in families:
            families.append(r["family"])
    keys = present({r["solver"] for r in rows})
    fig, ax = plt.subplots(figsize=(13, 5.2))
    width = 0.8 / max(1, len(keys))
    for j, k in enumerate(keys):
        vals = []
        for fam in families:
            m = [r for r in rows if r["family"] == fam and r["solver"] == k]
            vals.append(100.0 * number(m[0]["success_rate"]) if m else math.nan)
        ax.bar([i + (j - (len(keys) - 1) / 2.0) * width for i in range(len(families))], vals,
               width, color=COLOR[k], label=LABEL[k])
    ax.set_xticks(range(len(families)))
    ax.set_xticklabels(families, rotation=20, ha="right")
    ax.set_ylabel("success rate (%), noise-free, tau = 1e-6")
    ax.set_ylim(0, 105)
    ax.grid(True, axis="y", alpha=0.35)
    ax.legend(fontsize=8, ncol=3, loc="lower left")
    ax.set_title("P3P on the degenerate families of doc/p3p.md (same instances for every solver)")
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def refresh_doc(doc, directory):
    """Replace every block <!-- BEGIN generated: NAME --> ... <!-- END generated: NAME --> of doc
    by DIR/NAME: Markdown as it is, a .txt file as a bullet list (one line per item)."""
    with open(doc) as f:
        text = f.read()
    found = 0
    pos = 0
    while True:
        b = text.find(BEGIN_PREFIX, pos)
        if b < 0:
            break
        e = text.find("-->", b)
        name = text[b + len(BEGIN_PREFIX):e].strip()
        end_marker = "%s %s -->" % (END_PREFIX, name)
        stop = text.find(end_marker, e)
        if stop < 0:
            sys.exit("plot_accuracy: %s: no '%s'" % (doc, end_marker))
        path = os.path.join(directory, name)
        if not os.path.exists(path):
            print("plot_accuracy: %s missing, block left as it was" % path)
            pos = stop + len(end_marker)
            continue
        with open(path) as f:
            content = f.read().strip()
        if name.endswith(".txt"):
            content = "\n".join("- " + line for line in content.splitlines() if line.strip())
        replacement = "%s %s -->\n\n%s\n\n" % (BEGIN_PREFIX, name, content)
        text = text[:b] + replacement + text[stop:]
        pos = b + len(replacement) + len(end_marker)
        found += 1
    if not found:
        sys.exit("plot_accuracy: %s has no generated blocks" % doc)
    with open(doc, "w") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("directory")
    ap.add_argument("--doc", help="Markdown page whose generated section is refreshed")
    a = ap.parse_args()
    rows = read_csv(os.path.join(a.directory, "p3p_accuracy.csv"))
    cdf = read_csv(os.path.join(a.directory, "p3p_cdf.csv"))
    plot_cdf(cdf, os.path.join(a.directory, "p3p_error_cdf.png"))
    plot_cylinder(rows, os.path.join(a.directory, "p3p_danger_cylinder.png"))
    plot_families(rows, os.path.join(a.directory, "p3p_families.png"))
    if a.doc:
        refresh_doc(a.doc, a.directory)
    print("plot_accuracy: wrote the PNGs into %s" % a.directory)


if __name__ == "__main__":
    main()
