#!/usr/bin/env python3
"""Draw the traction-separation curves written by `grainczm law` (the
analogue of the seed's Fig. 6) into <directory>/law_curves.png."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(directory, name):
    with open(os.path.join(directory, name + ".csv")) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) if key != "crack_state" else r[key] for r in rows]
            for key in rows[0]}


def um(values):
    return [1e6 * v for v in values]


def mpa(values):
    return [1e-6 * v for v in values]


def main(directory):
    fig, axes = plt.subplots(2, 3, figsize=(14, 8))
    opening = read(directory, "opening")
    ax = axes[0, 0]
    ax.plot(um(opening["opening_m"]), mpa(opening["normal_traction_Pa"]))
    ax.set(title="Mode I: pure opening (eq. 4)", xlabel="opening u [um]",
           ylabel="normal traction [MPa]")

    shear = read(directory, "shear")
    ax = axes[0, 1]
    ax.plot(um(shear["slip_m"]), mpa(shear["shear_traction_Pa"]))
    sigma = -1e-6 * shear["normal_traction_Pa"][-1]
    ax.set(title=f"Mode II: slip at sigma_n = {sigma:.0f} MPa (eq. 5)",
           xlabel="slip s [um]", ylabel="shear traction [MPa]")

    mixed = read(directory, "mixed")
    ax = axes[0, 2]
    n = len(mixed["opening_m"])
    t = [i / (n - 1) for i in range(n)]
    ax.plot(t, mpa(mixed["normal_traction_Pa"]), label="normal")
    ax.plot(t, mpa(mixed["shear_traction_Pa"]), label="shear")
    ax.set(title="Mixed mode: proportional path (eq. 8)",
           xlabel="path parameter [-]", ylabel="traction [MPa]")
    ax.legend(loc="upper center")
    damage_axis = ax.twinx()
    damage_axis.plot(t, mixed["damage"], "k:")
    damage_axis.set(ylabel="damage D [-] (dotted)", ylim=(0, 1.05))

    cycle = read(directory, "unload_reload")
    ax = axes[1, 0]
    ax.plot(um(opening["opening_m"]), mpa(opening["normal_traction_Pa"]),
            color="0.8", lw=4, label="envelope")
    ax.plot(um(cycle["opening_m"]), mpa(cycle["normal_traction_Pa"]),
            label="load-unload-reload")
    ax.set(title="Unloading: secant to the origin", xlabel="opening u [um]",
           ylabel="normal traction [MPa]")
    ax.legend()

    compression = read(directory, "compression")
    ax = axes[1, 1]
    ax.plot(um([-u for u in compression["opening_m"]]),
            mpa([-s for s in compression["normal_traction_Pa"]]))
    ax.set(title="Compression: Bandis closure (eq. 16)",
           xlabel="closure [um]", ylabel="compressive stress [MPa]")

    ax = axes[1, 2]
    ax.plot(um(opening["opening_m"]), opening["work_J_per_m2"], label="opening")
    ax.plot(um(shear["slip_m"]), shear["work_J_per_m2"], label="shear")
    ax.set(title="Work done on the point", xlabel="jump [um]",
           ylabel="work [J/m^2]")
    ax.legend()

    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "law_curves.png"), dpi=90)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_law.py <output directory of grainczm law>")
    main(sys.argv[1])
