#!/usr/bin/env python3
"""Pictures of a grain structure written by `grainczm mesh`: the specimen
coloured by mineral (the analogue of the seed's Figs. 1 and 8) and the
abundance histogram, model against Table 1 (the analogue of Fig. 2)."""
import csv
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

# The seed's colours: K-feldspar purple, plagioclase light red, quartz light
# brown, biotite dark red; other minerals cycle through a palette.
COLOURS = {"K-feldspar": "#8e5aa8", "Plagioclase": "#f08080",
           "Quartz": "#d2b48c", "Biotite": "#8b1a1a"}
PALETTE = ["#4c72b0", "#55a868", "#c44e52", "#8172b2", "#ccb974", "#64b5cd"]


def colour(name, index):
    return COLOURS.get(name, PALETTE[index % len(PALETTE)])


def main(directory):
    grains = OrderedDict()
    with open(os.path.join(directory, "grains.csv")) as f:
        for row in csv.DictReader(f):
            grain = grains.setdefault(row["grain"], (row["mineral"], []))
            grain[1].append((1e3 * float(row["x_m"]), 1e3 * float(row["y_m"])))
    with open(os.path.join(directory, "abundance.csv")) as f:
        table = list(csv.DictReader(f))
    minerals = [r["mineral"] for r in table]

    polygons = [points for _, points in grains.values()]
    colours = [colour(m, minerals.index(m)) for m, _ in grains.values()]
    xs = [x for p in polygons for x, _ in p]
    ys = [y for p in polygons for _, y in p]
    width, height = max(xs) - min(xs), max(ys) - min(ys)
    fig, ax = plt.subplots(figsize=(6 * width / max(width, height) + 1.5,
                                    6 * height / max(width, height)))
    ax.add_collection(PolyCollection(polygons, facecolors=colours,
                                     edgecolors="k", linewidths=0.2))
    ax.set_xlim(min(xs), max(xs))
    ax.set_ylim(min(ys), max(ys))
    ax.set_aspect("equal")
    ax.set(xlabel="x [mm]", ylabel="y [mm]",
           title=f"{len(polygons)} grains coloured by mineral")
    for i, m in enumerate(minerals):
        ax.plot([], [], "s", color=colour(m, i), label=m)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "grains.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4))
    x = range(len(table))
    ax.bar([i - 0.2 for i in x], [100 * float(r["target_fraction"]) for r in table],
           width=0.4, label="Table 1 (normalised)", color="0.6")
    ax.bar([i + 0.2 for i in x], [100 * float(r["model_fraction"]) for r in table],
           width=0.4, label="model", color=[colour(m, i) for i, m in enumerate(minerals)])
    ax.set_xticks(list(x))
    ax.set_xticklabels(minerals)
    ax.set(ylabel="area fraction [%]", title="Abundance: model against Table 1")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "abundance.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_grains.py <output directory of grainczm mesh>")
    main(sys.argv[1])
