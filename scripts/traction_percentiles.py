#!/usr/bin/env python3
"""The stress amplification at the grain boundaries of a run (issue 23, the
Table 3 cross-check): at the snapshot nearest a fraction (default 0.5) of the
peak before it, the 50th, 90th and 99th percentiles of the boundaries'
tensile normal traction, compressive normal traction and shear traction
magnitude, over the nominal stress (the axial stress; for a disc, 2P/(pi D)),
per interface type and over all points. Reads statistics.csv and
interfaces-NNNN.vtu of a run folder, and the slips over the segments' lengths (Run/Snapshot every (steps) > 0).
    python3 scripts/traction_percentiles.py <run folder> [fraction] [--disc]"""
import csv
import glob
import math
import os
import re
import sys


def arrays(vtu):
    """The named DataArrays of an ASCII interfaces VTU."""
    text = open(vtu).read()
    found = {}
    for m in re.finditer(r'<DataArray type="[^"]+" Name="([^"]+)"[^>]*>(.*?)</DataArray>', text, re.S):
        found[m.group(1)] = [float(v) for v in m.group(2).split()]
    points = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', text, re.S)
    found["Points"] = [float(v) for v in points.group(1).split()]
    return found


def percentile(values, q):
    if not values:
        return float("nan")
    s = sorted(values)
    k = (len(s) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return s[lo] + (s[hi] - s[lo]) * (k - lo)


def main(folder, fraction, disc):
    rows = list(csv.DictReader(open(os.path.join(folder, "statistics.csv"))))
    factor = 2 / math.pi if disc else 1.0
    stress = {int(float(r["step"])): factor * float(r["axial_stress_Pa"]) for r in rows}
    peak_step = max(stress, key=lambda s: stress[s])
    files = {int(re.search(r"(\d+)\.vtu$", f).group(1)): f
             for f in glob.glob(os.path.join(folder, "interfaces-*.vtu"))}
    before = [s for s in files if s in stress and s <= peak_step]
    if not before:
        sys.exit("no interface snapshot at or before the peak in " + folder)
    target = fraction * stress[peak_step]
    step = min(before, key=lambda s: abs(stress[s] - target))
    nominal = stress[step]
    a = arrays(files[step])
    normal, shear, types = a["normal_traction_Pa"], a["shear_traction_Pa"], a["interface_type"]
    xyz, slip = a["Points"] if "Points" in a else None, a.get("slip_m")
    print("%s: step %d of the peak's %d, nominal stress %.2f MPa (%.0f %% of the peak %.2f MPa)"
          % (folder, step, peak_step, nominal / 1e6, 100 * nominal / stress[peak_step], stress[peak_step] / 1e6))
    print("| interface type | points | tension p50 / p90 / p99 | compression p50 / p90 / p99 | shear p50 / p90 / p99 |")
    print("|---|---|---|---|---|")
    groups = {}
    for i, t in enumerate(types):
        for p in (2 * i, 2 * i + 1):
            groups.setdefault(int(t), []).append(p)
            groups.setdefault("all", []).append(p)
    for key in sorted(groups, key=lambda k: (k == "all", 0 if k == "all" else k)):
        points = groups[key]
        tension = [max(normal[p], 0) / nominal for p in points]
        compression = [max(-normal[p], 0) / nominal for p in points]
        magnitude = [abs(shear[p]) / nominal for p in points]
        print("| %s | %d | %s | %s | %s |" % (
            key, len(points),
            " / ".join("%.2f" % percentile(tension, q) for q in (0.5, 0.9, 0.99)),
            " / ".join("%.2f" % percentile(compression, q) for q in (0.5, 0.9, 0.99)),
            " / ".join("%.2f" % percentile(magnitude, q) for q in (0.5, 0.9, 0.99))))
    if slip is not None:
        ratios = slip_over_length(xyz, slip)
        print("slip over the segment length: p99 %.2g, largest %.2g (%d segments)"
              % (percentile(ratios, 0.99), max(ratios), len(ratios)))


def slip_over_length(xyz, slip):
    """Per segment: the larger |slip| of its two points over its length."""
    ratios = []
    for i in range(len(xyz) // 6):
        x0, y0, x1, y1 = xyz[6 * i], xyz[6 * i + 1], xyz[6 * i + 3], xyz[6 * i + 4]
        length = math.hypot(x1 - x0, y1 - y0)
        if length > 0:
            ratios.append(max(abs(slip[2 * i]), abs(slip[2 * i + 1])) / length)
    return ratios


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--disc"]
    main(args[0], float(args[1]) if len(args) > 1 else 0.5, "--disc" in sys.argv)
