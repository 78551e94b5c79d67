#!/usr/bin/env python3
"""Plots of a grainczm suite report folder (called by `grainczm suite`):
ucs_stress_strain.png (Fig. 11a analogue), ucs_volumetric.png (Fig. 11b),
brazilian.png (Fig. 10), envelope.png (peaks and the Mohr-Coulomb fit)."""
import csv
import json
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


def main(report):
    folders = sorted(d for d in os.listdir(report) if os.path.isfile(os.path.join(report, d, "statistics.csv")))
    ucs = [d for d in folders if d.startswith("ucs")]
    if ucs:
        s = read(os.path.join(report, ucs[0], "statistics.csv"))
        fig, ax = plt.subplots(figsize=(7, 4.5))
        stress = [v / 1e6 for v in s["axial_stress_Pa"]]
        ax.plot([100 * e for e in s["axial_strain"]], stress, "k-", label="axial strain")
        ax.plot([-100 * e for e in s["lateral_strain"]], stress, "b-", label="lateral strain")
        ax.set_xlabel("strain (%)")
        ax.set_ylabel("axial stress (MPa)")
        ax2 = ax.twinx()
        x = [100 * e for e in s["axial_strain"]]
        ax2.plot(x, cracks(s, "tensile"), "r.", ms=4, label="tensile cracks (incremental)")
        ax2.plot(x, cracks(s, "shear"), "g.", ms=4, label="shear cracks (incremental)")
        ax2.set_ylabel("cracked interface points per step")
        lines = ax.get_legend_handles_labels()
        lines2 = ax2.get_legend_handles_labels()
        ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper left", fontsize=8)
        ax.set_title("UCS (%s)" % ucs[0])
        fig.tight_layout()
        fig.savefig(os.path.join(report, "ucs_stress_strain.png"), dpi=120)
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(x, [100 * v for v in s["volumetric_strain"]], "k-")
        ax.set_xlabel("axial strain (%)")
        ax.set_ylabel("volumetric strain (%), compaction > 0")
        ax.set_title("UCS: volumetric strain")
        fig.tight_layout()
        fig.savefig(os.path.join(report, "ucs_volumetric.png"), dpi=120)
    discs = [d for d in folders if d.startswith("brazilian")]
    if discs:
        fig, ax = plt.subplots(figsize=(6, 4))
        for d in discs:
            s = read(os.path.join(report, d, "statistics.csv"))
            ax.plot([100 * e for e in s["axial_strain"]],
                    [2 / math.pi * v / 1e6 for v in s["axial_stress_Pa"]], label=d)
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


if __name__ == "__main__":
    main(sys.argv[1])
