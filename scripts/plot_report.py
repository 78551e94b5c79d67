#!/usr/bin/env python3
"""Plots of a grainczm suite report folder (called by `grainczm suite`):
ucs_stress_strain.png (Fig. 11a analogue), ucs_volumetric.png (Fig. 11b),
brazilian.png (Fig. 10), envelope.png (peaks and the Mohr-Coulomb fit),
fracture_<test>.png (cracked interfaces on the grain structure, coloured by
mode, at the snapshot nearest the peak and at the end), and report.html (a
rendering of report.md)."""
import csv
import glob
import html
import json
import re
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else None


def cracks(s, kind):
    names = {"tensile": ["softening_tensile", "broken_tensile", "softening_mixed", "broken_mixed"],
             "shear": ["softening_shear", "broken_shear", "softening_mixed", "broken_mixed"]}[kind]
    total = [sum(v) for v in zip(*[s["points_" + n] for n in names])]
    return [b - a for a, b in zip([0.0] + total[:-1], total)]


def table_4_value(report, name):
    """A grainczm value of the report's Table 4 (MPa), or None."""
    path = os.path.join(report, "results.json")
    if not os.path.isfile(path):
        return None
    for row in json.load(open(path)).get("table_4", []):
        if row["property"] == name:
            return row["grainczm"]
    return None


def on_rising_branch(stress, strain, value):
    """The point where the curve first reaches value before the peak,
    interpolated between the recorded states, or None."""
    peak = max(range(len(stress)), key=lambda i: stress[i])
    for i in range(1, peak + 1):
        if stress[i] >= value > stress[i - 1] or stress[i] == value:
            w = (value - stress[i - 1]) / (stress[i] - stress[i - 1]) if stress[i] != stress[i - 1] else 1
            return strain[i - 1] + w * (strain[i] - strain[i - 1]), value
    return None


