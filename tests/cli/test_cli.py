#!/usr/bin/python3
"""Command-line contract of `quadsplit`.

Usage: test_cli.py errors|mesh|check QUADSPLIT_EXECUTABLE

errors: bad options and inputs exit 2 with exactly one stderr line
        "quadsplit: error: ..." and leave no file behind; --help/--version exit 0.
mesh:   a square meshes to every format with a report; exits 77 (skipped)
        while mesh() is not implemented yet. Also every --format, --abaqus-element,
        the picture options (rendered by rsvg-convert), the report's histograms
        and `quadsplit INPUT -o OUT` without the `mesh` subcommand.
check:  `quadsplit check` on our own outputs (with and without --poly), on
        quad meshes written by Gmsh itself (its Python API, every MSH variant
        and .inp), on legacy .vtk files written by us and by meshio (4.2 and
        5.1, ASCII and binary) and by VTK 9 (binary), on an invalid mesh (exit 1) and unreadable or
        truncated files (exit 2, the error naming file and line).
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
        "picture tags on msh": ["mesh", "square.poly", "-o", "out/m.msh", "--picture-tags"],
        "node ids on vtu": ["square.poly", "-o", "out/m.vtu", "--picture-node-ids"],
        "no subcommand, unknown extension": ["square.poly", "-o", "out/m.txt"],
        "no subcommand, missing -o": ["square.poly"],
        "no subcommand, unknown option": ["--bogus", "square.poly", "-o", "out/m.msh"],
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
        "picture tags on msh": "--picture-tags applies only to pictures",
        "node ids on vtu": "--picture-node-ids applies only to pictures",
        "no subcommand, unknown extension": "unknown output extension '.txt'",
        "no subcommand, unknown option": "--bogus",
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
    for args, text in ((["--help"], "Without a subcommand"), (["mesh", "--help"], "--picture-tags"),
                       (["check", "--help"], ".vtk")):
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
    for ext, magic in ((".msh", b"$MeshFormat\n4.1 0 8\n"), (".vtu", b"<?xml"), (".svg", b"<?xml")):
        out = f"out/m{ext}"
        r = run(exe, folder, "mesh", "square.poly", "-o", out, "--report", "out/r.json", "--smooth", "2",
                "--threads", "1")
        check(r.returncode == 0, f"{ext}: exit {r.returncode}, stderr {r.stderr!r}")
        check(len(r.stdout.splitlines()) == 1 and " quads, " in r.stdout, f"{ext}: summary {r.stdout!r}")
        with open(os.path.join(folder, out), "rb") as f:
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
        (["-o", "out/fi.vtu", "--format", "vtu-inline"], b"<?xml"),
        (["-o", "out/fb.vtk", "--format", "vtk-binary"], b"# vtk DataFile Version 4.2\nquadsplit mesh: "),
        (["-o", "out/s4r.inp", "--abaqus-element", "S4R"], b"*HEADING\n"),
    )
    for args, magic in formats:
        r = run(exe, folder, "mesh", "square.poly", *args, "--smooth", "2")
        check(r.returncode == 0, f"{args}: exit {r.returncode}, stderr {r.stderr!r}")
        with open(os.path.join(folder, args[1]), "rb") as f:
            check(f.read(len(magic)) == magic, f"{args}: does not start with {magic!r}")
    with open(os.path.join(folder, "out/s4r.inp")) as f:
        check("*ELEMENT, TYPE=S4R, ELSET=DOMAIN" in f.read(), "S4R element type missing")
    with open(os.path.join(folder, "out/f.data"), "rb") as f:
        check(b'<AppendedData encoding="raw">' in f.read(), "vtu: raw appended data is the default")
    with open(os.path.join(folder, "out/fi.vtu"), "rb") as f:
        text = f.read()
        check(b'format="binary"' in text and b"AppendedData" not in text, "vtu-inline: inline base64")
    with open(os.path.join(folder, "out/fb.vtk"), "rb") as f:
        check(b"\nBINARY\n" in f.read(200), "vtk-binary: BINARY header")

    # Without the subcommand: the same as `quadsplit mesh`, options in any order.
    same = []
    for args in (["mesh", "square.poly", "-o", "out/sub.msh"], ["square.poly", "-o", "out/nosub.msh"],
                 ["-o", "out/nosub2.msh", "--smooth", "10", "square.poly"]):
        r = run(exe, folder, *args)
        check(r.returncode == 0 and " quads, " in r.stdout, f"{args}: exit {r.returncode}, {r.stdout!r} {r.stderr!r}")
        with open(os.path.join(folder, args[args.index("-o") + 1]), "rb") as f:
            same.append(f.read())
    check(len(set(same)) == 1 and len(same[0]) > 100, "quadsplit IN -o OUT differs from quadsplit mesh IN -o OUT")

    # Pictures with boundary tags and node numbers.
    pictures = {}
    for name, options in (("plain", []), ("tags", ["--picture-tags"]), ("ids", ["--picture-node-ids"]),
                          ("both", ["--picture-tags", "--picture-node-ids"])):
        for ext in (".svg", ".png"):
            out = f"out/pic_{name}{ext}"
            r = run(exe, folder, "square.poly", "-o", out, "--size", "0.25", *options)
            check(r.returncode == 0, f"picture {out}: exit {r.returncode}, {r.stderr!r}")
            with open(os.path.join(folder, out), "rb") as f:
                pictures[name + ext] = f.read()
    svg = pictures["both.svg"].decode()
    for tag in range(1, 5):
        check(f">boundary_{tag}</text>" in svg, f"tagged SVG lacks boundary_{tag}")
    check('<g class="node-ids"' in svg and ">1</text>" in svg, "SVG lacks node numbers")
    check('class="node-ids"' not in pictures["tags.svg"].decode(), "--picture-tags alone drew node numbers")
    check(">boundary_1<" not in pictures["ids.svg"].decode(), "--picture-node-ids alone drew the tag legend")
    check(len({pictures[n + ".png"] for n in ("plain", "tags", "ids", "both")}) == 4, "PNGs do not differ by option")
    for name in ("plain", "tags", "ids", "both"):
        r = subprocess.run(["rsvg-convert", "-o", os.path.join(folder, f"out/rsvg_{name}.png"),
                            os.path.join(folder, f"out/pic_{name}.svg")], capture_output=True, timeout=60)
        check(r.returncode == 0 and r.stderr == b"", f"rsvg-convert {name}: {r.returncode} {r.stderr!r}")
        with open(os.path.join(folder, f"out/rsvg_{name}.png"), "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"rsvg-convert {name}: not a PNG")
    r = run(exe, folder, "square.poly", "-o", "out/dense.svg", "--size", "0.01", "--picture-node-ids")
    with open(os.path.join(folder, "out/dense.svg")) as f:
        dense = f.read()
    check(r.returncode == 0 and "node numbers left out" in dense and 'class="node-ids"' not in dense,
          "a dense mesh's node numbers must be left out with a note")
    r = run(exe, folder, "mesh", "square.poly", "-o", "out/h.msh", "--size", "0.1", "--report", "out/h.json")
    with open(os.path.join(folder, "out/h.json")) as f:
        report = json.load(f)
    check(list(report) == REPORT_KEYS + ["histograms", "stages", "peak_memory_bytes"], f"report keys {list(report)}")
    check(isinstance(report["peak_memory_bytes"], int) and 2 ** 20 < report["peak_memory_bytes"] < 2 ** 32,
          f"peak_memory_bytes {report['peak_memory_bytes']}")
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
        ([], ["cleanup", "smooth:laplace", "optimize", "flat_insert"]),
        (["--smoother", "laplace"], ["cleanup", "smooth:laplace", "optimize", "flat_insert"]),
        (["--smoother", "angle"], ["cleanup", "smooth:angle", "optimize", "flat_insert"]),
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
    for fmt, out in (("vtk", "out/q.vtk"), ("vtk-binary", "out/q_b.vtk"), ("vtu-inline", "out/q_i.vtu")):
        run(exe, folder, "mesh", "square.poly", "-o", out, "--size", "0.1", "--format", fmt)
    # Legacy .vtk as meshio writes it: 5.1 (its default) and 4.2, binary and ASCII.
    import meshio
    q = meshio.read(os.path.join(folder, "out/q.msh"))
    q = meshio.Mesh(q.points, [("quad", q.cells_dict["quad"])])
    meshio_vtk = []
    for version in ("5.1", "4.2"):
        for binary in (True, False):
            out = f"out/meshio_{version.replace('.', '')}{'b' if binary else 'a'}.vtk"
            # meshio 7 registers "vtk" as its 5.1 writer and "vtk42" as the 4.2 one ("vtk51" is 4.2 too).
            meshio.write(os.path.join(folder, out), q, file_format="vtk" if version == "5.1" else "vtk42",
                         binary=binary)
            with open(os.path.join(folder, out), "rb") as f:
                head = f.read(120)
            check(head.startswith(f"# vtk DataFile Version {version}\n".encode())
                  and (b"\nBINARY\n" in head) == binary, f"meshio wrote {head!r} for {out}")
            meshio_vtk.append(out)
    # ... and as VTK 9 writes it (5.1 layout, binary), from our .vtu. (VTK's ASCII
    # writer rounds coordinates to 11 digits, so they no longer match the domain.)
    import vtk
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(folder, "out/q.vtu"))
    reader.Update()
    for binary in (True,):
        out = f"out/vtk9_{'b' if binary else 'a'}.vtk"
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(os.path.join(folder, out))
        writer.SetFileTypeToBinary() if binary else writer.SetFileTypeToASCII()
        check(writer.Write() == 1, f"VTK could not write {out}")
        meshio_vtk.append(out)
    # .vtu as VTK writes it (zlib by default: appended base64, inline binary, appended raw; and uncompressed)
    # and as meshio writes it (zlib inline binary by default; and uncompressed).
    other_vtu = []
    for mode in ("default", "binary", "raw", "none"):
        out = f"out/vtk9_{mode}.vtu"
        writer = vtk.vtkXMLUnstructuredGridWriter()
        writer.SetInputData(reader.GetOutput())
        writer.SetFileName(os.path.join(folder, out))
        if mode == "binary":
            writer.SetDataModeToBinary()
        elif mode == "raw":
            writer.EncodeAppendedDataOff()
        elif mode == "none":
            writer.SetCompressorTypeToNone()
        check(writer.Write() == 1, f"VTK could not write {out}")
        other_vtu.append(out)
    with open(os.path.join(folder, "out/vtk9_default.vtu"), "rb") as f:
        head = f.read(400)
    check(b'compressor="vtkZLibDataCompressor"' in head, f"VTK's default .vtu is not zlib-compressed: {head!r}")
    for compression in ("zlib", None):
        out = f"out/meshio_{compression}.vtu"
        meshio.write(os.path.join(folder, out), q, compression=compression)
        other_vtu.append(out)
    reference = None
    for out in other_vtu + ["out/q.msh", "out/q_b.msh", "out/q_22.msh", "out/q.vtu", "out/q_i.vtu", "out/q.inp", "out/q.vtk",
                "out/q_b.vtk"] + meshio_vtk:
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
        if reference is None:
            reference = v
        check((v.get("min"), v.get("mean")) == (reference.get("min"), reference.get("mean")),
              f"check {out}: min/mean {v.get('min')} {v.get('mean')} differ from the .msh's")

    # A truncated and a garbled .vtk: exit 2, one error line naming the file and line, no crash.
    with open(os.path.join(folder, "out/q.vtk")) as f:
        text = f.read()
    with open(os.path.join(folder, "out/cut.vtk"), "w") as f:
        f.write(text[:text.index("CELL_TYPES") - 7])
    lines_before = text[:text.index("CELL_TYPES") - 7].count("\n")
    with open(os.path.join(folder, "out/garbled.vtk"), "w") as f:
        f.write(text.replace("CELLS", "CELSL", 1))
    with open(os.path.join(folder, "out/q_b.vtk"), "rb") as f:
        data = f.read()
    with open(os.path.join(folder, "out/cut_b.vtk"), "wb") as f:
        f.write(data[:len(data) // 3])
    for out, where in (("out/cut.vtk", f"out/cut.vtk:{lines_before + 1}: "), ("out/garbled.vtk", "out/garbled.vtk:"),
                       ("out/cut_b.vtk", "out/cut_b.vtk:")):
        r = run(exe, folder, "check", out)
        check(r.returncode == 2 and r.stderr.startswith("quadsplit: error: ") and len(r.stderr.splitlines()) == 1
              and where in r.stderr, f"check {out}: {r.returncode} {r.stderr!r}, want {where!r}")
        check(r.stdout == "", f"check {out}: stdout {r.stdout!r}")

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
