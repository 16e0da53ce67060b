#!/usr/bin/python3
"""Command-line contract of `quadsplit`.

Usage: test_cli.py errors|mesh|check QUADSPLIT_EXECUTABLE

errors: bad options and inputs exit 2 with exactly one stderr line
        "quadsplit: error: ..." and leave no file behind; --help/--version exit 0.
mesh:   a square meshes to every format with a report; exits 77 (skipped)
        while mesh() is not implemented yet. Also every --format, --abaqus-element
        and the report's histograms.
check:  `quadsplit check` on our own outputs (with and without --poly), on
        quad meshes written by Gmsh itself (its Python API, every MSH variant
        and .inp), on an invalid mesh (exit 1) and unreadable files (exit 2).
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
        "unknown format": ["mesh", "square.poly", "-o", "out/m.msh", "--format", "msh3"],
        "abaqus element on msh": ["mesh", "square.poly", "-o", "out/m.msh", "--abaqus-element", "CPS4"],
        "unknown abaqus element": ["mesh", "square.poly", "-o", "out/m.inp", "--abaqus-element", "C3D8"],
        "unknown smoother": ["mesh", "square.poly", "-o", "out/m.msh", "--smoother", "spline"],
        "check without mesh": ["check"],
        "check missing mesh": ["check", "absent.msh"],
        "check unreadable mesh": ["check", "garbage.poly"],
    }
    expected_text = {
        "size zero": "--size",
        "size nan": "nan",
        "unknown extension": "unknown output extension '.txt'",
        "missing output folder": "nowhere",
        "missing input file": "absent.poly",
        "unknown format": "unknown format 'msh3'",
        "abaqus element on msh": "--abaqus-element",
        "unknown abaqus element": "C3D8",
        "check missing mesh": "absent.msh",
        "unknown smoother": "spline",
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
    formats = (
        (["-o", "out/f.vtk"], b"# vtk DataFile Version 4.2\n"),
        (["-o", "out/f.inp"], b"*HEADING\n"),
        (["-o", "out/f.png"], b"\x89PNG\r\n\x1a\n"),
        (["-o", "out/f.msh", "--format", "msh22"], b"$MeshFormat\n2.2 0 8\n"),
        (["-o", "out/f.msh", "--format", "msh41b"], b"$MeshFormat\n4.1 1 8\n"),
        (["-o", "out/f.data", "--format", "VTU"], b"<?xml"),
        (["-o", "out/s4r.inp", "--abaqus-element", "S4R"], b"*HEADING\n"),
    )
    for args, magic in formats:
        r = run(exe, folder, "mesh", "square.poly", *args, "--smooth", "2")
        check(r.returncode == 0, f"{args}: exit {r.returncode}, stderr {r.stderr!r}")
        with open(os.path.join(folder, args[1]), "rb") as f:
            check(f.read(len(magic)) == magic, f"{args}: does not start with {magic!r}")
    with open(os.path.join(folder, "out/s4r.inp")) as f:
        check("*ELEMENT, TYPE=S4R, ELSET=DOMAIN" in f.read(), "S4R element type missing")
    r = run(exe, folder, "mesh", "square.poly", "-o", "out/h.msh", "--size", "0.1", "--report", "out/h.json")
    with open(os.path.join(folder, "out/h.json")) as f:
        report = json.load(f)
    check(list(report) == REPORT_KEYS + ["histograms", "stages"], f"report keys {list(report)}")
    hist = report.get("histograms", {})
    check(sum(hist.get("scaled_jacobian", {}).get("counts", [])) == report["quads"], f"SJ histogram {hist}")
    angles = hist.get("angle_deg", {})
    check(sum(angles.get("counts", [])) + angles.get("above", 0) == 4 * report["quads"], f"angle histogram {angles}")
    leftovers = [f for f in files_in(folder) if ".tmp-" in f]
    check(leftovers == [], f"temporary files left: {leftovers}")
    quality_stages(exe, folder)
    return 0


def plate_poly():
    """A 2 x 1 plate (h = 0.1) with an off-centre round hole: splitting leaves work for every stage."""
    import math
    outer = [(0.1 * i, 0.0) for i in range(20)] + [(2.0, 0.1 * i) for i in range(10)]
    outer += [(2.0 - 0.1 * i, 1.0) for i in range(20)] + [(0.0, 1.0 - 0.1 * i) for i in range(10)]
    hole = [(0.7 + 0.25 * math.cos(-2 * math.pi * k / 16), 0.45 + 0.25 * math.sin(-2 * math.pi * k / 16))
            for k in range(16)]
    pts = outer + hole
    lines = [f"{len(pts)} 2 0 0"] + [f"{i + 1} {x!r} {y!r}" for i, (x, y) in enumerate(pts)]
    segs = [(i, (i + 1) % len(outer)) for i in range(len(outer))]
    segs += [(len(outer) + k, len(outer) + (k + 1) % len(hole)) for k in range(len(hole))]
    lines += [f"{len(segs)} 0"] + [f"{k + 1} {a + 1} {b + 1}" for k, (a, b) in enumerate(segs)]
    lines += ["1", "1 0.7 0.45"]
    return "\n".join(lines) + "\n"


STAGE_KEYS = ["name", "moves", "min_scaled_jacobian_before", "min_scaled_jacobian_after", "seconds"]


def quality_stages(exe, folder):
    """--smoother and --no-cleanup pick the stages; the report lists them, and none lowers the minimum SJ."""
    with open(os.path.join(folder, "plate.poly"), "w") as f:
        f.write(plate_poly())
    runs = (
        ([], ["cleanup", "smooth:laplace", "optimize"]),
        (["--smoother", "laplace"], ["cleanup", "smooth:laplace", "optimize"]),
        (["--smoother", "angle"], ["cleanup", "smooth:angle", "optimize"]),
        (["--smoother", "optimize", "--no-cleanup"], ["optimize"]),
        (["--no-cleanup"], ["smooth:laplace", "optimize"]),
        (["--smooth", "0"], ["cleanup"]),
        (["--smooth", "0", "--no-cleanup"], []),
    )
    minima = {}
    for args, names in runs:
        r = run(exe, folder, "mesh", "plate.poly", "-o", "out/p.msh", "--report", "out/p.json", *args)
        check(r.returncode == 0, f"stages {args}: exit {r.returncode}, stderr {r.stderr!r}")
        if r.returncode != 0:
            continue
        with open(os.path.join(folder, "out/p.json")) as f:
            report = json.load(f)
        stages = report.get("stages", [])
        check([s.get("name") for s in stages] == names, f"stages {args}: {stages}")
        for s in stages:
            check(list(s) == STAGE_KEYS, f"stage keys {list(s)}")
            check(s["min_scaled_jacobian_after"] >= s["min_scaled_jacobian_before"],
                  f"stages {args}: {s['name']} lowered the minimum SJ: {s}")
            check(s["moves"] >= 0 and s["seconds"] >= 0, f"stages {args}: {s}")
        for a, b in zip(stages, stages[1:]):
            check(a["min_scaled_jacobian_after"] == b["min_scaled_jacobian_before"], f"stages {args} do not chain")
        if stages:
            check(abs(stages[-1]["min_scaled_jacobian_after"] - report["quality"]["min_scaled_jacobian"]) < 1e-12,
                  f"stages {args}: last stage's minimum is not the report's")
        minima[tuple(args)] = report["quality"]["min_scaled_jacobian"]
    if () in minima and ("--smooth", "0", "--no-cleanup") in minima:
        check(minima[()] > minima[("--smooth", "0", "--no-cleanup")],
              f"the default stages did not raise the minimum SJ of the split mesh: {minima}")


def gmsh_square(folder):
    """Quad meshes of the unit square made by Gmsh itself, in every MSH variant and .inp."""
    import gmsh
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("square")
        geo = gmsh.model.geo
        points = [geo.addPoint(x, y, 0, 0.1) for x, y in ((0, 0), (1, 0), (1, 1), (0, 1))]
        lines = [geo.addLine(points[i], points[(i + 1) % 4]) for i in range(4)]
        surface = geo.addPlaneSurface([geo.addCurveLoop(lines)])
        geo.synchronize()
        for k, line in enumerate(lines):
            gmsh.model.setPhysicalName(1, gmsh.model.addPhysicalGroup(1, [line]), f"side{k}")
        gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, [surface]), "domain")
        gmsh.option.setNumber("Mesh.RecombineAll", 1)
        gmsh.model.mesh.generate(2)
        types, tags, _ = gmsh.model.mesh.getElements(2)
        quads = sum(len(t) for ty, t in zip(types, tags) if ty == 3)
        others = sum(len(t) for ty, t in zip(types, tags) if ty != 3)
        names = {}
        for version, binary, name in ((4.1, 0, "g41.msh"), (4.1, 1, "g41b.msh"), (2.2, 0, "g22.msh"),
                                      (2.2, 1, "g22b.msh")):
            gmsh.option.setNumber("Mesh.MshFileVersion", version)
            gmsh.option.setNumber("Mesh.Binary", binary)
            gmsh.write(os.path.join(folder, name))
            names[name] = "msh%s%s" % (str(version).replace(".", ""), "b" if binary else "")
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.write(os.path.join(folder, "g.inp"))
        names["g.inp"] = "inp"
        return quads, others, names
    finally:
        gmsh.finalize()


def check_output(r):
    """The check summary as a dict of a few parsed values."""
    lines = r.stdout.splitlines()
    values = {"lines": lines}
    for line in lines:
        if line.startswith("scaled Jacobian: min "):
            parts = line.replace(",", "").split()
            values["min"] = float(parts[3])
            values["mean"] = float(parts[5])
    return values


def check_command(exe, folder):
    r = run(exe, folder, "mesh", "square.poly", "-o", "out/q.msh", "--size", "0.1")
    check(r.returncode == 0, f"meshing the square: {r.stderr!r}")
    for fmt in ("msh41b", "msh22", "vtu", "inp"):
        out = {"msh41b": "out/q_b.msh", "msh22": "out/q_22.msh", "vtu": "out/q.vtu", "inp": "out/q.inp"}[fmt]
        run(exe, folder, "mesh", "square.poly", "-o", out, "--size", "0.1", "--format", fmt)
    for out in ("out/q.msh", "out/q_b.msh", "out/q_22.msh", "out/q.vtu", "out/q.inp"):
        r = run(exe, folder, "check", out, "--poly", "square.poly", "--size", "0.1", "--report", "out/check.json")
        check(r.returncode == 0, f"check {out}: exit {r.returncode}, {r.stdout!r} {r.stderr!r}")
        check("valid: yes" in r.stdout, f"check {out}: {r.stdout!r}")
        v = check_output(r)
        check(0 < v.get("min", 0) <= v.get("mean", 0) <= 1, f"check {out}: {v}")
        check(sum(1 for line in v["lines"] if line.startswith("  ") and " at (" in line) == 5,
              f"check {out}: five worst quads expected: {r.stdout!r}")
        with open(os.path.join(folder, "out/check.json")) as f:
            report = json.load(f)
        check(report["valid"] is True and report["problems"] == [], f"check {out}: report {report}")
        check(len(report["worst_quads"]) == 5, f"check {out}: worst {report['worst_quads']}")
        check(sum(report["histograms"]["scaled_jacobian"]["counts"]) == report["quads"], f"{out}: histogram")

    # The domain check catches a mesh of another domain.
    with open(os.path.join(folder, "wide.poly"), "w") as f:
        f.write(SQUARE_POLY.replace("2 1 0 0", "2 2 0 0").replace("3 1 1 0", "3 2 1 0"))
    r = run(exe, folder, "check", "out/q.msh", "--poly", "wide.poly", "--size", "0.1")
    check(r.returncode == 1 and "valid: no" in r.stdout, f"check against another domain: {r.returncode} {r.stdout!r}")

    # An invalid mesh: one quad turned clockwise.
    with open(os.path.join(folder, "out/q_22.msh")) as f:
        text = f.read().splitlines()
    for i, line in enumerate(text):
        parts = line.split()
        if len(parts) == 9 and parts[1] == "3":
            text[i] = " ".join(parts[:5] + parts[5:][::-1])
            break
    with open(os.path.join(folder, "out/bad.msh"), "w") as f:
        f.write("\n".join(text) + "\n")
    r = run(exe, folder, "check", "out/bad.msh")
    check(r.returncode == 1 and "clockwise quad" in r.stdout, f"check invalid: {r.returncode} {r.stdout!r}")

    # Every quad clockwise: a consistent orientation, checked reversed.
    with open(os.path.join(folder, "out/q_22.msh")) as f:
        text = f.read().splitlines()
    for i, line in enumerate(text):
        parts = line.split()
        if len(parts) == 9 and parts[1] == "3":
            text[i] = " ".join(parts[:5] + parts[5:][::-1])
    with open(os.path.join(folder, "out/mirrored.msh"), "w") as f:
        f.write("\n".join(text) + "\n")
    r = run(exe, folder, "check", "out/mirrored.msh", "--poly", "square.poly", "--size", "0.1")
    check(r.returncode == 0 and "orientation reversed" in r.stdout, f"check all clockwise: {r.returncode} {r.stdout!r}")

    # Unreadable: exit 2, one error line.
    with open(os.path.join(folder, "out/broken.vtu"), "w") as f:
        f.write("<VTKFile type=\"UnstructuredGrid\"><Piece NumberOfPoints=\"3\">")
    r = run(exe, folder, "check", "out/broken.vtu")
    check(r.returncode == 2 and r.stderr.startswith("quadsplit: error: ") and len(r.stderr.splitlines()) == 1,
          f"check unreadable: {r.returncode} {r.stderr!r}")

    # Meshes made by Gmsh itself.
    quads, others, names = gmsh_square(os.path.join(folder, "out"))
    check(quads > 50, f"gmsh made {quads} quads")
    first = None
    for name, fmt in names.items():
        r = run(exe, folder, "check", os.path.join("out", name))
        want = 0 if others == 0 else 1
        check(r.returncode == want, f"check gmsh {name}: exit {r.returncode}, {r.stdout!r} {r.stderr!r}")
        header = r.stdout.splitlines()[0] if r.stdout else ""
        check(f": {fmt}, " in header and f" {quads} quads, 40 boundary edges" in header,
              f"check gmsh {name}: {header!r}")
        v = check_output(r)
        if first is None:
            first = v
        check(v.get("min") == first.get("min") and v.get("mean") == first.get("mean"),
              f"check gmsh {name}: {v.get('min')} {v.get('mean')} differ from {first.get('min')} {first.get('mean')}")
    return 0


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("errors", "mesh", "check"):
        sys.exit(__doc__)
    mode, exe = sys.argv[1], os.path.abspath(sys.argv[2])
    with tempfile.TemporaryDirectory(prefix="quadsplit-cli-") as folder:
        setup(folder)
        code = {"errors": errors, "mesh": mesh, "check": check_command}[mode](exe, folder)
    if failures:
        sys.exit(1)
    sys.exit(code or 0)


if __name__ == "__main__":
    main()
