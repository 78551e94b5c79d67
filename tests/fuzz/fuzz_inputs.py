#!/usr/bin/env python3
"""A mutation fuzzer over grainczm's input layer (issue 25): the parameter
layer (prm files through `grainczm materials`, which declares and parses
every section of a run or suite file) and the MSH reader (`grainczm run` on
a small mesh, one implicit step). It starts from the project's own prm files
and meshes, mutates them (lines deleted, doubled, swapped; values replaced by
empty, negative, huge, non-finite or non-numeric ones; files cut short;
bytes flipped) and runs each for at most a few seconds. A run must end with
status 0 or a named error (1, 3); a signal (crash), an internal error
(status 2) or a hang is a finding: the input is saved and the fuzzer fails.
Every file in tests/fuzz/regressions/ is run first (a finding, once fixed,
goes there).
    fuzz_inputs.py <grainczm> <source dir> <work dir> [--seconds 30] [--seed N]"""
import argparse
import glob
import os
import random
import shutil
import subprocess
import sys
import time

WEIRD = ["", "-1", "0", "1e400", "-1e400", "nan", "inf", "abc", "1,2,3", "1e-320",
         "999999999999999999999", "x" * 5000, "true", "=", "/", "\\", "end", "%s"]


def mutate_lines(text, rng):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 3)):
        if not lines:
            break
        i = rng.randrange(len(lines))
        kind = rng.randrange(7)
        if kind == 0:
            del lines[i]
        elif kind == 1:
            lines.insert(i, lines[i])
        elif kind == 2:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif kind == 3 and "=" in lines[i]:
            lines[i] = lines[i].split("=")[0] + "= " + rng.choice(WEIRD)
        elif kind == 4:
            tokens = lines[i].split()
            if tokens:
                tokens[rng.randrange(len(tokens))] = rng.choice(WEIRD)
                lines[i] = " ".join(tokens)
        elif kind == 5:
            lines.insert(i, rng.choice(["end", "subsection Materials", "subsection X",
                                        "include nowhere.prm", "set = 1", "$EndNodes",
                                        "$Elements", "1 2 3"]))
        else:
            return "\n".join(lines)[: rng.randrange(max(1, len(text)))]
    return "\n".join(lines)


def flip_bytes(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        if data:
            data[rng.randrange(len(data))] = rng.randrange(256)
    return bytes(data)


def run(command, timeout):
    try:
        p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return "hang", ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("grainczm")
    parser.add_argument("source")
    parser.add_argument("work")
    parser.add_argument("--seconds", type=float, default=30)
    parser.add_argument("--seed", type=int, default=None)
    a = parser.parse_args()
    seed = a.seed if a.seed is not None else int(time.time())
    rng = random.Random(seed)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(os.path.join(a.work, "findings"))
    env_cli = os.path.join(a.source, "tests", "cli")

    # Seeds: the project's prm files (parameter layer) and meshes (reader).
    prm_seeds = sorted(glob.glob(os.path.join(env_cli, "*.prm")) +
                       glob.glob(os.path.join(a.source, "prm", "*.prm")))
    meshes = []
    for geo in sorted(glob.glob(os.path.join(a.source, "meshes", "examples", "*.geo"))):
        out = os.path.join(a.work, os.path.basename(geo)[:-4] + ".msh")
        if subprocess.run(["gmsh", "-2", "-format", "msh41", geo, "-o", out],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
            meshes.append(out)
    mesh_run = os.path.join(a.work, "mesh_run.prm")
    materials = os.path.join(a.source, "prm", "materials", "lac_du_bonnet.prm")
    coulomb = os.path.join(env_cli, "coulomb_rock.prm")

    def mesh_prm(mesh, material_file):
        with open(mesh_run, "w") as f:
            f.write("include %s\nsubsection Run\n  set Solver = implicit\n  set Mesh file = %s\n"
                    "  set Final platen displacement (mm) = 0.0001\n  set Number of steps = 1\n"
                    "  set Snapshot every (steps) = 0\n  set Output directory = %s\nend\n"
                    % (material_file, mesh, os.path.join(a.work, "run_output")))
        return mesh_run

    findings = []

    def check(command, inputs, what):
        status, output = run(command, 20)
        if status in (0, 1, 3):
            return
        n = len(findings) + 1
        for i, (name, data) in enumerate(inputs):
            with open(os.path.join(a.work, "findings", "%d_%d_%s" % (n, i, name)), "wb") as f:
                f.write(data)
        findings.append("%s: status %s; input saved as findings/%d_*; %s"
                        % (what, status, n, output.strip().splitlines()[-1] if output.strip() else ""))

    # The regressions first.
    for path in sorted(glob.glob(os.path.join(a.source, "tests", "fuzz", "regressions", "*"))):
        data = open(path, "rb").read()
        if path.endswith(".msh"):
            material = coulomb if "inclined" in os.path.basename(path) else materials
            check([a.grainczm, "run", mesh_prm(path, material)], [(os.path.basename(path), data)],
                  "regression " + os.path.basename(path))
        else:
            check([a.grainczm, "materials", path], [(os.path.basename(path), data)],
                  "regression " + os.path.basename(path))

    start, cases = time.time(), 0
    while time.time() - start < a.seconds:
        cases += 1
        if meshes and rng.random() < 0.4:
            source = rng.choice(meshes)
            data = open(source, "rb").read()
            mutated = (flip_bytes(data, rng) if rng.random() < 0.3 else
                       mutate_lines(data.decode(), rng).encode())
            path = os.path.join(a.work, "mutated.msh")
            open(path, "wb").write(mutated)
            material = coulomb if "inclined" in source else materials
            check([a.grainczm, "run", mesh_prm(path, material)], [("mutated.msh", mutated)],
                  "the MSH reader on a mutation of " + os.path.basename(source))
        else:
            source = rng.choice(prm_seeds)
            data = open(source, "rb").read()
            mutated = (flip_bytes(data, rng) if rng.random() < 0.2 else
                       mutate_lines(data.decode(), rng).encode())
            # In the seed's folder, so that its includes resolve.
            path = os.path.join(os.path.dirname(source), ".fuzz_%d.prm" % os.getpid())
            open(path, "wb").write(mutated)
            try:
                check([a.grainczm, "materials", path], [("mutated.prm", mutated)],
                      "the parameter layer on a mutation of " + os.path.basename(source))
            finally:
                os.remove(path)
    print("fuzz_inputs: seed %d, %d inputs in %.0f s" % (seed, cases, time.time() - start))
    for f in findings:
        print("finding:", f)
    if findings:
        sys.exit(1)
    print("fuzz_inputs: no crash, no internal error, no hang")


if __name__ == "__main__":
    main()