def ucs_plots(report, test, ci, cd):
    """Fig. 11a and 11b of the seed: the stress against the axial and the
    lateral strain, with CI marked and the incremental tensile and shear
    cracks on an axis of their own below; the volumetric strain with CD
    marked. The lateral strain is clipped where it would take more than the
    axial curve's width (its post-collapse tail would squeeze the axial
    curve), and the clip is said on the plot."""
    s = read(os.path.join(report, test, "statistics.csv"))
    stress = [0.0] + [v / 1e6 for v in s["axial_stress_Pa"]]
    axial = [0.0] + [100 * e for e in s["axial_strain"]]
    lateral = [0.0] + [-100 * e for e in s["lateral_strain"]]
    right = 1.05 * max(axial)
    left = -min(max(-min(lateral), 0.0), max(axial)) * 1.05
    fig, (ax, axc) = plt.subplots(2, 1, figsize=(7, 6), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.2]})
    ax.plot(axial, stress, "k-", label="axial strain")
    ax.plot(lateral, stress, "b-", label="lateral strain")
    ax.axvline(0, color="0.6", lw=0.5)
    if min(lateral) < left:
        ax.annotate("lateral strain to %.2f %% (clipped)" % min(lateral), xy=(left, stress[-1]),
                    xytext=(left * 0.95, max(stress) * 0.15), fontsize=7, color="b")
    if ci is not None:
        point = on_rising_branch(stress, axial, ci)
        ax.axhline(ci, color="r", ls=":", lw=0.8)
        if point is not None:
            ax.plot([point[0]], [point[1]], "r^", ms=6)
        ax.text(right * 0.98, ci, "CI = %.1f MPa" % ci, ha="right", va="bottom", fontsize=8, color="r")
    peak = max(range(len(stress)), key=lambda i: stress[i])
    ax.plot([axial[peak]], [stress[peak]], "ko", mfc="none", ms=6)
    ax.set_xlim(left, right)
    ax.set_ylim(0, max(stress) * 1.08)
    ax.set_ylabel("axial stress (MPa)")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("UCS (%s): stress and incremental cracks" % test)
    x = axial[1:]
    tensile, shear = cracks(s, "tensile"), cracks(s, "shear")
    axc.vlines([v - 0.002 * right for v in x], 0, tensile, colors="r", lw=1.2, label="tensile (extension)")
    axc.vlines([v + 0.002 * right for v in x], 0, shear, colors="g", lw=1.2, label="shear (cohesive)")
    axc.set_ylim(0, max(max(tensile), max(shear), 1) * 1.1)
    axc.set_xlabel("strain (%): axial > 0, lateral < 0")
    axc.set_ylabel("new cracked\npoints per step")
    axc.legend(loc="upper left", fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(report, "ucs_stress_strain.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(6, 4))
    volumetric = [0.0] + [100 * v for v in s["volumetric_strain"]]
    ax.plot(axial, volumetric, "k-")
    if cd is not None:
        # CD is the stress at the volumetric reversal: the recorded state
        # before the peak whose stress is nearest it.
        peak = max(range(len(stress)), key=lambda i: stress[i])
        i = min(range(peak + 1), key=lambda j: abs(stress[j] - cd))
        if abs(stress[i] - cd) <= 0.01 * cd:
            ax.plot([axial[i]], [volumetric[i]], "ro", ms=6)
            ax.annotate("CD = %.1f MPa" % cd, xy=(axial[i], volumetric[i]),
                        xytext=(-70, -30), textcoords="offset points", fontsize=8, color="r",
                        arrowprops={"arrowstyle": "->", "color": "r"})
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("volumetric strain (%), compaction > 0")
    ax.set_title("UCS (%s): volumetric strain" % test)
    fig.tight_layout()
    fig.savefig(os.path.join(report, "ucs_volumetric.png"), dpi=120)


def main(report):
    folders = sorted(d for d in os.listdir(report) if os.path.isfile(os.path.join(report, d, "statistics.csv")))
    ucs = [d for d in folders if d.startswith("ucs")]
    if ucs:
        ucs_plots(report, ucs[0], table_4_value(report, "Crack initiation stress"),
                  table_4_value(report, "Crack damage stress"))
    discs = [d for d in folders if d.startswith("brazilian")]
    if discs:
        fig, ax = plt.subplots(figsize=(6, 4))
        for d in discs:
            s = read(os.path.join(report, d, "statistics.csv"))
            x = [0.0] + [100 * e for e in s["axial_strain"]]
            y = [0.0] + [2 / math.pi * v / 1e6 for v in s["axial_stress_Pa"]]
            line, = ax.plot(x, y, label=d)
            peak = max(range(len(y)), key=lambda i: y[i])
            ax.plot([x[peak]], [y[peak]], "o", mfc="none", color=line.get_color())
            text = ("largest %.2f MPa, still rising" if peak == len(y) - 1 else "peak %.2f MPa") % y[peak]
            ax.annotate(text, xy=(x[peak], y[peak]), xytext=(4, 4), ha="right" if peak == len(y) - 1 else "left",
                        textcoords="offset points", fontsize=8, color=line.get_color())
        ax.set_xlabel("platen displacement / diameter (%)")
        ax.set_ylabel("tensile stress 2P/(πDt) (MPa)")
        ax.legend(fontsize=8)
        ax.set_title("Brazilian test")
        fig.tight_layout()
        fig.savefig(os.path.join(report, "brazilian.png"), dpi=120)
    results = os.path.join(report, "results.csv")
    if os.path.isfile(results):
        with open(results) as f:
            rows = [r for r in csv.DictReader(f) if r["kind"] != "brazilian"]
        fig, ax = plt.subplots(figsize=(5, 4))
        for r in rows:
            s3 = float(r["confining_stress_Pa"]) / 1e6
            s1 = float(r["largest_stress_Pa"]) / 1e6  # the platen stress is sigma_1
            found = r["peak_found"] == "1"
            ax.plot(s3, s1, "ko" if found else "k^", mfc="k" if found else "none")
        fit_file = os.path.join(report, "results.json")
        if os.path.isfile(fit_file):
            fit = json.load(open(fit_file)).get("mohr_coulomb")
            if fit:
                phi = math.radians(fit["friction_angle_deg"])
                q = (1 + math.sin(phi)) / (1 - math.sin(phi))
                ucs0 = 2 * fit["cohesion_Pa"] / 1e6 * math.cos(phi) / (1 - math.sin(phi))
                xs = [0, 20]
                ax.plot(xs, [ucs0 + q * v for v in xs], "r-",
                        label="c = %.1f MPa, φ = %.1f°" % (fit["cohesion_Pa"] / 1e6, fit["friction_angle_deg"]))
                ax.legend(fontsize=8)
        ax.set_xlabel("σ₃ (MPa)")
        ax.set_ylabel("peak σ₁ (MPa); open: no peak, largest")
        ax.set_title("Strength envelope")
        fig.tight_layout()
        fig.savefig(os.path.join(report, "envelope.png"), dpi=120)
    for test in ucs[:1] + discs[:1]:
        fracture_plot(report, test)
    markdown_to_html(report)


def read_interfaces(path):
    """Segments and crack states of an interfaces-NNNN.vtu (ASCII, two points
    per line cell, as grainczm writes it)."""
    text = open(path).read()

    def array(name):
        m = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % name, text, re.S)
        return [float(v) for v in m.group(1).split()] if m else None

    m = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", text, re.S)
    xyz = [float(v) for v in m.group(1).split()]
    points = [(xyz[3 * i], xyz[3 * i + 1]) for i in range(len(xyz) // 3)]
    return points, array("crack_state")


def fracture_plot(report, test):
    """Cracked interfaces on the grain structure near the peak and at the
    end. Line widths and the resolution follow the number of boundary
    segments, so that a 1,900-grain specimen stays legible."""
    from matplotlib.collections import LineCollection
    folder = os.path.join(report, test)
    files = sorted(glob.glob(os.path.join(folder, "interfaces-*.vtu")))
    if not files:
        return
    s = read(os.path.join(folder, "statistics.csv"))
    stress = s["axial_stress_Pa"]
    peak_step = int(s["step"][max(range(len(stress)), key=lambda i: stress[i])])
    steps = [int(re.search(r"(\d+)\.vtu$", f).group(1)) for f in files]
    at_peak = files[min(range(len(steps)), key=lambda i: abs(steps[i] - peak_step))]
    colours = {1: "r", 2: "g", 3: "b", 4: "r", 5: "g", 6: "b"}
    panels = []
    for f in [at_peak, files[-1]]:
        points, states = read_interfaces(f)
        groups = {}
        for c in range(len(points) // 2):
            a, b = points[2 * c], points[2 * c + 1]
            state = int(max(states[2 * c], states[2 * c + 1]))
            groups.setdefault(state, []).append([(a[0] * 1e3, a[1] * 1e3), (b[0] * 1e3, b[1] * 1e3)])
        panels.append((f, groups))
    n = max(1, len(points) // 2)
    scale = min(1.0, math.sqrt(2000.0 / n))  # thinner lines for more segments
    xs = [p[0] * 1e3 for p in points]
    ys = [p[1] * 1e3 for p in points]
    aspect = (max(ys) - min(ys)) / max(max(xs) - min(xs), 1e-9)
    height = 5.0 if aspect <= 1.2 else 8.0
    fig, axes = plt.subplots(1, 2, figsize=(2 * (0.85 * height / max(aspect, 0.5) + 0.6), height))
    for ax, (f, groups), title in zip(axes, panels, ["near the peak", "at the end"]):
        for state, segments in sorted(groups.items()):
            colour = colours.get(state, "0.82")
            width = (1.6 if state >= 4 else (1.0 if state else 0.4)) * (scale if state == 0 else max(scale, 0.5))
            ax.add_collection(LineCollection(segments, colors=colour, linewidths=width))
        ax.set_xlim(min(xs), max(xs))
        ax.set_ylim(min(ys), max(ys))
        ax.set_aspect("equal")
        ax.set_title("%s, %s\n(%s)" % (test, title, os.path.basename(f)), fontsize=9)
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("y (mm)")
    fig.text(0.5, 0.01, "red: tensile, green: shear, blue: mixed; thick: broken, thin: softening; grey: intact",
             ha="center", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(report, "fracture_%s.png" % test), dpi=120 if n < 5000 else 200)


def markdown_to_html(report):
    """A small renderer for report.md: headings, paragraphs, tables, images."""
    lines = open(os.path.join(report, "report.md")).read().splitlines()
    out = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>grainczm report</title>",
           "<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}"
           "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px}"
           "img{max-width:100%}</style></head><body>"]
    table = []

    def inline(text):
        text = html.escape(text)
        text = re.sub(r"!\[(.*?)\]\((.*?)\)", r"<img alt='\1' src='\2'>", text)
        return re.sub(r"`(.*?)`", r"<code>\1</code>", text)

    def flush():
        if table:
            rows = [r for r in table if not re.match(r"^\|[-|]+\|$", r)]
            out.append("<table>")
            for i, r in enumerate(rows):
                cells = [c.strip() for c in r.strip("|").split("|")]
                tag = "th" if i == 0 else "td"
                out.append("<tr>" + "".join("<%s>%s</%s>" % (tag, inline(c), tag) for c in cells) + "</tr>")
            out.append("</table>")
            table.clear()

    for line in lines:
        if line.startswith("|"):
            table.append(line)
            continue
        flush()
        if line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            out.append("<h%d>%s</h%d>" % (level, inline(line.lstrip("# ")), level))
        elif line.strip():
            out.append("<p>%s</p>" % inline(line))
    flush()
    out.append("</body></html>")
    open(os.path.join(report, "report.html"), "w").write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
