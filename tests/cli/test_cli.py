#!/usr/bin/python3
"""Command-line contract of `quadsplit`.

Usage: test_cli.py errors|mesh QUADSPLIT_EXECUTABLE

errors: bad options and inputs exit 2 with exactly one stderr line
        "quadsplit: error: ..." and leave no file behind; --help/--version exit 0.
mesh:   a square meshes to every format with a report; exits 77 (skipped)
        while mesh() is not implemented yet.
"""
import json
import os
import subprocess
import sys
import tempfile

SQUARE_POLY = """# unit square, one marker per side
4 2 0 1
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
4 1
1 1 2 1
2 2 3 2
3 3 4 3
4 4 1 4
0
"""

SKIP = 77
failures = []


def run(exe, folder, *args):
    return subprocess.run([exe, *args], cwd=folder, capture_output=True, text=True, timeout=60)


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def setup(folder):
    with open(os.path.join(folder, "square.poly"), "w") as f:
        f.write(SQUARE_POLY)
    with open(os.path.join(folder, "garbage.poly"), "w") as f:
        f.write("this is not a poly file\n")
    os.mkdir(os.path.join(folder, "out"))


def files_in(folder):
    return sorted(os.path.relpath(os.path.join(d, f), folder) for d, _, fs in os.walk(folder) for f in fs)


def errors(exe, folder):
    cases = {
        "size zero": ["mesh", "square.poly", "-o", "out/m.msh", "--size", "0"],
        "size nan": ["mesh", "square.poly", "-o", "out/m.msh", "--size", "nan"],
        "size negative": ["mesh", "square.poly", "-o", "out/m.msh", "--size", "-1"],
        "size infinite": ["mesh", "square.poly", "-o", "out/m.msh", "--size", "inf"],
        "size not a number": ["mesh", "square.poly", "-o", "out/m.msh", "--size", "big"],
        "smooth negative": ["mesh", "square.poly", "-o", "out/m.msh", "--smooth", "-1"],
        "threads negative": ["mesh", "square.poly", "-o", "out/m.msh", "--threads", "-2"],
        "unknown extension": ["mesh", "square.poly", "-o", "out/m.txt"],
        "missing output folder": ["mesh", "square.poly", "-o", "nowhere/m.msh"],
        "missing report folder": ["mesh", "square.poly", "-o", "out/m.msh", "--report", "nowhere/r.json"],
        "missing input file": ["mesh", "absent.poly", "-o", "out/m.msh"],
        "unreadable input": ["mesh", "garbage.poly", "-o", "out/m.msh"],
        "missing -o": ["mesh", "square.poly"],
        "unknown option": ["mesh", "square.poly", "-o", "out/m.msh", "--bogus"],
        "no subcommand": [],
    }
    expected_text = {
        "size zero": "--size",
        "size nan": "nan",
        "unknown extension": "unknown output extension '.txt'",
        "missing output folder": "nowhere",
        "missing input file": "absent.poly",
    }
    before = files_in(folder)
    for name, args in cases.items():
        r = run(exe, folder, *args)
        lines = r.stderr.splitlines()
        check(r.returncode == 2, f"{name}: exit code {r.returncode}, want 2 (stderr {r.stderr!r})")
        check(len(lines) == 1 and lines[0].startswith("quadsplit: error: "),
              f"{name}: stderr must be one 'quadsplit: error: ' line, got {r.stderr!r}")
        if name in expected_text:
            check(expected_text[name] in r.stderr, f"{name}: stderr {r.stderr!r} lacks {expected_text[name]!r}")
        check(r.stdout == "", f"{name}: unexpected stdout {r.stdout!r}")
        check(files_in(folder) == before, f"{name}: left files {set(files_in(folder)) - set(before)}")

    r = run(exe, folder, "--version")
    check(r.returncode == 0 and r.stdout.startswith("quadsplit "), f"--version: {r.returncode} {r.stdout!r}")
    for args, text in ((["--help"], "mesh"), (["mesh", "--help"], "--size")):
        r = run(exe, folder, *args)
        check(r.returncode == 0 and text in r.stdout, f"{args}: {r.returncode} {r.stdout!r}")


REPORT_KEYS = ["nodes", "quads", "boundary_edges", "time_s", "quality"]
TIME_KEYS = ["read", "mesh", "smooth", "write"]
QUALITY_KEYS = ["min_scaled_jacobian", "mean_scaled_jacobian", "min_angle_deg", "max_angle_deg",
                "irregular_vertex_fraction"]


def mesh(exe, folder):
    first = run(exe, folder, "mesh", "square.poly", "-o", "out/m.msh", "--report", "out/r.json")
    if first.returncode == 1 and "not implemented" in first.stderr:
        check(files_in(os.path.join(folder, "out")) == [], "a failed run left files behind")
        print("skipped: mesh() is not implemented yet")
        return SKIP
    for ext, magic in ((".msh", "$MeshFormat\n4.1 0 8\n"), (".vtu", "<?xml"), (".svg", "<?xml")):
        out = f"out/m{ext}"
        r = run(exe, folder, "mesh", "square.poly", "-o", out, "--report", "out/r.json", "--smooth", "2",
                "--threads", "1")
        check(r.returncode == 0, f"{ext}: exit {r.returncode}, stderr {r.stderr!r}")
        check(len(r.stdout.splitlines()) == 1 and " quads, " in r.stdout, f"{ext}: summary {r.stdout!r}")
        with open(os.path.join(folder, out)) as f:
            check(f.read(len(magic)) == magic, f"{out} does not start with {magic!r}")
        with open(os.path.join(folder, "out/r.json")) as f:
            report = json.load(f)
        check(list(report)[:len(REPORT_KEYS)] == REPORT_KEYS, f"report keys {list(report)}")
        check(list(report["time_s"]) == TIME_KEYS, f"time_s keys {list(report['time_s'])}")
        check(list(report["quality"])[:len(QUALITY_KEYS)] == QUALITY_KEYS, f"quality keys {list(report['quality'])}")
        check(report["boundary_edges"] == 4 and report["quads"] >= 1, f"report counts {report}")
        check(0 < report["quality"]["min_scaled_jacobian"] <= 1, f"report quality {report['quality']}")
    leftovers = [f for f in files_in(folder) if ".tmp-" in f]
    check(leftovers == [], f"temporary files left: {leftovers}")
    return 0


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("errors", "mesh"):
        sys.exit(__doc__)
    mode, exe = sys.argv[1], os.path.abspath(sys.argv[2])
    with tempfile.TemporaryDirectory(prefix="quadsplit-cli-") as folder:
        setup(folder)
        code = errors(exe, folder) if mode == "errors" else mesh(exe, folder)
    if failures:
        sys.exit(1)
    sys.exit(code or 0)


if __name__ == "__main__":
    main()
