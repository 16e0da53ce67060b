#!/usr/bin/python3
"""Determinism and resource limits of `quadsplit mesh`.

Usage: test_determinism.py QUADSPLIT_EXECUTABLE EXAMPLES_DIR E2E_DATA_DIR

- Every input meshed twice with --threads 1, and with --threads 2 and 0,
  gives byte-identical .msh (4.1 ASCII and binary) and .vtu files.
- --max-quads: a domain above the limit exits 2 with one stderr line naming
  the estimate, the limit and the option, and writes no file; within the
  limit it meshes; a negative value is refused.
"""
import os
import subprocess
import sys
import tempfile

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def run(exe, *args, cwd=None):
    return subprocess.run([exe, *args], cwd=cwd, capture_output=True, timeout=120)


def determinism(exe, inputs, folder):
    formats = [("msh41", ".msh"), ("msh41b", ".msh"), ("vtu", ".vtu")]
    for path, extra in inputs:
        name = os.path.splitext(os.path.basename(path))[0]
        for fmt, ext in formats:
            outputs = []
            for run_id, threads in enumerate(["1", "1", "2", "0"]):
                out = os.path.join(folder, f"{name}_{fmt}_{run_id}{ext}")
                r = run(exe, "mesh", path, "-o", out, "--format", fmt, "--threads", threads, *extra)
                check(r.returncode == 0, f"{name} {fmt} --threads {threads}: exit {r.returncode} {r.stderr!r}")
                if r.returncode != 0:
                    break
                with open(out, "rb") as f:
                    outputs.append((threads, f.read()))
            if not outputs:
                continue
            first = outputs[0][1]
            check(len(first) > 0, f"{name} {fmt}: empty output")
            for threads, data in outputs[1:]:
                check(data == first, f"{name} {fmt}: --threads {threads} output differs from the first --threads 1 run")


def max_quads(exe, square, folder):
    out = os.path.join(folder, "limit", "m.msh")
    os.mkdir(os.path.dirname(out))
    # The unit square with --size 0.05 has 80 boundary edges: about 400 quads.
    r = run(exe, "mesh", square, "-o", out, "--size", "0.05", "--max-quads", "100")
    err = r.stderr.decode()
    check(r.returncode == 2, f"--max-quads 100: exit {r.returncode}, expected 2")
    check(err.count("\n") == 1 and err.startswith("quadsplit: error:"), f"--max-quads 100: stderr {err!r}")
    check("--max-quads" in err and "100" in err and "about 400 quads" in err,
          f"--max-quads 100: message should name the estimate, the limit and the option: {err!r}")
    check(os.listdir(os.path.dirname(out)) == [], "--max-quads 100: a file was left behind")
    r = run(exe, "mesh", square, "-o", out, "--size", "0.05", "--max-quads", "1000")
    check(r.returncode == 0 and os.path.exists(out), f"--max-quads 1000: exit {r.returncode} {r.stderr!r}")
    r = run(exe, "mesh", square, "-o", out, "--size", "0.05", "--max-quads", "0")
    check(r.returncode == 0, f"--max-quads 0 (no limit): exit {r.returncode} {r.stderr!r}")
    r = run(exe, "mesh", square, "-o", out, "--max-quads", "-1")
    check(r.returncode == 2, f"--max-quads -1: exit {r.returncode}, expected 2")
    # The default limit (5e7) refuses 10^8 quads quickly: a square with 40000 boundary edges.
    r = run(exe, "mesh", square, "-o", out, "--size", "0.0001")
    err = r.stderr.decode()
    check(r.returncode == 2 and "--max-quads" in err, f"default limit: exit {r.returncode} {err!r}")


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    exe, examples, e2e = (os.path.abspath(a) for a in sys.argv[1:])
    inputs = [
        (os.path.join(examples, "two_holes.json"), []),
        (os.path.join(examples, "rectangle_hole_leader.json"), []),
        (os.path.join(e2e, "spiky_star.poly"), []),
        (os.path.join(e2e, "square_two_holes.poly"), ["--size", "0.05"]),
        (os.path.join(e2e, "comb.poly"), []),
    ]
    with tempfile.TemporaryDirectory() as folder:
        determinism(exe, inputs, folder)
        max_quads(exe, os.path.join(e2e, "square.poly"), folder)
    if failures:
        print(f"{len(failures)} failures")
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
