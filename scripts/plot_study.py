#!/usr/bin/env python3
"""Plots of a grainczm study folder (called by `grainczm study`): study.png,
each measured property against the first varied entry, one line per test
(and per value of the second entry). Reads results.csv and results.json."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PROPERTIES = [("peak_MPa", "peak (BTS for the disc), MPa"),
              ("modulus_3d_GPa", "E (3D-equivalent), GPa"),
              ("poisson_3d", "nu (3D-equivalent)"),
              ("crack_initiation_MPa", "CI, MPa"),
              ("crack_damage_MPa", "CD, MPa"),
              ("wall_time_s", "wall time, s")]


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main(folder):
    with open(os.path.join(folder, "results.json")) as f:
        entries = json.load(f)["entries"]
    with open(os.path.join(folder, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return
    first = entries[0]
    second = entries[1] if len(entries) > 1 else None
    levels = []
    for r in rows:
        if r[first] not in levels:
            levels.append(r[first])
    numeric = all(number(v) is not None for v in levels)
    x_of = (lambda v: number(v)) if numeric else (lambda v: levels.index(v))
    shown = [p for p in PROPERTIES if any(r[p[0]] for r in rows)]
    columns = min(3, len(shown))
    lines = (len(shown) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.3 * lines), squeeze=False)
    for ax, (column, title) in zip(axes.flat, shown):
        groups = {}
        for r in rows:
            key = r["test"] + ("" if second is None else ", %s = %s" % (second, r[second]))
            groups.setdefault(key, []).append(r)
        for key, group in groups.items():
            points = sorted((x_of(r[first]), float(r[column])) for r in group if r[column])
            if points:
                ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=key)
        ax.set_xlabel(first)
        ax.set_ylabel(title)
        if not numeric:
            ax.set_xticks(range(len(levels)))
            ax.set_xticklabels(levels, rotation=30, fontsize=7)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "study.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
